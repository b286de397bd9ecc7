#pragma once
// The whole-body controller: body-part commands and footstep plans in, joint servo targets out,
// once per control tick. It keeps a desired configuration of the floating-base model that the
// whole-body IK moves toward every active goal (support feet, center of mass over the support
// polygon from the walking generator and the balance stabilizer, pelvis, commanded parts), and
// sends its joint part with the feed-forward torques to the servos. Single-threaded; no ROS.
// Its collaborators, each in its own file: WalkingCoordinator (footstep plans, swing aim,
// corrective steps), WeightShift (before leg commands), FeedForward (gravity, sway damping,
// swing inertia), FallMonitor, WalkingPosture.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "humanoid_wbc/controller_parameters.h"
#include "humanoid_wbc/floor_pose.h"
#include "humanoid_wbc/part_executor.h"
#include "humanoid_wbc/robot_model.h"
#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

class BalanceMonitor;
struct BalanceSample;
class FallMonitor;
class FeedForward;
class WalkingCoordinator;
class WalkingPosture;
class WeightShift;

struct MeasuredState {
  double time = 0.0;  // s
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q, qd;   // model joint order
  Eigen::VectorXd effort;  // measured joint torques, model order (empty: unknown)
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

  // Statuses of everything below come out of takeStatusUpdates(), each executing or queued one
  // with its expected completion (CommandStatusUpdate::expected_completion).
  void submit(const PartCommand& command);
  void submitFootsteps(const std::string& command_id, const std::vector<PlannedFootstep>& steps, bool override_queue);
  void stop(const std::vector<std::string>& command_ids);  // empty: all

  void update(const MeasuredState& measured, JointTargets* targets);
  // The home pose with the servo gains, no feed-forward: what to send before the first update.
  void homeTargets(JointTargets* targets) const;
  std::vector<CommandStatusUpdate> takeStatusUpdates();

  bool initialized() const { return initialized_; }
  bool walking() const;
  // Empty while the robot stands or walks; after a fall, what the measured pelvis showed.
  const std::string& fallen() const;
  double lastSolveMicroseconds() const { return solve_us_; }
  // The world sole poses and CoM the IK tracks now (world frame).
  Eigen::Isometry3d soleReference(FootSide side) const;
  Eigen::Vector3d comReference() const { return com_reference_; }
  // This tick's measured balance (CoM, ZMP, capture point, soles, hand forces): diagnostics.
  const BalanceMonitor& balance() const { return *balance_; }

 private:
  void initialize(const MeasuredState& measured);
  void updateWalking();
  void detectFall(const MeasuredState& measured);
  std::array<Eigen::Isometry3d, 2> measuredSoles() const;  // flattened, by FootSide
  double soleHeight() const;                               // mean height of the sole references
  void shiftWeightForLiftedLeg();
  void putDownReleasedLegs();
  void applyComFeedback();
  void compensateHandForces();
  void limitArmServoErrors(const Eigen::VectorXd& measured_q);
  void leashHandGoals(const Eigen::Isometry3d& world_to_model);
  void buildTasks(double now, const Eigen::Isometry3d& world_to_model);
  void fillTargets(JointTargets* targets);
  PartExecutor& executor(BodyPart part) { return *executors_[static_cast<int>(part)]; }

  ControllerParameters parameters_;
  std::unique_ptr<RobotModel> desired_, measured_;
  std::unique_ptr<WholeBodyIk> ik_;
  std::vector<std::unique_ptr<PartExecutor>> executors_;
  std::unique_ptr<WalkingCoordinator> walking_;
  std::unique_ptr<FallMonitor> fall_;
  std::unique_ptr<WeightShift> weight_shift_;
  std::unique_ptr<WalkingPosture> posture_;
  std::unique_ptr<FeedForward> feed_forward_;
  std::unique_ptr<BalanceMonitor> balance_;
  FrameResolver resolver_;
  std::vector<CommandStatusUpdate> updates_;

  bool initialized_ = false;
  double now_ = 0.0;
  Eigen::Isometry3d desired_base_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd desired_q_, previous_q_, home_q_, desired_velocity_, kp_, kd_;
  Eigen::VectorXd walking_kp_, walking_kd_;  // the gains while plans walk (kp_, kd_ standing)
  std::vector<int> sole_link_;               // by FootSide
  std::vector<int> arm_joints_;              // both arms' shoulder and elbow joints, model indices
  Eigen::Vector2d hand_force_offset_ = Eigen::Vector2d::Zero();
  // The CoM references of this tick: the walking generator's, moved by the feet's offsets, the
  // weight shift and the lean feedback.
  Eigen::Vector3d com_reference_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity_reference_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration_reference_ = Eigen::Vector3d::Zero();
  double left_share_ = 0.5;
  Eigen::Vector3d measured_com_ = Eigen::Vector3d::Zero(), measured_com_velocity_ = Eigen::Vector3d::Zero();
  double pelvis_height_above_soles_ = 0.0;  // standing
  std::vector<IkTask> tasks_;
  std::vector<int> task_owner_;  // body part index, -1 for the controller's own tasks
  std::vector<bool> fixed_;
  Eigen::VectorXd fixed_position_;
  double solve_us_ = 0.0;
};

}  // namespace humanoid_wbc
