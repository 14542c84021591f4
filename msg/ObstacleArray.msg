# Every obstacle the map has from the infrastructure cameras (the whole state, latched): a listener that starts
# late gets it all. header.frame_id is the map frame.
std_msgs/Header header
Obstacle[] obstacles
uint32[] removed           # ids taken out since the last message (gone from view for time_threshold)
