# exploration_node's state each cycle (latched). header.frame_id: the exploration map's frame.
std_msgs/Header header
RobotExploration[] robots
uint32 frontiers           # frontiers a robot could be sent to this cycle
float64 known_free_area    # m2 of the map known free
float64 known_area         # m2 known (free or occupied)
uint32 goals_given
uint32 goals_failed
bool explored              # no robot has had anywhere to go for a few cycles: done
