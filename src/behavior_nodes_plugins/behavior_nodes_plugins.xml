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
  <class name="WalkAction" type="behavior_nodes_plugins::WalkActionType" base_class_type="behavior_core::NodeType">
    <description>Walks to a goal stance (turn-walk-turn) or along authored footsteps relative to parentFrame.</description>
  </class>
  <class name="ArmAction" type="behavior_nodes_plugins::ArmActionType" base_class_type="behavior_core::NodeType">
    <description>Moves an arm to a joint goal (preset or angles) or its palm to a pose relative to parentFrame.</description>
  </class>
  <class name="ScrewPrimitiveAction" type="behavior_nodes_plugins::ScrewPrimitiveActionType" base_class_type="behavior_core::NodeType">
    <description>Moves a palm along a helix about an object-centric axis (turn a lever, swing a panel).</description>
  </class>
  <class name="HandAction" type="behavior_nodes_plugins::HandActionType" base_class_type="behavior_core::NodeType">
    <description>Opens or closes a hand: a grip preset or six joint angles.</description>
  </class>
  <class name="NeckAction" type="behavior_nodes_plugins::NeckActionType" base_class_type="behavior_core::NodeType">
    <description>Points the head: neck joint angles or a head orientation relative to parentFrame.</description>
  </class>
  <class name="SpineAction" type="behavior_nodes_plugins::SpineActionType" base_class_type="behavior_core::NodeType">
    <description>Bends the torso: spine joint angles or a chest orientation relative to parentFrame.</description>
  </class>
  <class name="PelvisAction" type="behavior_nodes_plugins::PelvisActionType" base_class_type="behavior_core::NodeType">
    <description>Moves the pelvis to a pose relative to parentFrame while balancing.</description>
  </class>
  <class name="LegAction" type="behavior_nodes_plugins::LegActionType" base_class_type="behavior_core::NodeType">
    <description>Lifts one leg to a joint goal or its sole to a pose while balancing on the other.</description>
  </class>
</library>
