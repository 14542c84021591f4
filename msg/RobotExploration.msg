# One robot's part in the exploration (exploration_node's ~status); points in the exploration map's frame.
string robot
string state               # idle, exploring, no pose, explored
bool has_goal
geometry_msgs/Point frontier   # the frontier it is sent to see
geometry_msgs/Point approach   # where it is sent to stand (its goal_pose)
float64 gain               # m2 of unknown space the camera would see there
float64 distance           # m to drive (travel distance over the map)
