# Simulator settings (private params of the sim node). Units: metres, seconds, m/s, Hz.
physics_rate_hz: 100.0
command_timeout: 0.5      # s without a track command -> tracks stop
seed: 1                   # same seed, same noise, same run
robots_visible: true      # robots see and block each other
real_time_factor: 1.0     # 0 = as fast as possible
odom_rate_hz: 50.0
wheel_odometry: true      # false: no <robot>/odom nor odom -> base_link (robots without encoders: depth odometry)
clock_start: 1.0          # sim time of the first step (s); 0 is "no time" to ROS
publish_depth_image: false  # also camera/depth/image_raw (32FC1) + camera_info
motor_topic: robot/motor   # <robot>/<motor_topic>/{left,right}/speed (m/s) drive the tracks; hardware/motor when
                           # the firmware in simavr drives them (launch/firmware_sim.launch)
firmware_robots: []       # robots whose tracks follow <robot>/hardware/motor only, whatever motor_topic says (a
                           # fleet where one robot's firmware runs in simavr)
world_frame: world        # frame of ground_truth/pose
publish_world_tf: false   # true: world -> <robot>/odom on /tf_static (only when no mapper publishes map -> odom)
camera:                   # Kinect-like structured-light sensor
  width: 640
  height: 480
  hfov_deg: 57.0
  min_depth: 0.4
  max_depth: 10.0         # returns up to 10 m; beyond ~4 m the noise is large
  rate_hz: 15.0
  noise: true
  noise_sigma_base: 0.0012
  noise_sigma_quadratic: 0.0019
  quantise: true
  baseline: 0.075
  disparity_subpixel: 8.0
base:                     # tracked base; the track width comes from the URDF
  max_track_speed: 1.0
  max_track_accel: 2.0
  longitudinal_slip: 0.03
  turn_slip: 1.25
odometry_drift:           # odometry is calibrated for slip; these make it drift (all 0 = odometry is truth)
  scale_error_left: 0.01        # measured track distance = true * (1 + error)
  scale_error_right: -0.01
  turn_calibration_error: 0.03  # effective track width off by 3 %: every turn is misjudged
  yaw_bias_per_metre: 0.005     # rad per metre travelled
  noise_per_sqrt_metre: 0.005   # m per sqrt(m), each track
