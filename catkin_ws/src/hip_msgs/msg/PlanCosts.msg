# The cost terms of one trajectory of the library at one replanning step (paper eq. 1):
#   total = directive + (1 - phi) * learned + phi * costmap
# All costs are dimensionless (learned is in nats).
uint32 index        # index of the trajectory in the library
float32 directive   # C_directive: delta if the end lies outside the goal rectangle, else 0
float32 learned     # C_learned = -log q(tau | o), clamped at -eta; NaN when the learner was not used
float32 costmap     # sum over the H positions of C_costmap
float32 total       # the combined cost L(tau)
