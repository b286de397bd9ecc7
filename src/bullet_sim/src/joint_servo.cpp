#include "bullet_sim/joint_servo.h"

#include <algorithm>

namespace bullet_sim {
double servoTorque(const JointTarget& t, double q, double qd, double effort_limit) {
  const double tau = t.kp * (t.position - q) + t.kd * (t.velocity - qd) + t.effort;
  return std::clamp(tau, -effort_limit, effort_limit);
}

JointServoBank::JointServoBank(std::vector<std::string> names, std::vector<double> effort_limits)
    : names_(std::move(names)), effort_limits_(std::move(effort_limits)), targets_(names_.size()) {
  for (size_t i = 0; i < names_.size(); ++i) index_[names_[i]] = i;
}

bool JointServoBank::command(const std::vector<std::string>& names, const std::vector<double>& position,
                             const std::vector<double>& velocity, const std::vector<double>& effort,
                             const std::vector<double>& kp, const std::vector<double>& kd, std::string* error) {
  for (const auto* array : {&position, &velocity, &effort, &kp, &kd})
    if (!array->empty() && array->size() != names.size()) {
      if (error) *error = "joint command arrays must be empty or as long as name";
      return false;
    }
  std::vector<size_t> indices;
  for (const auto& name : names) {
    auto it = index_.find(name);
    if (it == index_.end()) {
      if (error) *error = "unknown joint '" + name + "'";
      return false;
    }
    indices.push_back(it->second);
  }
  auto at = [](const std::vector<double>& v, size_t i) { return v.empty() ? 0.0 : v[i]; };
  for (size_t i = 0; i < names.size(); ++i)
    targets_[indices[i]] = {at(position, i), at(velocity, i), at(effort, i), at(kp, i), at(kd, i)};
  return true;
}

void JointServoBank::copyTargets(const JointServoBank& other) {
  for (size_t i = 0; i < other.names_.size(); ++i) {
    auto it = index_.find(other.names_[i]);
    if (it != index_.end()) targets_[it->second] = other.targets_[i];
  }
}

void JointServoBank::torques(const std::vector<double>& q, const std::vector<double>& qd,
                             std::vector<double>& tau) const {
  tau.resize(names_.size());
  for (size_t i = 0; i < names_.size(); ++i) tau[i] = servoTorque(targets_[i], q[i], qd[i], effort_limits_[i]);
}
}  // namespace bullet_sim
