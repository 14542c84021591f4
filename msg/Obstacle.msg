# An obstacle the infrastructure cameras placed on the map: an upright box (centre, size = length along yaw, width,
# height; metres, the map frame) and its footprint. When it moved, previous_footprint is where the map had it.
uint32 id
string label
geometry_msgs/Point centre
geometry_msgs/Vector3 size
float64 yaw
geometry_msgs/Polygon footprint
bool has_previous
geometry_msgs/Polygon previous_footprint
uint32 cameras             # cameras its last estimate came from
bool from_floor            # one camera only: placed where its rays meet the floor (the weaker estimate)
time changed               # when the map took it at this place
