<?xml version="1.0"?>
<package format="2">
  <name>bullet_sim</name>
  <version>0.1.0</version>
  <description>Bullet simulator standing in for the humanoid: floating-base robot from URDF, articulated doors,
    tables and balls from world YAML files, a rasterized head camera with stereo-like depth noise, semantic
    detections, and disturbance services.</description>
  <maintainer email="dev@example.com">Behavior team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_srvs</depend>
  <depend>behavior_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>urdfdom</depend>
  <depend>bullet</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
