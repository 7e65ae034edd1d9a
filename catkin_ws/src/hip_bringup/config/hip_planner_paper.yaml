# Variant of hip_planner.yaml: eq. 1 as the paper writes it. The directive region aims at
# the goal, positions cost the cell under the robot's centre, -log q is not capped, and
# phi is the paper's 0.75 (a campaign condition's phi overrides it). The region is the
# paper's 2 m wide, and its step (which the paper leaves open) eta = 64, as in the first
# campaigns.
phi: 0.75
cost_to_go_lookahead: 0.0
cost_to_go_blocked_cost: 0.0
footprint_length: 0.0
footprint_width: 0.0
cost_to_go_inflation: 0.0
admissible_quantile: 0.0
recovery: false
cost_to_go_global: 0
learned_cap: 0.0
directive_width: 2.0
directive_delta: 64.0
adaptive_phi: false        # the paper's phi is fixed
