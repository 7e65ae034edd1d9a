# Variant of hip_planner.yaml: the learner has a say in the cost-to-go (HIP only): the
# cells under a trajectory through lethal cells that the admissibility rule lets pass
# because the learner likes it are free for the cost-to-go until the goal ends
# (NavigatorParams::learned_cost_to_go), as development_learned_ctg.yaml measures it.
cost_to_go_learned: 1
