# Variant of hip_costmap.yaml: a clearance cost. The inflation reaches 1 m and decays
# slowly, and the temperature lets it through the normalisation (with T = 1 a cell below
# lethal costs almost nothing): about 2.1 a position 0.1 m from an obstacle, 0.5 at
# 0.3 m, against alpha = 6.4 on one. For development comparisons (development_body.yaml).
inflation_radius: 1.0
cost_scaling_factor: 3.0
temperature: 60.0
