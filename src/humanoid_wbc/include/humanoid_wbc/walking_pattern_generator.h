#pragma once
// Walking pattern generation: a footstep queue becomes a center-of-mass trajectory whose ZMP
// stays in the support polygon (preview control of the linear inverted pendulum), plus swing-foot
// trajectories and contact states. Pure math, no ROS: the controller feeds it footsteps in the
// world frame and tracks what update() returns with its whole-body IK.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace humanoid_wbc {

enum class FootSide { Left = 0, Right = 1 };

// Loaded from config/robots/humanoid_walking.yaml (block `walking:`).
struct WalkingParameters {
  double com_height = 0.85;  // m above the support soles (pendulum length)
  double gravity = 9.81;
  double default_swing_duration = 0.7;     // s
  double default_transfer_duration = 0.3;  // s of double support before each step
  double default_swing_height = 0.07;      // m
  double initial_transfer_duration = 0.6;  // s: first weight shift from standing
  double final_transfer_duration = 0.6;    // s: weight back between the feet after the last step
  double preview_horizon = 1.6;            // s
  double nominal_step_width = 0.2;         // m between sole centers
  double max_step_length = 0.45;           // m, sole travel along its own x
  double max_step_width = 0.45;            // m, lateral distance to the stance sole
  double min_step_width = 0.14;            // m; less would make the feet collide
  double max_step_yaw_deg = 35.0;          // relative to the stance sole
  double max_step_height = 0.15;           // m up or down
};

struct PlannedFootstep {
  FootSide side = FootSide::Left;
  Eigen::Isometry3d sole_pose = Eigen::Isometry3d::Identity();  // world frame; only x, y, z, yaw used
  double swing_duration = 0.0;                                  // s; <= 0 takes the default
  double transfer_duration = 0.0;                               // s; <= 0 takes the default
  double swing_height = 0.0;                                    // m; <= 0 takes the default
  std::string command_id;                                       // the plan it belongs to
};

// Desired state at the current time, all in the world frame.
struct WalkingReference {
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  Eigen::Isometry3d sole[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};  // by FootSide
  bool in_contact[2] = {true, true};
  double left_support_share = 0.5;  // 0..1: the share of the weight the left foot should carry
};

// StepStarted: the foot lifts off; StepLanded: it touches down on the planned pose. PlanCompleted:
// the plan's last step landed and the weight is back between the feet (or, when another plan's
// steps follow at once, at that landing). PlanAborted: stop(), an override by another plan, or
// reset(); a step of it still in the air lands afterwards (StepLanded, no PlanCompleted).
struct FootstepEvent {
  enum class Kind { StepStarted, StepLanded, PlanCompleted, PlanAborted };
  Kind kind = Kind::StepStarted;
  std::string command_id;
  int step_index = 0;  // within its plan (the index in addFootsteps' vector); for PlanCompleted
                       // and PlanAborted the number of its steps that have landed
  std::string reason;  // PlanAborted only
};

class WalkingPatternGenerator {
 public:
  // dt: the control period (s) update() advances by.
  WalkingPatternGenerator(const WalkingParameters& parameters, double dt);
  ~WalkingPatternGenerator();
  WalkingPatternGenerator(WalkingPatternGenerator&&) noexcept;
  WalkingPatternGenerator& operator=(WalkingPatternGenerator&&) noexcept;

  // Standing start from the measured sole poses and center of mass (world). Drops any queue.
  void reset(const Eigen::Isometry3d& left_sole, const Eigen::Isometry3d& right_sole, const Eigen::Vector3d& com);

  // Appends steps (or replaces the queued ones when override_queue; a step in the air finishes).
  // Returns an empty string, or why the plan is infeasible (which step, which limit), in which
  // case nothing is queued. Each step is checked against the sole it will stand on. Steps of a
  // side need not alternate. From standing the first weight shift takes at least
  // initial_transfer_duration. An override whose first step needs the other stance than the step
  // it replaces first finishes that weight shift (the foot stays down), so the CoM never jerks.
  std::string addFootsteps(const std::vector<PlannedFootstep>& steps, bool override_queue);

  // The step in the air finishes, the rest are dropped (PlanAborted with reason), then it stands:
  // the weight goes where the next step would have put it, then back between the feet.
  void stop(const std::string& reason);

  // Advances by dt and returns the reference for the new time.
  const WalkingReference& update();
  const WalkingReference& reference() const;

  bool isWalking() const;                   // steps queued, a step in the air, or weight still transferring
  std::vector<FootstepEvent> takeEvents();  // events since the last call, in order

  const WalkingParameters& parameters() const;

  // Extra read-only views (additions to the fixed interface).
  // Sole velocity in the world frame (linear, then angular), zero for a foot in contact.
  Eigen::Matrix<double, 6, 1> soleVelocity(FootSide side) const;
  // The ZMP the plan asks for now (the preview controller's input; reference().zmp is the ZMP
  // of the generated CoM, which tracks it).
  Eigen::Vector2d plannedZmp() const;
  double time() const;          // s since construction
  int queuedStepCount() const;  // steps not yet lifted off
  // s from now until plan `command_id` completes as queued now (its last step landed and, unless
  // another plan's steps follow at once, the weight back between the feet); -1 when no step or
  // completion of it is pending.
  double plannedTimeLeft(const std::string& command_id) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace humanoid_wbc
