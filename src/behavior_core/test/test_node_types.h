#pragma once
// Node types for core unit tests, registered directly instead of through pluginlib.

#include <behavior_core/node_executor.h>
#include <behavior_core/node_type_registry.h>

namespace behavior_core::test_support {

class TestSequence : public ControlDefinition {};
class TestFallback : public ControlDefinition {
 public:
  ControlSemantics controlSemantics() const override { return ControlSemantics::TryCatch; }
};

// An action with a field of every unit that files round.
class TestReach : public ActionDefinition {
 public:
  TestReach() {
    fields().declare("x", &x, Unit::Meters);
    fields().declare("yawDeg", &yaw_deg, Unit::Degrees).range(-180.0, 180.0);
    fields().declare("trajectoryDuration", &trajectory_duration, Unit::Seconds).min(0.0);
    fields().declare("side", &side).oneOf({"left", "right"});
    fields().declare("holdPoseInWorld", &hold, Unit::None).optional();
    fields().declare("retries", &retries).optional().range(0, 5);
    fields().declare("jointAnglesDeg", &joint_angles, Unit::Degrees).optional();
  }
  double x = 0.0;
  double yaw_deg = 0.0;
  double trajectory_duration = 1.0;
  std::string side = "left";
  bool hold = false;
  int retries = 0;
  std::vector<double> joint_angles;
};

class TestJump : public FlowDefinition {
 public:
  TestJump() { fields().declare("target", &target).as(FieldKind::NodeReference); }
  std::string target;
};

class InstantExecutor : public NodeExecutor {
 public:
  using NodeExecutor::NodeExecutor;
  LeafResult start(ExecutionContext&) override { return LeafResult::Succeeded; }
};

inline void registerTestTypes(StaticNodeTypeRegistry& registry) {
  registry.add<TestSequence, ControlExecutor>("Sequence");
  registry.add<TestFallback, ControlExecutor>("Fallback");
  registry.add<TestReach, InstantExecutor>("Reach");
  registry.add<TestJump, InstantExecutor>("Jump");
}

}  // namespace behavior_core::test_support
