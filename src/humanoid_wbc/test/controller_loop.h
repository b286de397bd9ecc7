#pragma once
// The core gtests' controller loop: the controller with a perfect robot (measured = desired
// joints, base where the IK has it), the statuses it reported last, and commands to send.

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "humanoid_wbc/kinematic_robot.h"
#include "humanoid_wbc/whole_body_controller.h"
#include "test_support.h"

namespace humanoid_wbc::test {

// The controller in a loop with a perfect robot (kinematic_robot.h). Tests the command logic; the simulator rostests
// test the physics.
class ControllerLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    auto model = humanoidModel();
    const ControllerParameters parameters = testParameters(*model);
    state.q = homePose(*model);
    state.qd = Eigen::VectorXd::Zero(model->jointCount());
    model->update(Eigen::Isometry3d::Identity(), state.q);
    // Soles on the floor (z = 0).
    state.base_pose.translation().z() = -model->linkPose(model->linkIndex("left_sole_frame")).translation().z();
    controller = std::make_unique<WholeBodyController>(std::move(model), parameters);
    tick();
  }
  void tick() {
    const double now = state.time;
    kinematicStep(*controller, &state, 0.002, &targets);
    for (const auto& update : controller->takeStatusUpdates()) {
      last[update.command_id] = update;
      history[update.command_id].push_back({now, update});
    }
  }
  // Runs until the command reaches a final state or `seconds` pass.
  CommandStatusUpdate runUntilDone(const std::string& id, double seconds) {
    for (double t = 0; t < seconds; t += 0.002) {
      tick();
      auto it = last.find(id);
      if (it != last.end() && it->second.state >= CommandState::Completed) return it->second;
    }
    return last[id];
  }
  PartCommand palmGoal(const std::string& id, BodyPart part, const Eigen::Vector3d& offset) {
    const RobotModel& model = controller->model();
    PartCommand command;
    command.id = id;
    command.part = part;
    command.mode = CommandMode::Taskspace;
    FramePose goal;
    goal.frame_id = "world";
    goal.pose = model.linkPose(model.linkIndex(bodyPartInfo(part).control_frame));
    goal.pose.translation() += offset;
    command.waypoints = {goal};
    command.duration = 1.0;
    return command;
  }
  // A footstep putting `side`'s sole `forward` m ahead of where it stands.
  PlannedFootstep stepAhead(FootSide side, double forward) const {
    const RobotModel& model = controller->model();
    PlannedFootstep step;
    step.side = side;
    step.sole_pose =
        flattenedPose(model.linkPose(model.linkIndex(side == FootSide::Left ? "left_sole_frame" : "right_sole_frame")));
    step.sole_pose.translation().x() += forward;
    return step;
  }
  void restartWith(const ControllerParameters& parameters) {
    controller = std::make_unique<WholeBodyController>(humanoidModel(), parameters);
    tick();
  }
  // A taskspace command moving the left sole to `goal` (world) in `duration`.
  static PartCommand leftSoleTo(const std::string& id, const Eigen::Isometry3d& goal, double duration) {
    PartCommand command;
    command.id = id;
    command.part = BodyPart::LeftLeg;
    command.mode = CommandMode::Taskspace;
    command.waypoints = {FramePose{"world", goal}};
    command.duration = duration;
    return command;
  }
  static PartCommand neckTurn(const std::string& id, double duration) {
    PartCommand neck;
    neck.id = id;
    neck.part = BodyPart::Neck;
    neck.joint_positions = {0.3, 0.2};
    neck.duration = duration;
    return neck;
  }
  MeasuredState state;
  JointTargets targets;  // of the last tick
  std::unique_ptr<WholeBodyController> controller;
  std::map<std::string, CommandStatusUpdate> last;
  // Every status by command, with the controller time of the tick that reported it.
  std::map<std::string, std::vector<std::pair<double, CommandStatusUpdate>>> history;
};

}  // namespace humanoid_wbc::test
