# Variant of hip_planner.yaml (ours, not the paper's): -log q above eta (64 nats) counts
# as eta, so a costmap term of at most alpha x H = eta can overrule the density's
# verdict on a future unlike any it was trained on (hybrid_planner.hpp).
learned_cap: 64.0
