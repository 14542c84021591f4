# A third party's fleet_mapping costmap layer: its own package, built against fleet_mapping (devel or installed).
cmake_minimum_required(VERSION 3.16)
project(fm_example_layer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(catkin REQUIRED COMPONENTS roscpp fleet_mapping)
# Debian's pluginlib is a CMake package of its own; Noetic's comes through catkin.
find_package(pluginlib QUIET)
if(TARGET pluginlib::pluginlib)
  set(PLUGINLIB_LIBRARIES pluginlib::pluginlib)
else()
  find_package(catkin REQUIRED COMPONENTS roscpp fleet_mapping pluginlib)
endif()
catkin_package()

add_library(fm_example_layer SHARED src/keep_out_layer.cpp)
target_include_directories(fm_example_layer PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(fm_example_layer ${catkin_LIBRARIES} ${PLUGINLIB_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/keep_out.test)
endif()
