<library path="lib/libbehavior_nodes_plugins">
  <class name="Sequence" type="behavior_nodes_plugins::SequenceType" base_class_type="behavior_core::NodeType">
    <description>Groups leaves into a subsequence.</description>
  </class>
  <class name="Fallback" type="behavior_nodes_plugins::FallbackType" base_class_type="behavior_core::NodeType">
    <description>A try (its first concurrent group) and a catch, skipped when the try succeeds.</description>
  </class>
  <class name="Goto" type="behavior_nodes_plugins::GotoType" base_class_type="behavior_core::NodeType">
    <description>Makes the named node's first leaf next for execution.</description>
  </class>
  <class name="Checkpoint" type="behavior_nodes_plugins::CheckpointType" base_class_type="behavior_core::NodeType">
    <description>A named no-op.</description>
  </class>
  <class name="Wait" type="behavior_nodes_plugins::WaitType" base_class_type="behavior_core::NodeType">
    <description>Waits for a duration.</description>
  </class>
</library>
