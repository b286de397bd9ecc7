cmake_minimum_required(VERSION 3.10)
project(humanoid_wbc)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs std_msgs geometry_msgs behavior_msgs
  tf2 tf2_ros tf2_eigen tf2_geometry_msgs kdl_parser nodelet pluginlib)
find_package(Eigen3 REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES humanoid_wbc
  CATKIN_DEPENDS roscpp sensor_msgs std_msgs geometry_msgs behavior_msgs
  DEPENDS EIGEN3)

# Core library: robot model, whole-body IK, command manager, walking. No ROS headers (kdl_parser
# only for reading the URDF string).
file(GLOB WALKING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/walking/*.cpp)
set(CORE_SOURCES
  src/balance_monitor.cpp
  src/body_parts.cpp
  src/command_status_ledger.cpp
  src/controller_parameters.cpp
  src/fall_monitor.cpp
  src/feed_forward.cpp
  src/floor_pose.cpp
  src/kinematic_robot.cpp
  src/robot_model.cpp
  src/whole_body_ik.cpp
  src/part_command.cpp
  src/part_command_queue.cpp
  src/motion_interpolation.cpp
  src/part_executor.cpp
  src/stance_correction.cpp
  src/swing_aim.cpp
  src/walking_coordinator.cpp
  src/walking_posture.cpp
  src/weight_shift.cpp
  src/whole_body_controller.cpp)
# Walking needs the generator and the stabilizer; without them the controller stands and refuses
# footstep plans.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/walking/walking_pattern_generator.cpp AND
   EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/walking/balance_stabilizer.cpp)
  list(APPEND CORE_SOURCES src/locomotion_walking.cpp)
else()
  list(APPEND CORE_SOURCES src/locomotion_standing.cpp)
endif()
add_library(humanoid_wbc ${CORE_SOURCES} ${WALKING_SOURCES})
target_include_directories(humanoid_wbc PUBLIC include ${EIGEN3_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_include_directories(humanoid_wbc PRIVATE ${catkin_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(humanoid_wbc ${orocos_kdl_LIBRARIES} ${catkin_LIBRARIES} ${urdfdom_LIBRARIES})

# Thin ROS node.
# The ROS side shared by the controller node and its kinematic preview.
add_library(humanoid_wbc_ros STATIC
  src/nodes/controller_topics.cpp
  src/nodes/wbc_parameters.cpp
  src/nodes/message_conversion.cpp)
set_target_properties(humanoid_wbc_ros PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(humanoid_wbc_ros PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(humanoid_wbc_ros humanoid_wbc ${catkin_LIBRARIES})
add_dependencies(humanoid_wbc_ros ${catkin_EXPORTED_TARGETS})

add_executable(wbc src/nodes/wbc_main.cpp src/nodes/wbc_node.cpp)
target_include_directories(wbc PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(wbc humanoid_wbc_ros humanoid_wbc ${catkin_LIBRARIES})

# The controller as a nodelet (robot.launch loads it beside the simulator's).
add_library(humanoid_wbc_nodelets src/nodes/wbc_nodelet.cpp src/nodes/wbc_node.cpp)
target_include_directories(humanoid_wbc_nodelets PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(humanoid_wbc_nodelets humanoid_wbc_ros humanoid_wbc ${catkin_LIBRARIES})
add_dependencies(humanoid_wbc_nodelets ${catkin_EXPORTED_TARGETS})

add_executable(wbc_preview src/nodes/wbc_preview_main.cpp src/nodes/wbc_preview_node.cpp)
target_include_directories(wbc_preview PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(wbc_preview humanoid_wbc_ros humanoid_wbc ${catkin_LIBRARIES})

# Control-tick cost for ./bench.sh wbc (no ROS).
add_executable(wbc_benchmark src/wbc_benchmark.cpp)
target_link_libraries(wbc_benchmark humanoid_wbc)

install(TARGETS wbc wbc_preview wbc_benchmark RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(TARGETS humanoid_wbc humanoid_wbc_nodelets LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core gtests (no master).
  catkin_add_gtest(test_humanoid_wbc_core
    test/test_robot_model.cpp
    test/test_command_status_ledger.cpp
    test/test_whole_body_ik.cpp
    test/test_part_command_queue.cpp
    test/test_whole_body_controller.cpp
    test/test_kinematic_robot.cpp
    test/test_stance_correction.cpp
    test/test_controller_parameters.cpp
    test/test_expected_completion.cpp
    test/test_arm_compliance.cpp
    test/test_fall_monitor.cpp
    test/test_feed_forward.cpp
    test/test_swing_aim.cpp
    test/test_walking_coordinator.cpp
    test/test_walking_posture.cpp
    test/test_weight_shift.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  if(TARGET test_humanoid_wbc_core)
    target_link_libraries(test_humanoid_wbc_core humanoid_wbc ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(test_humanoid_wbc_core PRIVATE
      HUMANOID_WBC_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  endif()
  # Rostests on the real simulator.
  find_package(rostest REQUIRED)
  foreach(rostest_name wbc_arms wbc_legs wbc_walking)
    add_executable(test_${rostest_name} EXCLUDE_FROM_ALL test/test_${rostest_name}.cpp test/test_main_ros.cpp)
    target_include_directories(test_${rostest_name} PRIVATE ${catkin_INCLUDE_DIRS} ${GTEST_INCLUDE_DIRS})
    target_link_libraries(test_${rostest_name} ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
    add_dependencies(test_${rostest_name} ${catkin_EXPORTED_TARGETS})
    add_dependencies(tests test_${rostest_name})
    add_rostest(test/${rostest_name}.test DEPENDENCIES test_${rostest_name} wbc)
  endforeach()
  # The walking test binary, run alone on the doorway world.
  add_rostest(test/wbc_doorway.test DEPENDENCIES test_wbc_walking wbc)

  # One gtest per walking test file (the walking generator's own tests); none is fine.
  file(GLOB WALKING_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/walking/test_*.cpp)
  foreach(test_file ${WALKING_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    catkin_add_gtest(walking_${test_name} ${test_file}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
    if(TARGET walking_${test_name})
      target_link_libraries(walking_${test_name} humanoid_wbc ${GTEST_MAIN_LIBRARIES})
      target_compile_definitions(walking_${test_name} PRIVATE
        HUMANOID_WBC_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
    endif()
  endforeach()
endif()
