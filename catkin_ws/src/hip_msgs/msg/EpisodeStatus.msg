# Status of the planner's current goal, published by hip_planner_node at every replan.
#
# header.stamp     time of this status
# header.frame_id  frame of `goal` and `position`: the planner's odom frame ("odom"),
#                  whatever frame the goal came in
std_msgs/Header header

uint8 IDLE=0        # no goal: none yet, or its client cancelled it (see `message`)
uint8 ACTIVE=1      # driving to the goal
uint8 SUCCEEDED=2   # within goal_radius of the goal
uint8 FAILED=3      # see `failure`
uint8 state

uint8 NONE=0
uint8 STUCK=1       # a collision heuristic fired (same codes as CollisionEvent.type)
uint8 TRAPPED=2
uint8 CAPSIZED=3
uint8 CONTACT=4
uint8 TIMEOUT=5     # the time limit passed before reaching the goal
uint8 UNREACHABLE=6 # the goal is outside the geofence or inside an obstacle
uint8 NO_PROGRESS=7 # recovery gave up: no progress after its last attempt
uint8 SIM_FAULT=8   # the simulator lost the body (CollisionEvent.SIM_FAULT)
uint8 failure

# Planning method in use: hip, costmap, learner, straight, random, bc, oracle.
string method
# Cost balance phi of eq. 1 in use (dimensionless, 0..1).
float32 phi
# How unfamiliar the scene was to the learner at the last replan (hip_learner.familiarity:
# 1 = its training frames' 95th percentile); NaN when not measured. With adaptive phi
# it sets phi.
float32 unfamiliarity
# False while the scoring service is down or too slow and the planner drives on
# the costmap only.
bool learner_available
# How old the camera image the learner scored at the last replan was, s (its pose's
# stamp minus the image's); NaN without a learner answer.
float32 image_age

geometry_msgs/Point goal
geometry_msgs/Point position
float32 distance_to_goal  # metres, in the ground plane
float32 elapsed           # seconds since the goal was received
float32 path_length       # metres driven since the goal was received
uint32 replans            # replanning steps since the goal was received
uint32 recoveries         # recovery attempts (back up, mark, replan) since the goal
bool recovering           # an attempt is backing up now

# Wall-clock time of the last replanning step (costs of all K trajectories, learner call
# included, and the choice; publishing excluded) and of its learner service call alone,
# milliseconds; NaN where the method makes no such step or call.
float32 plan_cycle_ms
float32 learner_call_ms

# Cost terms of the trajectory chosen at the last replan.
PlanCosts chosen
# Human-readable detail (why it failed, what degraded).
string message
# Why the last goal offered since the current one was refused (not finite, a frame tf
# cannot reach); empty when none was. A refused goal leaves the current one as it was.
string goal_refused
