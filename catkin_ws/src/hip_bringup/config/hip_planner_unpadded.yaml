# Variant of hip_planner.yaml: the Husky's footprint without padding, the cost-to-go grown
# by its half width: HIP as development_admissible.yaml's "hip" ran it. For comparisons.
footprint_length: 0.99
footprint_width: 0.67
cost_to_go_inflation: 0.335
