cmake_minimum_required(VERSION 3.10)
project(integration_tests)
# Built through the symlink src/integration_tests -> ../test/integration, so the workspace-level
# tests live in test/ and still run under catkin_make run_tests like every package's.
find_package(catkin REQUIRED)
catkin_package()

# Test-only helpers, runnable with rosrun from the source tree and installed beside the tests'
# launch pieces: door_sweep (seeded sweeps of a behavior), its per-run monitor and launch file,
# plot_balance.py (figures from the controller's /wbc/balance).
# trials (seeded episodes of the tasks: CSV, Markdown report, plots; its scoring: trials_report.py).
catkin_install_python(PROGRAMS scripts/door_sweep scripts/trials scripts/sweep_monitor.py scripts/plot_balance.py scripts/plot_arm_joints.py
  scripts/lever_frame_publisher.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/trials_report.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB _integration_tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/test/*.test)
  foreach(test_file ${_integration_tests})
    add_rostest(${test_file})
  endforeach()
endif()
