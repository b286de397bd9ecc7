cmake_minimum_required(VERSION 3.10)
project(behavior_plugin_example)
set(CMAKE_CXX_STANDARD 17)
find_package(catkin REQUIRED COMPONENTS behavior_core pluginlib)
catkin_package(INCLUDE_DIRS include LIBRARIES behavior_plugin_example CATKIN_DEPENDS behavior_core pluginlib)
include_directories(include ${catkin_INCLUDE_DIRS})

add_library(behavior_plugin_example src/count_ticks.cpp)
target_link_libraries(behavior_plugin_example ${catkin_LIBRARIES})

install(TARGETS behavior_plugin_example LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_out_of_core_plugin test/test_out_of_core_plugin.cpp)
  # Linked against the core only: the type must arrive through pluginlib.
  target_link_libraries(test_out_of_core_plugin ${catkin_LIBRARIES} gtest_main)
  add_dependencies(test_out_of_core_plugin behavior_plugin_example)
endif()
