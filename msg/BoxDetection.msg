# One object's 3D box as a detector sees it in one image: MediaPipe Objectron's output form. Keypoints in
# Objectron's order, 0 the centre and 1..8 the corners (docs/infrastructure.md has the picture): 9 of each.
string label               # the object's class
float32 score              # the detector's confidence, 0..1
float64[] u                # keypoints in pixels, x to the right
float64[] v                # keypoints in pixels, y down
float64[] u_normalized     # the same over the image width: Objectron's landmark x, 0..1
float64[] v_normalized     # the same over the image height: Objectron's landmark y, 0..1
geometry_msgs/Point[] keypoints_3d  # optional (empty or 9): in the camera's optical frame, up to scale, as Objectron gives them
