<!-- For move_base users (costmap_2d installed; base class costmap_2d::Layer): one layer that runs any
     fleet_mapping layer, named by its layer_type parameter. In a costmap yaml:
       plugins:
         - {name: map_layer, type: "fleet_mapping::Costmap2DLayer"}
       map_layer: {layer_type: "fleet_mapping::StaticLayer", map_topic: map}
     docs/architecture.md ("costmap_2d and move_base") has the whole recipe. -->
<library path="lib/libfleet_mapping_costmap_2d_layer">
  <class name="fleet_mapping::Costmap2DLayer" type="fleet_mapping::plugins::Costmap2DLayer"
         base_class_type="costmap_2d::Layer">
    <description>Runs a fleet_mapping costmap layer (parameter layer_type) inside costmap_2d's layered costmap.</description>
  </class>
</library>
