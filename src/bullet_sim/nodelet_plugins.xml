<library path="lib/libbullet_sim_nodelets">
  <class name="bullet_sim/Sim" type="bullet_sim::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>The Bullet simulator (the `sim` node's topics, services and ~parameters) in a nodelet manager.</description>
  </class>
</library>
