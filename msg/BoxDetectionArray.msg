# Every box one camera's detector found in one image. The header is the camera's optical frame and the image's stamp.
std_msgs/Header header
uint32 image_width
uint32 image_height
BoxDetection[] detections
