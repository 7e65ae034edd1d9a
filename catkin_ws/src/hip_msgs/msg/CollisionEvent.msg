# A collision heuristic fired (paper section IV, "Data collection"); published by husky_sim.
#
# header.stamp     simulation time at which the heuristic fired
# header.frame_id  frame of `position` ("map")
std_msgs/Header header

uint8 STUCK=1     # stationary for longer than the stuck window (4 s)
uint8 TRAPPED=2   # moved less than 3 m in 10 s
uint8 CAPSIZED=3  # roll or pitch beyond the capsize threshold
uint8 CONTACT=4   # ground truth: the chassis touched a rigid object (simulator only)
uint8 type

# Robot position when the event fired, metres in header.frame_id.
geometry_msgs/Point position
# Label of the rigid object touched (CONTACT), empty otherwise.
string object_label
# The quantity that crossed its threshold: seconds stationary (STUCK), metres moved in the
# window (TRAPPED), max(|roll|, |pitch|) in radians (CAPSIZED), 0 for CONTACT.
float32 value
