<?xml version="1.0"?>
<package format="2">
  <name>humanoid_wbc</name>
  <version>0.1.0</version>
  <description>Whole-body controller standing in for the humanoid's controller: footstep plans and
    asynchronous body-part commands (jointspace, taskspace, trajectories) combined by a whole-body
    weighted least-squares IK with a walking pattern generator, driving the robot's joint servos.</description>
  <maintainer email="dev@example.com">Behavior team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>behavior_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>kdl_parser</depend>
  <depend>orocos_kdl</depend>
  <depend>urdfdom</depend>
  <depend>eigen</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <exec_depend>bullet_sim</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>robot_state_publisher</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
