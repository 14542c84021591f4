# The recognition demo for robot3 in config/worlds/objects_room.yaml: [left track m/s, right track m/s,
# seconds] per segment. It stands 1.26 m from the bin (from the west-south-west) while the drive clicks and
# records it, then drives round it, south of it and the crate, and stops 1.25 m east of it, facing it from the
# other side (160 deg round), where the recogniser must find it. Recognition pauses while the tracks move.
start_delay: 1.0
rate_hz: 20.0
route: [0.0, 0.0, 3.0,
        0.2, -0.2, 1.4,
        0.4, 0.4, 2.75,
        -0.2, 0.2, 1.35,
        0.4, 0.4, 4.6,
        -0.2, 0.2, 1.8,
        0.4, 0.4, 2.25,
        -0.2, 0.2, 2.3,
        0.0, 0.0, 6.0]
record_at: 2.5              # s into the route, in the first stop: click the bin, record it
record_point: [3.6, 2.4, 0.2]
record_point_frame: robot3/map
record_name: bin
record_service: /robot3/recogniser/record
