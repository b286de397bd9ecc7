<library path="lib/libhumanoid_wbc_nodelets">
  <class name="humanoid_wbc/Wbc" type="humanoid_wbc::WbcNodelet" base_class_type="nodelet::Nodelet">
    <description>The whole-body controller (the `wbc` node's topics and ~parameters) in a nodelet manager.</description>
  </class>
</library>
