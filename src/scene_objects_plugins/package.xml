<?xml version="1.0"?>
<package format="2">
  <name>scene_objects_plugins</name>
  <version>0.1.0</version>
  <description>
    The behavior scene: persistent detections from the head camera's detections and point cloud,
    scene object types as pluginlib plugins (DetectedObject, CompositeFrame), the scene that
    publishes each object as a tf2 frame scene/&lt;name&gt;, the SceneAction node type, and the
    scene provider the behavior executor loads by name. The core library does not include ros/ros.h.
  </description>
  <maintainer email="dev@example.com">Behavior team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>behavior_core</depend>
  <depend>behavior_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>libpcl-all-dev</depend>
  <depend>liboctomap-dev</depend>
  <depend>libceres-dev</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>humanoid_wbc</test_depend>
  <test_depend>bullet_sim</test_depend>
  <test_depend>behavior_nodes_plugins</test_depend>
  <export>
    <!-- SceneAction (behavior_core::NodeType) and the ROS scene (behavior_core::SceneProvider) -->
    <behavior_core plugin="${prefix}/behavior_core_plugins.xml"/>
    <!-- DetectedObject, CompositeFrame (scene_objects_plugins::SceneObjectType) -->
    <scene_objects_plugins plugin="${prefix}/scene_object_types.xml"/>
    <!-- HsvBallDetector (nodelet::Nodelet) -->
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
