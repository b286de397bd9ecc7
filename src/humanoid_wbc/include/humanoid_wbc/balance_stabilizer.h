#pragma once
// Balance stabilizer: feedback of the divergent component of motion (capture point) on the
// measured center of mass. The walking pattern generator plans a nominal CoM whose ZMP lies in
// the support polygon; the real robot drifts from it (model errors, pushes). The stabilizer moves
// the commanded ZMP so that the measured DCM converges back to the planned one, keeps that ZMP
// inside the current support polygon, and turns it into a corrected CoM position reference the
// whole-body IK can track (the robot is position-controlled, so the correction is a CoM offset).
// Pure math, no ROS; call update() once per control tick with the measured state.

#include <Eigen/Geometry>
#include <vector>

#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

// Loaded from config/robots/humanoid_walking.yaml (block `balance:`).
struct BalanceStabilizerParameters {
  double dcm_gain = 3.0;         // 1/s: DCM error decays as exp(-dcm_gain t) when unsaturated
  double offset_leak = 1.0;      // 1/s: pulls the CoM offset back to the plan once balanced
  double max_com_offset = 0.06;  // m: the largest horizontal CoM correction
  double max_zmp_offset = 0.10;  // m: the largest commanded ZMP shift from the planned ZMP
  double zmp_margin = 0.01;      // m kept inside the sole edges
  // The sole rectangle in the sole frame (x forward, y left); the sole frame need not be centered.
  double sole_front = 0.15;        // m from the sole frame origin to the toe
  double sole_back = 0.09;         // m from the sole frame origin to the heel
  double sole_half_width = 0.055;  // m
};

struct BalanceStabilizerOutput {
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();   // corrected CoM reference (world)
  Eigen::Vector2d commanded_zmp = Eigen::Vector2d::Zero();  // after clamping to the support polygon
  Eigen::Vector2d dcm_error = Eigen::Vector2d::Zero();      // measured - planned DCM (x, y)
  bool zmp_saturated = false;                               // the wanted ZMP left the support polygon and was clamped
};

class BalanceStabilizer {
 public:
  // com_height and gravity (the pendulum) come from the walking parameters; dt is the control period.
  BalanceStabilizer(const BalanceStabilizerParameters& parameters, const WalkingParameters& walking_parameters,
                    double dt);

  // Forgets the accumulated correction (call together with WalkingPatternGenerator::reset).
  void reset();

  // reference: what WalkingPatternGenerator::update() returned for this tick; measured CoM
  // position and velocity in the world frame.
  const BalanceStabilizerOutput& update(const WalkingReference& reference, const Eigen::Vector3d& measured_com,
                                        const Eigen::Vector3d& measured_com_velocity);
  const BalanceStabilizerOutput& output() const { return output_; }

  // The support polygon of the reference's feet in contact (world x, y, counter-clockwise),
  // shrunk by zmp_margin; and the point of it nearest to p (p itself when inside).
  std::vector<Eigen::Vector2d> supportPolygon(const WalkingReference& reference) const;
  static Eigen::Vector2d clampToPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

  const BalanceStabilizerParameters& parameters() const { return parameters_; }

 private:
  BalanceStabilizerParameters parameters_;
  double omega_;  // sqrt(g / com_height)
  double dt_;
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();  // CoM correction
  Eigen::Vector2d offset_velocity_ = Eigen::Vector2d::Zero();
  BalanceStabilizerOutput output_;
};

}  // namespace humanoid_wbc
