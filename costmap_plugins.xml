<!-- Costmap layers of fleet_mapping, for costmap_node (base class fleet_mapping::costmap::Layer). List them in a
     costmap yaml as plugins: [{name: static_layer, type: "fleet_mapping::StaticLayer"}, ...]. -->
<library path="lib/libfleet_mapping_costmap_plugins">
  <class name="fleet_mapping::StaticLayer" type="fleet_mapping::plugins::StaticLayer"
         base_class_type="fleet_mapping::costmap::Layer">
    <description>costmap_2d's static layer: an OccupancyGrid topic and its OccupancyGridUpdate patches.</description>
  </class>
  <class name="fleet_mapping::InflationLayer" type="fleet_mapping::plugins::InflationLayer"
         base_class_type="fleet_mapping::costmap::Layer">
    <description>costmap_2d's inflation: lethal, inscribed, exponential decay out to inflation_radius.</description>
  </class>
  <class name="fleet_mapping::CameraObstacleLayer" type="fleet_mapping::plugins::CameraObstacleLayer"
         base_class_type="fleet_mapping::costmap::Layer">
    <description>The infrastructure cameras' obstacles (fleet_mapping/ObstacleArray): footprints written lethal; a move updates the old and new footprint only.</description>
  </class>
</library>
