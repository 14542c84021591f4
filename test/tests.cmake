# Included from CMakeLists.txt when CATKIN_ENABLE_TESTING. Unit tests link the cores only.
function(fm_unit_test name)
  catkin_add_gtest(${name} test/unit/${name}.cpp ${ARGN})
  target_link_libraries(${name} fleet_mapping_sim GTest::gtest_main)
  target_include_directories(${name} PRIVATE test)
endfunction()

fm_unit_test(test_prism)
fm_unit_test(test_depth_camera)
fm_unit_test(test_tracked_base)
fm_unit_test(test_world_loader)
fm_unit_test(test_robot_model)
fm_unit_test(test_config_files)
fm_unit_test(test_simulation)
