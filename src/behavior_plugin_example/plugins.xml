<library path="lib/libbehavior_plugin_example">
  <class name="behavior_plugin_example/CountTicks" type="behavior_plugin_example::CountTicksType" base_class_type="behavior_core::NodeType"/>
</library>
