#pragma once
// Parameters of the whole-body controller (config/robots/humanoid_wbc.yaml, private `~`).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "humanoid_wbc/balance_stabilizer.h"
#include "humanoid_wbc/body_parts.h"
#include "humanoid_wbc/stance_correction.h"
#include "humanoid_wbc/walking_pattern_generator.h"
#include "humanoid_wbc/whole_body_ik.h"

namespace humanoid_wbc {

struct JointGains {
  std::string match;  // joint-name substring; the first match wins, "" matches all
  double kp = 0.0;
  double kd = 0.0;
};

struct PartWeights {
  double position = 10.0;
  double orientation = 3.0;
};

struct ControllerParameters {
  double control_period = 0.002;  // s
  std::vector<JointGains> gains;
  std::map<std::string, double> home_pose;  // rad, joints not named are 0
  bool gravity_compensation = true;
  double floor_force_acceleration = 0.0;  // share of the planned CoM acceleration in the soles' force
  bool velocity_feedforward = true;
  // Share of the swing legs' inertial torques (their links' planned accelerations, filtered with
  // this time constant) added to the feed-forward: the servos then need no error to swing the leg.
  double swing_inertia_feedforward = 0.0;
  double acceleration_filter = 0.02;  // s
  double ankle_sway_damping = 0.0;    // N m s/rad per stance ankle, on the CoM's sway rate
  // CoM lean feedback through the joint servos: model CoM -= gain * lean + damping * lean rate.
  double com_feedback_gain = 1.0;
  double com_feedback_damping = 0.1;  // s
  double max_com_feedback = 0.05;     // m
  // Swing feet aim at their planned floor pose from where the stance foot really is (not where the
  // model has it), the correction blended in over this much of the swing.
  bool aim_from_measured_stance = false;
  double aim_blend_time = 0.3;  // s
  // While walking the pelvis goes this much lower than standing (blended in and out over
  // walking_posture_time), so the trailing knee stays bent on long strides.
  double walking_pelvis_drop = 0.0;   // m
  double walking_posture_time = 0.6;  // s
  // Servo gains of the joints they match while plans walk, blended in and out with the walking
  // posture (same substring rule as gains; joints they do not match keep their gains): stiffer
  // hips and knees keep the stance feet from sliding on long, quick strides.
  std::vector<JointGains> walking_gains;
  // Corrective steps after a footstep plan until the feet are on its last steps.
  StanceCorrectionParameters stance_correction;
  // A fall: the measured pelvis this low above the support soles, or its vertical axis tilted
  // this far. It fails every command that runs, and footstep plans are refused while it lasts.
  double fall_pelvis_height = 0.6;  // m
  double fall_tilt_deg = 45.0;
  // Arm compliance: each arm joint's servo target stays within this of the measured joint, so an
  // arm held back by what it holds (a door the robot's own body blocks) pushes with at most
  // kp * this, instead of a force that grows with the goal's distance and yanks the robot.
  double arm_max_joint_error = 0.0;  // rad, 0: off
  // And each hand's IK goal stays within this of where the measured hand is (seen from the
  // measured pelvis), so the IK does not twist the spine and the body after a hand that what it
  // holds keeps back: the goal yields, the push stays bounded, and it is back on its path as soon
  // as the hand follows again.
  double arm_max_goal_lead = 0.0;  // m, 0: off
  // External-force compensation: the CoM reference moves so that the hands' estimated external
  // forces (BalanceMonitor) keep the ZMP where the reference puts it (ZMP shift F h / (m g)).
  double hand_force_compensation = 0.0;  // share, 0: off
  double hand_force_deadband = 10.0;     // N: smaller estimates (arm motion, noise) are ignored
  double hand_force_filter = 0.3;        // s, time constant of the CoM offset
  double max_hand_force_offset = 0.04;   // m
  // A leg command first moves the CoM over the other foot, in this long.
  double leg_weight_shift_time = 1.0;  // s
  IkSettings ik;
  // IK weights of the always-on tasks and the defaults of commanded parts.
  double sole_weight = 3000.0;
  double sole_orientation_weight = 1000.0;
  double com_weight = 1000.0;
  double pelvis_height_weight = 300.0;
  double pelvis_orientation_weight = 1000.0;
  PartWeights part_weights[kBodyPartCount];
  // Completion.
  double position_tolerance = 0.005;       // m
  double orientation_tolerance_deg = 1.0;  // deg
  double joint_tolerance_deg = 2.0;        // jointspace commands: largest joint error
  double hand_joint_tolerance_deg = 90.0;  // fingers stop on what they hold
  double settle_time = 1.0;                // s after the duration to get within tolerance
  double default_speed = 0.25;             // m/s (and rad/s) for commands with duration 0
  double min_duration = 0.3;               // s
  double status_period = 0.1;              // s between repeated reports (executing, queued, just ended)
  // Outer loop that removes the servos' steady-state error from taskspace goals (1/s).
  double taskspace_integral_gain = 2.0;
  double max_taskspace_correction = 0.03;  // m
  double com_velocity_filter = 0.02;       // s time constant of the measured CoM velocity
  WalkingParameters walking;
  // m: the stride footstep planners use at the default timing (walking/planned_step_length, at
  // most walking.max_step_length). The controller only publishes it (behavior_msgs/WalkingLimits).
  double planned_step_length = 0.3;
  BalanceStabilizerParameters balance;
  bool balance_enabled = true;
};

// Gains for a joint from the ordered substring list (0, 0 when none matches).
JointGains gainsFor(const std::vector<JointGains>& gains, const std::string& joint);
// The first entry matching `joint`, if any.
std::optional<JointGains> matchingGains(const std::vector<JointGains>& gains, const std::string& joint);

// Empty when the parameters are usable, otherwise which one is wrong and why (the walking
// parameters' checks, then the controller's own).
std::string checkControllerParameters(const ControllerParameters& parameters);

}  // namespace humanoid_wbc
