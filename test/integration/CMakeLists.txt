cmake_minimum_required(VERSION 3.10)
project(integration_tests)
# Built through the symlink src/integration_tests -> ../test/integration, so the workspace-level
# tests live in test/ and still run under catkin_make run_tests like every package's.
find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB _integration_tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/test/*.test)
  foreach(test_file ${_integration_tests})
    add_rostest(${test_file})
  endforeach()
endif()
