# The grass-passable extreme of the costmap's dilemma, loaded over hip_costmap.yaml
# (launch: costmap_variant:=grass_passable). A band above the grass (<= 0.95 m)
# passes it and misses every bush and rock (<= 0.85 m); trunks and walls remain.
band_min: 1.0
