// The robot's joint servos: what a JointCommand means, independent of ROS and Bullet.
//   tau = kp * (position - q) + kd * (velocity - qd) + effort, clamped to +/- effort_limit.
// The servo runs explicitly at the physics rate, so kd * dt must stay below the joint's effective
// inertia; the robot YAML's gains respect that at 1 kHz.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace bullet_sim {
struct JointTarget {
  double position = 0.0;
  double velocity = 0.0;
  double effort = 0.0;
  double kp = 0.0;
  double kd = 0.0;
};

double servoTorque(const JointTarget& target, double q, double qd, double effort_limit);

class JointServoBank {
 public:
  JointServoBank(std::vector<std::string> names, std::vector<double> effort_limits);

  // Sets targets for the named joints; arrays other than names may be empty (zeros) or match names.
  // Returns false with a reason, changing nothing, if a name is unknown or sizes disagree.
  bool command(const std::vector<std::string>& names, const std::vector<double>& position,
               const std::vector<double>& velocity, const std::vector<double>& effort, const std::vector<double>& kp,
               const std::vector<double>& kd, std::string* error);

  // Torques for the current joint state; sizes follow the constructor's names.
  void torques(const std::vector<double>& q, const std::vector<double>& qd, std::vector<double>& tau) const;

  // Takes over the other bank's targets for joints of the same name (a world reset keeps the
  // controller's last commands, as real servos would).
  void copyTargets(const JointServoBank& other);

  const std::vector<std::string>& names() const { return names_; }
  const JointTarget& target(size_t i) const { return targets_[i]; }

 private:
  std::vector<std::string> names_;
  std::vector<double> effort_limits_;
  std::map<std::string, size_t> index_;
  std::vector<JointTarget> targets_;  // default: zero gains, zero effort = limp
};
}  // namespace bullet_sim
