<library path="lib/libfm_example_layer">
  <class name="fm_example::KeepOutLayer" type="fm_example::KeepOutLayer" base_class_type="fleet_mapping::costmap::Layer">
    <description>Keep-out zones (map-frame rectangles) marked lethal.</description>
  </class>
</library>
