cmake_minimum_required(VERSION 3.10)
project(rviz_behavior_panel)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS behavior_core behavior_msgs geometry_msgs interactive_markers roscpp rviz pluginlib
  std_msgs tf2 tf2_geometry_msgs tf2_ros visualization_msgs)
find_package(Qt5 REQUIRED COMPONENTS Core Widgets)
find_package(nlohmann_json 3 REQUIRED)
set(CMAKE_AUTOMOC ON)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rviz_behavior_panel_scene rviz_behavior_panel_widgets
  CATKIN_DEPENDS behavior_core behavior_msgs geometry_msgs interactive_markers roscpp rviz std_msgs tf2 visualization_msgs
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

# Qt models and editors over behavior_core's tree: no ROS, no rviz, unit-tested offscreen.
add_library(rviz_behavior_panel_models
  include/rviz_behavior_panel/tree_item_model.h
  include/rviz_behavior_panel/field_editor.h
  include/rviz_behavior_panel/node_inspector.h
  src/node_status_text.cpp
  src/tree_item_model.cpp
  src/field_editor.cpp
  src/field_editors.cpp
  src/node_inspector.cpp
  src/unsaved_changes.cpp
  src/subtree_json.cpp
  include/rviz_behavior_panel/unsaved_changes.h
  include/rviz_behavior_panel/scene_panel_widget.h
  src/scene_panel_widget.cpp
  include/rviz_behavior_panel/replay_timeline_widget.h
  src/replay_timeline_widget.cpp
)
target_link_libraries(rviz_behavior_panel_models Qt5::Widgets nlohmann_json::nlohmann_json ${catkin_LIBRARIES})
add_dependencies(rviz_behavior_panel_models ${catkin_EXPORTED_TARGETS})  # the scene panel's messages

# The 3D authoring scene from the nodes' fields: markers and gizmo math. No Qt, no rviz, no ROS node.
add_library(rviz_behavior_panel_scene
  include/rviz_behavior_panel/authoring_geometry.h
  include/rviz_behavior_panel/scene_markers.h
  include/rviz_behavior_panel/gizmo_pose.h
  src/authoring_geometry.cpp
  src/scene_markers.cpp
  src/gizmo_pose.cpp
)
set_target_properties(rviz_behavior_panel_scene PROPERTIES AUTOMOC OFF)
target_link_libraries(rviz_behavior_panel_scene nlohmann_json::nlohmann_json ${catkin_LIBRARIES})
add_dependencies(rviz_behavior_panel_scene ${catkin_EXPORTED_TARGETS})

# The panel widget over an OperatorReplica: ROS, but no rviz, so the benchmark can run it alone.
add_library(rviz_behavior_panel_widgets
  include/rviz_behavior_panel/execution_toolbar.h
  include/rviz_behavior_panel/authority_bar.h
  include/rviz_behavior_panel/structure_toolbar.h
  include/rviz_behavior_panel/behavior_panel_widget.h
  include/rviz_behavior_panel/panel_test_hook.h
  src/execution_toolbar.cpp
  src/authority_bar.cpp
  src/structure_toolbar.cpp
  include/rviz_behavior_panel/undo_redo_bar.h
  src/undo_redo_bar.cpp
  src/behavior_panel_widget.cpp
  src/behavior_panel_structure_edits.cpp
  src/panel_test_hook.cpp
  include/rviz_behavior_panel/scene_panel_test_hook.h
  src/scene_panel_test_hook.cpp
  include/rviz_behavior_panel/refusal_listener.h
  src/refusal_listener.cpp
  include/rviz_behavior_panel/scene_publisher.h
  include/rviz_behavior_panel/pose_gizmo.h
  include/rviz_behavior_panel/footstep_gizmos.h
  src/scene_publisher.cpp
  src/pose_gizmo.cpp
  src/footstep_gizmos.cpp
  src/behavior_panel_read_only.cpp
  include/rviz_behavior_panel/replay_panel_widget.h
  src/replay_panel_widget.cpp
)
target_link_libraries(rviz_behavior_panel_widgets rviz_behavior_panel_models rviz_behavior_panel_scene ${catkin_LIBRARIES})
add_dependencies(rviz_behavior_panel_widgets ${catkin_EXPORTED_TARGETS})

# The rviz plugin: the panel and its export, nothing else.
add_library(rviz_behavior_panel
  include/rviz_behavior_panel/behavior_panel.h
  src/behavior_panel.cpp
  include/rviz_behavior_panel/scene_panel.h
  src/scene_panel.cpp
  include/rviz_behavior_panel/replay_panel.h
  src/replay_panel.cpp
  src/plugin_export.cpp
)
target_link_libraries(rviz_behavior_panel rviz_behavior_panel_widgets ${catkin_LIBRARIES})

# ./bench.sh panel
add_executable(panel_benchmark bench/panel_benchmark.cpp)
target_link_libraries(panel_benchmark rviz_behavior_panel_widgets)

install(TARGETS rviz_behavior_panel rviz_behavior_panel_models rviz_behavior_panel_scene rviz_behavior_panel_widgets panel_benchmark
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES plugin_description.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The models against the example behavior, offscreen, without a ROS master.
  catkin_add_gtest(test_panel_models test/test_panel_models.cpp)
  find_package(Qt5 REQUIRED COMPONENTS Test)
  target_link_libraries(test_panel_models rviz_behavior_panel_models Qt5::Test)
  target_compile_definitions(test_panel_models PRIVATE BEHAVIORS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/behaviors")

  # The scene panel's tables and edit requests, offscreen, no master.
  catkin_add_gtest(test_scene_panel_widget test/test_scene_panel_widget.cpp)
  target_link_libraries(test_scene_panel_widget rviz_behavior_panel_models Qt5::Test)

  # The replay timeline's buttons and slider, offscreen, no master.
  catkin_add_gtest(test_replay_timeline_widget test/test_replay_timeline_widget.cpp)
  target_link_libraries(test_replay_timeline_widget rviz_behavior_panel_models Qt5::Test)

  # The panel widget's keyboard routing, offscreen, no master.
  catkin_add_gtest(test_panel_shortcuts test/test_panel_shortcuts.cpp)
  target_link_libraries(test_panel_shortcuts rviz_behavior_panel_widgets Qt5::Test)

  # Node types that use the scene's field names (pose goals, footsteps, screw axes), for the tests
  # only: test/fixture/panel_test_nodes is a package the tests put on ROS_PACKAGE_PATH.
  add_library(panel_scene_test_nodes test/scene_test_node_types.cpp)
  set_target_properties(panel_scene_test_nodes PROPERTIES AUTOMOC OFF)
  target_link_libraries(panel_scene_test_nodes ${catkin_LIBRARIES})

  # Markers and gizmo writes from field declarations, no master.
  catkin_add_gtest(test_scene_markers test/test_scene_markers.cpp)
  set_target_properties(test_scene_markers PROPERTIES AUTOMOC OFF)
  target_link_libraries(test_scene_markers rviz_behavior_panel_scene panel_scene_test_nodes)

  # The same contract against the real action types (behavior_nodes_plugins, loaded by pluginlib).
  catkin_add_gtest(test_scene_action_types test/test_scene_action_types.cpp)
  set_target_properties(test_scene_action_types PROPERTIES AUTOMOC OFF)
  target_link_libraries(test_scene_action_types rviz_behavior_panel_scene behavior_core_plugin_registry)

  # Real roscore, real executor, real rviz under Xvfb driven through the panels' test hooks.
  find_package(rostest REQUIRED)
  set(PANEL_ARTIFACTS ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/screenshots)
  catkin_add_executable_with_gtest(test_panel_in_rviz test/test_panel_in_rviz.cpp)
  add_rostest(test/panel_in_rviz.test ARGS artifacts:=${PANEL_ARTIFACTS} DEPENDENCIES test_panel_in_rviz)
  target_link_libraries(test_panel_in_rviz rviz_behavior_panel_models behavior_ros behavior_core_plugin_registry ${catkin_LIBRARIES})
  add_dependencies(test_panel_in_rviz rviz_behavior_panel panel_benchmark)

  # The 3D scene in a real rviz: markers from the test node types' fields, gizmo feedback, mirroring;
  # a second rviz process editing concurrently.
  catkin_add_executable_with_gtest(test_scene_in_rviz test/test_scene_in_rviz.cpp)
  add_rostest(test/scene_in_rviz.test ARGS artifacts:=${PANEL_ARTIFACTS} DEPENDENCIES test_scene_in_rviz)
  set_target_properties(test_scene_in_rviz PROPERTIES AUTOMOC OFF)
  target_compile_definitions(test_scene_in_rviz PRIVATE FIXTURE_PACKAGES="${CMAKE_CURRENT_SOURCE_DIR}/test/fixture")
  target_link_libraries(test_scene_in_rviz rviz_behavior_panel_models behavior_ros behavior_core_plugin_registry ${catkin_LIBRARIES})
  add_dependencies(test_scene_in_rviz rviz_behavior_panel panel_scene_test_nodes)

  # Two scene panels in a real rviz on a real executor's behavior scene (python test, hooks in the plugin).
  add_rostest(test/scene_panel_in_rviz.test ARGS artifacts:=${PANEL_ARTIFACTS} DEPENDENCIES rviz_behavior_panel)

  # The replay panel driving a real player (behavior_cli replay of a run recorded in the test), offscreen.
  catkin_add_executable_with_gtest(test_replay_panel test/test_replay_panel.cpp)
  add_rostest(test/replay_panel.test DEPENDENCIES test_replay_panel)
  target_link_libraries(test_replay_panel rviz_behavior_panel_widgets Qt5::Test ${catkin_LIBRARIES})
endif()
