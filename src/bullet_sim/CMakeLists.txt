cmake_minimum_required(VERSION 3.10)
project(bullet_sim)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS roscpp rosgraph_msgs sensor_msgs geometry_msgs std_srvs behavior_msgs tf2_ros tf2_eigen
  nodelet pluginlib)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
# Double-precision Bullet: long kinematic chains and 1 kHz contacts are steadier in float64.
pkg_check_modules(BULLET REQUIRED bullet-float64)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES bullet_sim
  CATKIN_DEPENDS roscpp sensor_msgs geometry_msgs behavior_msgs
  DEPENDS EIGEN3)

# Core library: physics, worlds, camera, detections. No ROS headers.
add_library(bullet_sim
  src/world_description.cpp
  src/rigid_object.cpp
  src/joint_servo.cpp
  src/robot_config.cpp
  src/robot_model.cpp
  src/door.cpp
  src/physics_world.cpp
  src/contact_report.cpp
  src/grasp_manager.cpp
  src/camera_config.cpp
  src/rasterizer.cpp
  src/depth_noise.cpp
  src/detector.cpp)
target_include_directories(bullet_sim PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_include_directories(bullet_sim PRIVATE src ${BULLET_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_compile_options(bullet_sim PRIVATE ${BULLET_CFLAGS_OTHER})
target_link_libraries(bullet_sim PRIVATE ${BULLET_LIBRARIES} ${urdfdom_LIBRARIES} yaml-cpp)

# Thin ROS wrappers: the sim node, run by the `sim` executable and by the bullet_sim/Sim nodelet.
add_library(bullet_sim_node STATIC
  src/nodes/sim_node.cpp
  src/nodes/robot_interface.cpp
  src/nodes/ground_truth_publisher.cpp
  src/nodes/camera_publisher.cpp
  src/nodes/sim_services.cpp)
set_target_properties(bullet_sim_node PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(bullet_sim_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(bullet_sim_node bullet_sim ${catkin_LIBRARIES})
add_dependencies(bullet_sim_node ${catkin_EXPORTED_TARGETS})

add_executable(sim src/nodes/sim_main.cpp)
target_include_directories(sim PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(sim bullet_sim_node bullet_sim ${catkin_LIBRARIES})

add_library(bullet_sim_nodelets src/nodes/sim_nodelet.cpp)
target_include_directories(bullet_sim_nodelets PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(bullet_sim_nodelets bullet_sim_node bullet_sim ${catkin_LIBRARIES})

add_executable(joint_hold src/nodes/joint_hold_main.cpp)
target_include_directories(joint_hold PRIVATE ${catkin_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(joint_hold bullet_sim ${catkin_LIBRARIES} ${urdfdom_LIBRARIES})
add_dependencies(joint_hold ${catkin_EXPORTED_TARGETS})

# Camera timing for ./bench.sh sim (no ROS).
add_executable(camera_benchmark src/camera_benchmark.cpp)
target_link_libraries(camera_benchmark bullet_sim)

install(TARGETS sim joint_hold camera_benchmark RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS bullet_sim bullet_sim_nodelets LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_bullet_sim_core
    test/test_world_description.cpp
    test/test_joint_servo.cpp
    test/test_door_physics.cpp
    test/test_objects_physics.cpp
    test/test_robot_model.cpp
    test/test_camera.cpp
    test/test_grasp.cpp
    test/test_contacts.cpp
    test/test_main.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  if(TARGET test_bullet_sim_core)
    target_link_libraries(test_bullet_sim_core bullet_sim)
    target_compile_definitions(test_bullet_sim_core PRIVATE
      BULLET_SIM_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  endif()
  find_package(rostest REQUIRED)
  add_executable(test_sim_node EXCLUDE_FROM_ALL test/test_sim_node.cpp test/test_main_ros.cpp)
  target_include_directories(test_sim_node PRIVATE ${catkin_INCLUDE_DIRS} ${GTEST_INCLUDE_DIRS})
  target_link_libraries(test_sim_node ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(test_sim_node ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests test_sim_node)
  add_rostest(test/sim_node.test DEPENDENCIES test_sim_node sim joint_hold)
  add_executable(test_sim_waits_for_command EXCLUDE_FROM_ALL test/test_sim_waits_for_command.cpp test/test_main_ros.cpp)
  target_include_directories(test_sim_waits_for_command PRIVATE ${catkin_INCLUDE_DIRS} ${GTEST_INCLUDE_DIRS})
  target_link_libraries(test_sim_waits_for_command ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(test_sim_waits_for_command ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests test_sim_waits_for_command)
  add_rostest(test/sim_waits_for_command.test DEPENDENCIES test_sim_waits_for_command sim)
  add_executable(test_sim_seed_support EXCLUDE_FROM_ALL test/test_sim_seed_support.cpp)
  target_include_directories(test_sim_seed_support PRIVATE ${catkin_INCLUDE_DIRS} ${GTEST_INCLUDE_DIRS})
  target_link_libraries(test_sim_seed_support bullet_sim ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(test_sim_seed_support ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests test_sim_seed_support)
  add_rostest(test/sim_seed_support.test DEPENDENCIES test_sim_seed_support sim)
endif()
