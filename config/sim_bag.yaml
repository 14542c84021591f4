# Simulator settings for recording the small test bags in test/data (scripts/record_bag):
# a 160x120 camera at 3 Hz keeps a few seconds of clouds to a few MB. Otherwise as sim.yaml.
physics_rate_hz: 100.0
seed: 1
real_time_factor: 1.0
camera:
  width: 160
  height: 120
  rate_hz: 3.0
