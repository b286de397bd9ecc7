#pragma once
// The walking posture: while footstep plans run the pelvis goes lower than standing, so the
// trailing knee stays bent on long strides; blended in and out (minimum jerk) over blend_time.
// The generator's own weight shifts while standing keep the standing height. Pure logic, no ROS.

namespace humanoid_wbc {

class WalkingPosture {
 public:
  // control_period: s per update(); pelvis_drop: m lower while walking; blend_time: s in or out.
  WalkingPosture(double control_period, double pelvis_drop, double blend_time);

  // One tick: toward walking while `plans_running`, else back toward standing.
  void update(bool plans_running);
  // m the pelvis goes lower than standing now.
  double pelvisDrop() const;
  double blend() const { return blend_; }  // 0 standing .. 1 walking

 private:
  double step_, pelvis_drop_;
  double blend_ = 0.0;
};

}  // namespace humanoid_wbc
