<launch>
  <!-- A recorded run (executor.launch record:=true) played back read-only: behavior_cli replay under
       ns (default /replay) and, with rviz:=true, rviz with the Replay panel (timeline and replayed tree)
       and the 3D scene of the replay time; rviz's /tf and /tf_static are remapped to the replay's, so
       the live tf tree is untouched and a live system may run beside it.
       roslaunch launch/replay.launch bag:=$HOME/.ros/behavior_recordings/behavior_<date>.bag -->
  <arg name="bag"/>
  <arg name="rate" default="1.0"/>
  <arg name="ns" default="/replay"/>
  <arg name="rviz" default="true"/>
  <param name="robot_description" textfile="$(dirname)/../config/robots/humanoid.urdf"/>
  <node pkg="behavior_core" type="behavior_cli" name="behavior_replay" output="screen" required="true"
        args="replay $(arg bag) --rate $(arg rate) --ns $(arg ns)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="replay_rviz" args="-d $(dirname)/../config/rviz/replay.rviz"
        required="false" output="screen">
    <remap from="/tf" to="$(arg ns)/tf"/>
    <remap from="/tf_static" to="$(arg ns)/tf_static"/>
  </node>
</launch>
