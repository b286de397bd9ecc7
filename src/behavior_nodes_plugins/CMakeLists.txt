cmake_minimum_required(VERSION 3.10)
project(behavior_nodes_plugins)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(catkin REQUIRED COMPONENTS behavior_core pluginlib)

catkin_package(INCLUDE_DIRS include LIBRARIES behavior_nodes_plugins CATKIN_DEPENDS behavior_core pluginlib)

include_directories(include ${catkin_INCLUDE_DIRS})

add_library(behavior_nodes_plugins
  src/goto_executor.cpp
  src/wait_executor.cpp
  src/plugin_exports.cpp
)
target_link_libraries(behavior_nodes_plugins ${catkin_LIBRARIES})

install(TARGETS behavior_nodes_plugins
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
  # The tool needs these plugins, so its test lives here.
  catkin_add_gtest(test_behavior_tool test/test_behavior_tool.cpp)
  target_compile_definitions(test_behavior_tool PRIVATE WORKSPACE_DIR="${CMAKE_SOURCE_DIR}/..")
  target_link_libraries(test_behavior_tool gtest_main)
  add_dependencies(test_behavior_tool behavior_nodes_plugins)
endif()
