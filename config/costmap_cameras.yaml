# One robot's layered costmap on the building's static map with the infrastructure cameras' obstacles (private
# params of costmap_node; see costmap.yaml for the common keys). global_frame comes from robot.launch's map_frame.
update_frequency: 5.0
track_unknown_space: true
footprint_from_urdf: circumscribed
footprint_padding: 0.05
plugins:
  - {name: static_layer, type: "fleet_mapping::StaticLayer"}
  - {name: camera_layer, type: "fleet_mapping::CameraObstacleLayer"}
  - {name: inflation_layer, type: "fleet_mapping::InflationLayer"}
static_layer:
  map_topic: /map             # static_map_update_node's: the building map with the cameras' moves applied
  subscribe_to_updates: false
  lethal_cost_threshold: 50
  track_unknown_space: true
camera_layer:
  obstacles_topic: /obstacles # obstacle_node's ObstacleArray (the whole state, latched)
inflation_layer:
  inflation_radius: 0.65
  cost_scaling_factor: 7.0
  inflate_unknown: false
