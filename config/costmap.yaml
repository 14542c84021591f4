# One robot's layered costmap (private params of costmap_node), written as costmap_2d users write theirs.
# Frames default to <ns>/map and <ns>/base_link.
update_frequency: 5.0        # Hz
track_unknown_space: true    # unknown stays 255 (-1 when published)
footprint_from_urdf: circumscribed  # the robot turns on the spot: its swept circle (polygon: the URDF's footprint)
footprint_padding: 0.05      # m: mapping error and path-following slack (the planner's safety_margin); a circle's radius grows by it
plugins:
  - {name: static_layer, type: "fleet_mapping::StaticLayer"}
  - {name: inflation_layer, type: "fleet_mapping::InflationLayer"}
static_layer:
  map_topic: map             # the mapper's <ns>/map, and <ns>/map_updates
  subscribe_to_updates: true
  lethal_cost_threshold: 50  # the mapper's occupied cells
  track_unknown_space: true
inflation_layer:
  inflation_radius: 0.65     # m: the planner's radius (URDF circumscribed 0.40 + 0.05) + its clearance (0.20)
  cost_scaling_factor: 7.0   # 1/m
  inflate_unknown: false
