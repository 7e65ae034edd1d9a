# Variant of hip_planner.yaml: adaptive phi reaches phi_unfamiliar at unfamiliarity 1.5, not
# 2, so that scenes the learner knows less than its training frames' 95th percentile weigh
# the costmap sooner (the autumn study after campaign v5, development_ramp.yaml).
unfamiliarity_high: 1.5
