cmake_minimum_required(VERSION 3.10)
project(scene_objects_plugins)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS behavior_core behavior_msgs geometry_msgs nodelet pluginlib roscpp sensor_msgs
                                        std_msgs tf2_ros tf2_eigen visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(PCL REQUIRED COMPONENTS common segmentation filters)
find_package(octomap REQUIRED)
find_package(Ceres REQUIRED)  # the door's hinge fit (hinge_fit.cpp only)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES scene_objects scene_objects_plugin_registry scene_hsv_detector
  CATKIN_DEPENDS behavior_core behavior_msgs geometry_msgs pluginlib roscpp sensor_msgs std_msgs tf2_ros tf2_eigen
                 visualization_msgs
  DEPENDS EIGEN3
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})

# The scene: persistent detections, mask centroids, object types, the scene and SceneAction.
# Message types but no ros/ros.h; unit-tested without a master.
add_library(scene_objects
  src/approach_table.cpp
  src/composite_frame.cpp
  src/detected_object.cpp
  src/door_object.cpp
  src/door_frame.cpp
  src/door_route.cpp
  src/mask_points.cpp
  src/object_stable_condition.cpp
  src/occupancy_map.cpp
  src/object_type_registry.cpp
  src/persistent_detections.cpp
  src/plane_fit.cpp
  src/region_clear_condition.cpp
  src/scene.cpp
  src/scene_action.cpp
  src/scene_configuration.cpp
  src/scene_image_update.cpp
  src/scene_shape_queries.cpp
  src/shape_contains_condition.cpp
  src/shape_fields.cpp
  src/scene_object.cpp
  src/shape_count.cpp
  src/hinge_fit.cpp
)
target_link_libraries(scene_objects ${catkin_LIBRARIES} ${PCL_LIBRARIES} ${OCTOMAP_LIBRARIES} Ceres::ceres
                      nlohmann_json::nlohmann_json)
# The shape count's loop is vectorized at -O3 only (GCC 12 at -O2 leaves it scalar: 4.4 against 0.7 ms
# on a 921,600-point cloud, docs/benchmarks.md).
set_source_files_properties(src/shape_count.cpp PROPERTIES COMPILE_OPTIONS "-O3")
add_dependencies(scene_objects ${catkin_EXPORTED_TARGETS})

# The plugins (object types, SceneAction). Nothing links it: pluginlib loads it, so its factories
# are registered once.
add_library(scene_objects_plugins src/plugin_exports.cpp)
target_link_libraries(scene_objects_plugins scene_objects ${catkin_LIBRARIES})

# Object types from pluginlib, apart from the core so it stays free of ROS.
add_library(scene_objects_plugin_registry src/plugin_object_type_registry.cpp)
target_link_libraries(scene_objects_plugin_registry scene_objects ${catkin_LIBRARIES})

# The thin ROS side: subscriptions, tf2 in and out, loaded by the executor through pluginlib.
add_library(scene_objects_ros src/ros/ros_scene_provider.cpp)
target_link_libraries(scene_objects_ros scene_objects_plugin_registry ${catkin_LIBRARIES})

# The OpenCV color-ball detector (no ROS) and its node, publishing detections beside the simulator's.
add_library(scene_hsv_detector src/hsv_ball_detector.cpp)
target_link_libraries(scene_hsv_detector ${OpenCV_LIBS})
add_library(scene_hsv_detector_ros STATIC src/ros/hsv_ball_detector_ros.cpp)
set_target_properties(scene_hsv_detector_ros PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(scene_hsv_detector_ros scene_hsv_detector ${catkin_LIBRARIES})
add_dependencies(scene_hsv_detector_ros ${catkin_EXPORTED_TARGETS})
add_executable(hsv_ball_detector src/ros/hsv_ball_detector_node.cpp)
target_link_libraries(hsv_ball_detector scene_hsv_detector_ros ${catkin_LIBRARIES})
# ... and as a nodelet, for the robot's manager beside the simulator's camera.
add_library(scene_objects_nodelets src/ros/hsv_ball_detector_nodelet.cpp)
target_link_libraries(scene_objects_nodelets scene_hsv_detector_ros ${catkin_LIBRARIES})
add_executable(hsv_ball_detector_benchmark src/hsv_ball_detector_benchmark.cpp)
target_link_libraries(hsv_ball_detector_benchmark scene_hsv_detector)
add_executable(shape_count_benchmark src/shape_count_benchmark.cpp)
target_link_libraries(shape_count_benchmark scene_objects ${PCL_LIBRARIES})
add_executable(scene_benchmark src/scene_benchmark.cpp)
target_include_directories(scene_benchmark PRIVATE test)  # the synthetic door image the tests use too
target_link_libraries(scene_benchmark scene_objects)

# The operator's first-person overlay (OpenCV, no ROS) and its node.
add_library(scene_overlay src/scene_overlay.cpp src/selected_goal_markers.cpp)
target_link_libraries(scene_overlay ${OpenCV_LIBS})
add_dependencies(scene_overlay ${catkin_EXPORTED_TARGETS})  # shape_count.h reaches the message headers
add_executable(scene_overlay_node src/ros/scene_overlay_node.cpp)
set_target_properties(scene_overlay_node PROPERTIES OUTPUT_NAME scene_overlay)
target_link_libraries(scene_overlay_node scene_overlay ${catkin_LIBRARIES})
add_dependencies(scene_overlay_node ${catkin_EXPORTED_TARGETS})
add_executable(scene_overlay_benchmark src/scene_overlay_benchmark.cpp)
target_link_libraries(scene_overlay_benchmark scene_overlay)

install(TARGETS scene_objects scene_objects_plugins scene_objects_plugin_registry scene_objects_ros scene_hsv_detector
                scene_objects_nodelets hsv_ball_detector hsv_ball_detector_benchmark shape_count_benchmark scene_overlay scene_overlay_node
                scene_overlay_benchmark scene_benchmark
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES behavior_core_plugins.xml scene_object_types.xml nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest per feature, no ROS master.
  foreach(feature persistent_detections mask_points detected_object composite_frame approach_table door_object door_frame door_route hinge_fit shape_count shape_contains_condition object_stable_condition occupancy_map region_clear_condition scene scene_action scene_image_update)
    catkin_add_gtest(test_${feature} test/test_${feature}.cpp)
    target_link_libraries(test_${feature} scene_objects gtest_main)
  endforeach()
  catkin_add_gtest(test_hsv_ball_detector test/test_hsv_ball_detector.cpp)
  target_link_libraries(test_hsv_ball_detector scene_hsv_detector gtest_main)
  catkin_add_gtest(test_scene_overlay test/test_scene_overlay.cpp)
  target_link_libraries(test_scene_overlay scene_overlay gtest_main)
  catkin_add_gtest(test_selected_goal_markers test/test_selected_goal_markers.cpp)
  target_link_libraries(test_selected_goal_markers scene_overlay gtest_main)
  # Everything this package exports loads by name through pluginlib.
  catkin_add_gtest(test_scene_plugin_loading test/test_scene_plugin_loading.cpp)
  target_link_libraries(test_scene_plugin_loading scene_objects_plugin_registry ${catkin_LIBRARIES} gtest_main)
  add_dependencies(test_scene_plugin_loading scene_objects_plugins scene_objects_ros)
  target_compile_definitions(test_scene_plugin_loading PRIVATE
    OBJECT_TYPES_XML="${CMAKE_CURRENT_SOURCE_DIR}/scene_object_types.xml")

  # On the real simulator: the scene, fed by the camera, publishes scene/<ball> where the ball is.
  find_package(rostest REQUIRED)
  add_rostest(test/scene_ball_frame.test DEPENDENCIES scene_objects_plugins scene_objects_ros)
  # The OpenCV color detector alone feeds the scene: frames on balls of the right color.
  add_rostest(test/scene_color_balls.test DEPENDENCIES scene_objects_plugins scene_objects_ros hsv_ball_detector)
  # From the cloud and the soles alone: the approach frame on the table's near edge.
  add_rostest(test/scene_approach_table.test DEPENDENCIES scene_objects_plugins scene_objects_ros)
endif()
