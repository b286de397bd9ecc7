cmake_minimum_required(VERSION 3.10)
project(behavior_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS pluginlib roslib roscpp behavior_msgs tf2_ros tf2_eigen rosbag rosbag_storage
  topic_tools tf2_msgs sensor_msgs std_msgs)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED)

# The Python side (src/behavior_core: leaf_timeline) for the Python tools.
catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include ${EIGEN3_INCLUDE_DIR}
  LIBRARIES behavior_core behavior_core_plugin_registry behavior_sync behavior_ros behavior_robot_ros behavior_replay
  CATKIN_DEPENDS pluginlib roslib roscpp behavior_msgs tf2_ros tf2_eigen rosbag rosbag_storage topic_tools tf2_msgs
    sensor_msgs
)

include_directories(include)
# Message headers (robot_link.h) and Eigen; the core libraries still include no ros/ros.h.
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIR} ${catkin_INCLUDE_DIRS})

# The model, execution semantics and persistence: no ROS headers, unit-tested without a master.
add_library(behavior_core
  src/authoring_report.cpp
  src/behavior_files.cpp
  src/behavior_tree.cpp
  src/definition_fields.cpp
  src/dry_run.cpp
  src/edit_history.cpp
  src/edit_log.cpp
  src/execute_after.cpp
  src/field.cpp
  src/mirror.cpp
  src/mirror_table_file.cpp
  src/node_definition.cpp
  src/node_state.cpp
  src/node_type_registry.cpp
  src/operator_authority.cpp
  src/problem.cpp
  src/replay_timeline.cpp
  src/tree_executor.cpp
  src/tree_editor.cpp
  src/tree_outline.cpp
  src/tree_validation.cpp
)
target_link_libraries(behavior_core nlohmann_json::nlohmann_json yaml-cpp)

# Node types from pluginlib, kept apart so the core stays free of ROS.
add_library(behavior_core_plugin_registry src/plugin_node_type_registry.cpp)
target_include_directories(behavior_core_plugin_registry SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(behavior_core_plugin_registry behavior_core ${catkin_LIBRARIES})

# Synchronization logic (CRDT records, snapshots, replicas): message types, but no ros/ros.h.
add_library(behavior_sync
  src/sync/clock_offset_estimator.cpp
  src/sync/replica_tree.cpp
  src/sync/robot_tree_sync.cpp
  src/sync/root_fields.cpp
  src/sync/tree_sync_metadata.cpp
)
target_include_directories(behavior_sync SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(behavior_sync behavior_core ${catkin_LIBRARIES})
add_dependencies(behavior_sync ${catkin_EXPORTED_TARGETS})

# The ROS side: clock pings and the operator replica used by the CLI and the rviz panel.
add_library(behavior_ros src/ros/peer_clock_sync.cpp src/ros/operator_replica.cpp)
target_link_libraries(behavior_ros behavior_sync ${catkin_LIBRARIES})

# The robot side's link to the robot: tf2 and the whole-body controller's topics (robot_link.h).
add_library(behavior_robot_ros src/ros/ros_robot_link.cpp)
target_link_libraries(behavior_robot_ros ${catkin_LIBRARIES})
target_include_directories(behavior_robot_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(behavior_robot_ros ${catkin_EXPORTED_TARGETS})

add_executable(behavior_executor src/nodes/behavior_executor_main.cpp src/nodes/behavior_executor.cpp
  src/nodes/authority_server.cpp src/nodes/behavior_executor_undo.cpp)
target_link_libraries(behavior_executor behavior_ros behavior_robot_ros behavior_core_plugin_registry)

# Recording and replay (rosbag): the recorder node and the read-only player behind behavior_cli replay.
add_library(behavior_replay src/ros/recorded_run.cpp src/ros/replay_player.cpp)
target_link_libraries(behavior_replay behavior_ros ${catkin_LIBRARIES})
add_executable(behavior_recorder src/nodes/behavior_recorder.cpp)
target_link_libraries(behavior_recorder behavior_ros behavior_core_plugin_registry ${catkin_LIBRARIES})

add_executable(behavior_cli src/tool/behavior_cli.cpp src/tool/replay_command.cpp)
target_link_libraries(behavior_cli behavior_ros behavior_replay behavior_core_plugin_registry)

add_executable(behavior_tool src/tool/behavior_tool.cpp)
target_link_libraries(behavior_tool behavior_core behavior_core_plugin_registry)
target_include_directories(behavior_tool SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(behavior_tool ${catkin_EXPORTED_TARGETS})
target_compile_definitions(behavior_tool PRIVATE
  BEHAVIOR_DEFAULT_MIRROR_TABLE="${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots/humanoid_mirror.yaml")

# ./bench.sh core
add_executable(core_benchmark bench/core_benchmark.cpp)
target_link_libraries(core_benchmark behavior_core behavior_core_plugin_registry)
add_dependencies(core_benchmark ${catkin_EXPORTED_TARGETS})
# ./bench.sh sync
add_executable(sync_benchmark bench/sync_benchmark.cpp)
target_link_libraries(sync_benchmark behavior_ros behavior_core_plugin_registry)
add_executable(make_bench_tree bench/make_bench_tree.cpp)
target_link_libraries(make_bench_tree behavior_core behavior_core_plugin_registry)

install(TARGETS behavior_core behavior_core_plugin_registry behavior_sync behavior_ros behavior_robot_ros behavior_replay
  behavior_tool behavior_executor behavior_cli behavior_recorder
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# One line per leaf as it starts and ends, and a summary: the headless demo's output.
catkin_install_python(PROGRAMS scripts/behavior_progress DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest per feature; trees are written inline; no ROS master.
  foreach(feature field_declaration behavior_tree_ids json_files file_references bad_input mirror execute_after
                  tree_editor_mirror mirror_table_file operator_authority
                  edit_log authoring_report edit_history replay_timeline)
    catkin_add_gtest(test_${feature} test/test_${feature}.cpp)
    target_link_libraries(test_${feature} behavior_core gtest_main)
    add_dependencies(test_${feature} ${catkin_EXPORTED_TARGETS})
  endforeach()
  target_compile_definitions(test_mirror_table_file PRIVATE
    HUMANOID_MIRROR_TABLE="${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots/humanoid_mirror.yaml")
  catkin_add_gtest(test_sync_merge test/test_sync_merge.cpp)
  target_link_libraries(test_sync_merge behavior_sync gtest_main)

  # rostests: real roscore, real executor processes started by the tests.
  find_package(rostest REQUIRED)
  add_executable(lossy_relay test/lossy_relay.cpp)
  target_include_directories(lossy_relay SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(lossy_relay ${catkin_LIBRARIES})
  add_dependencies(lossy_relay ${catkin_EXPORTED_TARGETS})
  foreach(feature sync_convergence robot_keeps_task lossy_sync mirror_node authority_lease authoring_log undo_redo record_replay)
    add_rostest_gtest(test_${feature} test/${feature}.test test/test_${feature}.cpp test/ros_gtest_main.cpp)
    target_link_libraries(test_${feature} behavior_ros behavior_core_plugin_registry)
    add_dependencies(test_${feature} behavior_executor behavior_cli lossy_relay)
  endforeach()
  target_link_libraries(test_record_replay behavior_replay)
  add_dependencies(test_record_replay behavior_recorder)
  # Python: the leaf timeline the progress printer, the trials and the integration tests read.
  add_rostest(test/leaf_timeline.test)
endif()
