cmake_minimum_required(VERSION 3.10)
project(behavior_nodes_plugins)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS behavior_core behavior_msgs geometry_msgs pluginlib roscpp tf2_ros tf2_eigen)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES behavior_nodes_plugins behavior_actions_math
  CATKIN_DEPENDS behavior_core behavior_msgs geometry_msgs pluginlib roscpp tf2_ros tf2_eigen
  DEPENDS EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# The action math (planners, presets, pose conventions): no ROS, unit-tested without a master.
add_library(behavior_actions_math
  src/action_nominal_durations.cpp
  src/footstep_resolution.cpp
  src/joint_presets.cpp
  src/pose_math.cpp
  src/screw_helix.cpp
  src/turn_walk_turn_planner.cpp
)
target_link_libraries(behavior_actions_math ${catkin_LIBRARIES})

# The node types. Executors reach the robot only through the RobotContext they are created with
# (behavior_core/robot_context.h); the executor node injects the ROS one.
add_library(behavior_nodes_plugins
  src/arm_action_executor.cpp
  src/command_building.cpp
  src/controller_command_executor.cpp
  src/goto_executor.cpp
  src/hand_action_executor.cpp
  src/leg_action_executor.cpp
  src/neck_action_executor.cpp
  src/pelvis_action_executor.cpp
  src/plugin_exports.cpp
  src/screw_primitive_action_executor.cpp
  src/spine_action_executor.cpp
  src/wait_executor.cpp
  src/walk_action_executor.cpp
)
target_link_libraries(behavior_nodes_plugins behavior_actions_math ${catkin_LIBRARIES})
add_dependencies(behavior_nodes_plugins ${catkin_EXPORTED_TARGETS})

install(TARGETS behavior_nodes_plugins behavior_actions_math
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES behavior_nodes_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Execution semantics against the real plugins, loaded through pluginlib.
  foreach(feature sample_tree concurrency failure_handling manual_stepping nested_fallback wait_and_goto plugin_loading)
    catkin_add_gtest(test_${feature} test/test_${feature}.cpp)
    target_link_libraries(test_${feature} ${catkin_LIBRARIES} gtest_main)
    add_dependencies(test_${feature} behavior_nodes_plugins)
  endforeach()
  # The action math, without ROS.
  foreach(feature turn_walk_turn_planner footstep_resolution screw_helix joint_presets)
    catkin_add_gtest(test_${feature} test/test_${feature}.cpp)
    target_link_libraries(test_${feature} behavior_actions_math gtest_main)
  endforeach()
  # The action types through the real tree executor, against a fake robot injected as their context.
  foreach(feature action_fields action_execution walk_occupancy)
    catkin_add_gtest(test_${feature} test/test_${feature}.cpp)
    target_link_libraries(test_${feature} behavior_actions_math ${catkin_LIBRARIES} gtest_main)
    add_dependencies(test_${feature} behavior_nodes_plugins)
  endforeach()
  target_compile_definitions(test_action_fields PRIVATE TEST_BEHAVIORS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/behaviors")
  target_compile_definitions(test_plugin_loading PRIVATE PLUGIN_XML="${CMAKE_CURRENT_SOURCE_DIR}/behavior_nodes_plugins.xml")
  # The tool needs these plugins, so its test lives here.
  catkin_add_gtest(test_behavior_tool test/test_behavior_tool.cpp)
  target_compile_definitions(test_behavior_tool PRIVATE WORKSPACE_DIR="${CMAKE_SOURCE_DIR}/..")
  target_link_libraries(test_behavior_tool gtest_main)
  add_dependencies(test_behavior_tool behavior_nodes_plugins)

  # The ROS RobotLink against a real master, tf2 static publisher and a stand-in controller topic.
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_ros_robot_link test/ros_robot_link.test test/test_ros_robot_link.cpp)
  target_link_libraries(test_ros_robot_link behavior_actions_math ${catkin_LIBRARIES})
  add_dependencies(test_ros_robot_link behavior_nodes_plugins)
endif()
