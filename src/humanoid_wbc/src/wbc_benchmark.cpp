// Control-tick cost for ./bench.sh wbc (no ROS): the controller with every part active (both arms
// on taskspace goals, spine, neck and pelvis orientation goals, hands closing in jointspace, feet
// and CoM) in a loop with a perfect robot. Prints the mean and p95 microseconds per tick.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "humanoid_wbc/whole_body_controller.h"

using namespace humanoid_wbc;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: wbc_benchmark humanoid.urdf [ticks]\n");
    return 2;
  }
  std::ifstream file(argv[1]);
  std::stringstream urdf;
  urdf << file.rdbuf();
  const int ticks = argc > 2 ? std::atoi(argv[2]) : 3000;
  std::string error;
  auto model = RobotModel::fromUrdf(urdf.str(), "pelvis", &error);
  if (!model) {
    std::fprintf(stderr, "wbc_benchmark: %s\n", error.c_str());
    return 1;
  }
  ControllerParameters parameters;
  parameters.gains = {{"", 100.0, 1.0}};
  parameters.home_pose = {{"left_hip_pitch", -0.35},  {"left_knee", 0.7},   {"left_ankle_pitch", -0.35},
                          {"right_hip_pitch", -0.35}, {"right_knee", 0.7},  {"right_ankle_pitch", -0.35},
                          {"left_elbow", -0.4},       {"right_elbow", -0.4}};
  parameters.swing_inertia_feedforward = 1.0;  // as configured: its accelerations are taken every tick
  MeasuredState state;
  state.q = Eigen::VectorXd::Zero(model->jointCount());
  for (const auto& [name, value] : parameters.home_pose) state.q(model->jointIndex(name)) = value;
  state.qd = Eigen::VectorXd::Zero(model->jointCount());
  model->update(Eigen::Isometry3d::Identity(), state.q);
  state.base_pose.translation().z() = -model->linkPose(model->linkIndex("left_sole_frame")).translation().z();
  WholeBodyController controller(std::move(model), parameters);
  JointTargets targets;
  const auto tick = [&] {
    controller.update(state, &targets);
    state.q = targets.position;
    state.base_pose = controller.model().basePose();
    state.time += parameters.control_period;
  };
  tick();
  const RobotModel& m = controller.model();
  const auto goal = [&](const std::string& id, BodyPart part, const Eigen::Vector3d& offset) {
    PartCommand command;
    command.id = id;
    command.part = part;
    command.mode = CommandMode::Taskspace;
    FramePose pose{"world", m.linkPose(m.linkIndex(bodyPartInfo(part).control_frame))};
    pose.pose.translation() += offset;
    command.waypoints = {pose};
    command.duration = 1e6;  // active for the whole run
    controller.submit(command);
  };
  goal("left", BodyPart::LeftArm, {0.2, 0.0, 0.2});
  goal("right", BodyPart::RightArm, {0.2, 0.0, 0.2});
  goal("spine", BodyPart::Spine, {0, 0, 0});
  goal("neck", BodyPart::Neck, {0, 0, 0});
  goal("pelvis", BodyPart::Pelvis, {0, 0, -0.03});
  for (BodyPart hand : {BodyPart::LeftHand, BodyPart::RightHand}) {
    PartCommand close;
    close.id = bodyPartInfo(hand).name;
    close.part = hand;
    close.joint_positions = {0.5, 0.9, 1.0, 1.0, 1.0, 1.0};
    close.duration = 1e6;
    controller.submit(close);
  }
  std::vector<double> us;
  for (int i = 0; i < ticks; ++i) {
    const auto start = std::chrono::steady_clock::now();
    tick();
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(us.begin(), us.end());
  double sum = 0;
  for (double v : us) sum += v;
  std::printf("%.1f %.1f\n", sum / us.size(), us[us.size() * 95 / 100]);
  return 0;
}
