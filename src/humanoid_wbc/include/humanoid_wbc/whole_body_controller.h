#pragma once
// The whole-body controller: body-part commands and footstep plans in, joint servo targets out,
// once per control tick. It keeps a desired configuration of the floating-base model that the
// whole-body IK moves toward every active goal (support feet, center of mass over the support
// polygon from the walking generator and the balance stabilizer, pelvis, commanded parts), and
// sends its joint part with gravity feed-forward to the servos. Single-threaded; no ROS.

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "humanoid_wbc/controller_parameters.h"
#include "humanoid_wbc/floor_pose.h"
#include "humanoid_wbc/locomotion.h"
#include "humanoid_wbc/part_executor.h"
#include "humanoid_wbc/robot_model.h"
#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

struct MeasuredState {
  double time = 0.0;  // s
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q, qd;  // model joint order
};

struct JointTargets {  // model joint order
  Eigen::VectorXd position, velocity, effort, kp, kd;
};

class WholeBodyController {
 public:
  WholeBodyController(std::unique_ptr<RobotModel> model, const ControllerParameters& parameters);
  ~WholeBodyController();

  const RobotModel& model() const { return *desired_; }
  const RobotModel& measuredModel() const { return *measured_; }
  void setFrameResolver(FrameResolver resolver) { resolver_ = std::move(resolver); }

  // Statuses of everything below come out of takeStatusUpdates().
  void submit(const PartCommand& command);
  void submitFootsteps(const std::string& command_id, const std::vector<PlannedFootstep>& steps,
                       bool override_queue);
  void stop(const std::vector<std::string>& command_ids);  // empty: all

  void update(const MeasuredState& measured, JointTargets* targets);
  // The home pose with the servo gains, no feed-forward: what to send before the first update.
  void homeTargets(JointTargets* targets) const;
  std::vector<CommandStatusUpdate> takeStatusUpdates();

  bool initialized() const { return initialized_; }
  bool walking() const;
  // Empty while the robot stands or walks; after a fall, what the measured pelvis showed.
  const std::string& fallen() const { return fall_reason_; }
  double lastSolveMicroseconds() const { return solve_us_; }
  // The world sole poses and CoM the IK tracks now (world frame).
  Eigen::Isometry3d soleReference(FootSide side) const { return sole_reference_[static_cast<int>(side)]; }
  Eigen::Vector3d comReference() const { return com_reference_; }

 private:
  void initialize(const MeasuredState& measured);
  void updateWalking(const MeasuredState& measured);
  void detectFall(const MeasuredState& measured);
  std::array<Eigen::Isometry3d, 2> measuredSoles() const;  // flattened, by FootSide
  // The walking generator stands on these soles with the CoM from `com`, dropping any plan.
  void standOn(const std::array<Eigen::Isometry3d, 2>& soles, const Eigen::Vector3d& com);
  void shiftWeightForLiftedLeg();
  void putDownReleasedLegs();
  void buildTasks(double now, const Eigen::Isometry3d& world_to_model);
  void fillTargets(JointTargets* targets);
  void addSwayDamping(JointTargets* targets) const;
  void addSwingInertia(JointTargets* targets);
  void applyComFeedback();
  // Where the model has a foot relative to its plan, on the floor: a shift in the world's x-y and
  // a turn about the sole's own vertical axis (so blending it never swings the foot about some
  // distant origin).
  struct SoleOffset {
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();
    double yaw = 0.0;
    Eigen::Isometry3d applyTo(const Eigen::Isometry3d& sole) const;
    static SoleOffset between(const Eigen::Isometry3d& plan, const Eigen::Isometry3d& model);
    // s of the way from `from` to `to` (yaw the short way round).
    static SoleOffset interpolated(const SoleOffset& from, const SoleOffset& to, double s);
  };
  void aimSwingFoot(int side, bool in_contact, const WalkingReference& reference);
  // At the end of plan `command_id`: true when a corrective step now follows (StanceCorrection).
  bool correctStance(const std::string& command_id);
  PartExecutor& executor(BodyPart part) { return *executors_[static_cast<int>(part)]; }

  ControllerParameters parameters_;
  std::unique_ptr<RobotModel> desired_, measured_;
  std::unique_ptr<WholeBodyIk> ik_;
  std::vector<std::unique_ptr<PartExecutor>> executors_;
  std::unique_ptr<Locomotion> walking_;
  FrameResolver resolver_;
  std::vector<CommandStatusUpdate> updates_;
  std::vector<std::string> pending_plans_;  // footstep plans not yet reported executing
  // The last sole pose per side of each pending plan (world), for the correction and its report.
  std::map<std::string, std::array<std::optional<Eigen::Isometry3d>, 2>> plan_final_soles_;
  StanceCorrection stance_correction_;

  bool initialized_ = false;
  double now_ = 0.0;
  Eigen::Isometry3d desired_base_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd desired_q_, previous_q_, home_q_, desired_velocity_, kp_, kd_;
  std::vector<int> sole_link_;  // by FootSide
  std::vector<int> ankle_joints_[2];
  Eigen::Vector3d com_velocity_reference_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration_reference_ = Eigen::Vector3d::Zero();
  Eigen::Isometry3d sole_reference_[2];
  bool sole_contact_[2] = {true, true};
  double swing_since_[2] = {0, 0};
  SoleOffset sole_offset_[2], swing_start_offset_[2];
  Eigen::Isometry3d stance_to_model_[2];  // of a swing foot: model stance * real stance^-1 at lift-off
  double left_share_ = 0.5;
  Eigen::Vector3d com_reference_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured_com_ = Eigen::Vector3d::Zero(), measured_com_velocity_ = Eigen::Vector3d::Zero();
  double pelvis_height_above_soles_ = 0.0;  // standing
  double walking_posture_ = 0.0;            // 0 standing .. 1 the walking pelvis height
  std::string fall_reason_;
  double weight_shift_ = 0.0;  // 0..1 of the way from the CoM reference to over the standing foot
  int standing_side_ = -1;     // the foot a lifted leg leaves the weight on
  bool leg_lifted_[2] = {false, false};
  std::vector<IkTask> tasks_;
  std::vector<int> task_owner_;  // body part index, -1 for the controller's own tasks
  std::vector<bool> fixed_;
  Eigen::VectorXd fixed_position_;
  double solve_us_ = 0.0;
  // The model's link centers of mass, their filtered velocities and accelerations (world).
  std::vector<Eigen::Vector3d> link_com_, link_velocity_, link_acceleration_;
  std::vector<int> leg_joints_[2];  // by FootSide
};

}  // namespace humanoid_wbc
