# Variant of hip_costmap.yaml (ours, not the paper's): cells whose local ground rises
# steeper than max_slope degrees across slope_baseline metres are obstacles. The
# worlds' gentle hills stay below 14 degrees (steepest slope 0.61 h/s of hills up to
# 1.5 m over 4-9 m); their steep knolls (2.5-4 m over 2-3 m) reach 27-50 degrees,
# where the Husky capsizes (34 degrees, docs/SIMULATOR.md).
max_slope: 20.0
slope_baseline: 1.0
