# A recognised object to keep on the map: its name, where it is (any frame TF knows), and how sure the
# recogniser is (belief 0..1). The mapper keeps one entry per object and place.
string name
geometry_msgs/PoseStamped pose
float32 belief
