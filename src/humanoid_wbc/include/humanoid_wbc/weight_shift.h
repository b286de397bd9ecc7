#pragma once
// The weight shift before a leg command: the CoM reference moves over the other foot, and the
// feed-forward's weight with it, before the leg may move; a lifted foot carries none. Pure logic,
// no ROS: the controller says which leg lifts and applies the shift to its references.

#include <Eigen/Dense>

namespace humanoid_wbc {

class WeightShift {
 public:
  // control_period: s per update(); shift_time: s the weight takes to move over one foot.
  WeightShift(double control_period, double shift_time);

  // One tick. `lifting`: the leg (FootSide index) that holds a taskspace goal or has a command
  // that moves it, -1 for none. The shift grows while a leg lifts and the robot does not walk,
  // and shrinks otherwise.
  void update(int lifting, bool walking);
  // The weight is all over the standing foot: a leg command may start.
  bool done() const { return shift_ >= 1.0; }
  // s until done() from now, for a leg command that waits for it.
  double timeLeft() const;
  // The foot that carries the shifted weight, -1 while nothing is shifted.
  int standingSide() const { return shift_ > 0 && standing_side_ >= 0 ? standing_side_ : -1; }
  // Moves the CoM reference toward the standing sole and the left foot's share of the weight to
  // the standing foot, by the shift's progress (minimum jerk). Only while standingSide() >= 0.
  void apply(const Eigen::Vector3d& standing_sole, Eigen::Vector3d* com_reference, double* left_share) const;

  // Tracks whether a leg is lifted (holds a taskspace goal). True when it was and no longer is:
  // the foot is back on the floor, and the shift starts over (restart()).
  bool released(int side, bool lifted);
  void restart() { shift_ = 0.0; }

 private:
  double step_;         // shift progress per tick
  double shift_time_;   // s
  double shift_ = 0.0;  // 0..1 of the way from the CoM reference to over the standing foot
  int standing_side_ = -1;
  bool lifted_[2] = {false, false};
};

}  // namespace humanoid_wbc
