cmake_minimum_required(VERSION 3.10)
project(behavior_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS pluginlib roslib)
find_package(nlohmann_json 3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES behavior_core behavior_core_plugin_registry
  CATKIN_DEPENDS pluginlib roslib
)

include_directories(include)

# The model, execution semantics and persistence: no ROS headers, unit-tested without a master.
add_library(behavior_core
  src/behavior_files.cpp
  src/behavior_tree.cpp
  src/dry_run.cpp
  src/field.cpp
  src/node_definition.cpp
  src/node_state.cpp
  src/node_type_registry.cpp
  src/problem.cpp
  src/tree_executor.cpp
  src/tree_outline.cpp
  src/tree_validation.cpp
)
target_link_libraries(behavior_core nlohmann_json::nlohmann_json)

# Node types from pluginlib, kept apart so the core stays free of ROS.
add_library(behavior_core_plugin_registry src/plugin_node_type_registry.cpp)
target_include_directories(behavior_core_plugin_registry SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(behavior_core_plugin_registry behavior_core ${catkin_LIBRARIES})

add_executable(behavior_tool src/tool/behavior_tool.cpp)
target_link_libraries(behavior_tool behavior_core behavior_core_plugin_registry)

# ./bench.sh core
add_executable(core_benchmark bench/core_benchmark.cpp)
target_link_libraries(core_benchmark behavior_core behavior_core_plugin_registry)

install(TARGETS behavior_core behavior_core_plugin_registry behavior_tool
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # One gtest per feature; trees are written inline; no ROS master.
  foreach(feature field_declaration behavior_tree_ids json_files file_references bad_input)
    catkin_add_gtest(test_${feature} test/test_${feature}.cpp)
    target_link_libraries(test_${feature} behavior_core gtest_main)
  endforeach()
endif()
