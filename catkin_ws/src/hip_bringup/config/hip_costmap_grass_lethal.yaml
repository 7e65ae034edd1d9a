# The grass-lethal extreme of the costmap's dilemma, loaded over hip_costmap.yaml
# (launch: costmap_variant:=grass_lethal). A height band low enough to see rocks
# and bushes (0.35-0.85 m high) sees tall grass (0.55-0.95 m) as well, and marks
# it lethal: the Costmap baseline becomes timid around every grass patch.
band_min: 0.25
