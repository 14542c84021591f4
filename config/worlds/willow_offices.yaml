# The larger world for exploration (bench_exploration): a 300 x 300 px part of the real Willow Garage floor plan
# (../shared/data/maps/willow, map_server image at 0.05 m/px) scaled to 0.09 m/px, 27 m x 27 m: a corridor with
# offices on both sides. Scaled 1.8x so its ~1 m doors are ~1.8 m: the tracked robot turns on the spot in a 1.19 m
# circle. Every pixel up to the map's "unknown" grey (205) is wall, so nothing outside the building is free.
# The image is not in this repository: the world needs ../shared beside the clone (the bench says so if not).
name: willow_offices
wall_height: 2.5
map_image:
  image: ../../../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm
  crop: [160, 30, 300, 300]
  resolution: 0.09
  occupied_below: 206
  height: 2.5
walls:  # round the crop
  - {from: [0, 0], to: [27, 0]}
  - {from: [27, 0], to: [27, 27]}
  - {from: [27, 27], to: [0, 27]}
  - {from: [0, 27], to: [0, 0]}
robots:
  - {name: robot1, pose: [3.2, 16.5, 0.0]}
  - {name: robot2, pose: [13.5, 16.5, 0.0]}
  - {name: robot3, pose: [22.5, 16.5, 3.14159]}
