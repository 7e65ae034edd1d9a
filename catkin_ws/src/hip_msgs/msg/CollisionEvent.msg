# A collision heuristic fired (paper section IV, "Data collection"); published by husky_sim.
#
# header.stamp     simulation time at which the heuristic fired
# header.frame_id  frame of `position` ("map")
std_msgs/Header header

uint8 STUCK=1     # stationary for longer than the stuck window (4 s)
uint8 TRAPPED=2   # moved less than 3 m in 10 s
uint8 CAPSIZED=3  # roll or pitch beyond the capsize threshold
uint8 CONTACT=4   # ground truth: the body (chassis or a wheel) touched a rigid object (simulator only)
uint8 SIM_FAULT=8 # the simulator lost the body (fell through the terrain, or a non-finite
                  # state) and put it back at rest at the episode's start (simulator only;
                  # the code of the planner's failure SIM_FAULT)
uint8 type

# Robot position when the event fired, metres in header.frame_id.
geometry_msgs/Point position
# Label of the rigid object touched (CONTACT); what went wrong (SIM_FAULT: below_terrain,
# non_finite_state); empty otherwise.
string object_label
# The quantity that crossed its threshold: seconds stationary (STUCK), metres moved in the
# window (TRAPPED), max(|roll|, |pitch|) in radians (CAPSIZED), 0 for CONTACT, metres below
# the terrain surface (SIM_FAULT; 0 for a non-finite state).
float32 value
