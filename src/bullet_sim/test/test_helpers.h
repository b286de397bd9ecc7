// Shared by the core gtests: config files by name, and stepping until a condition holds.
#pragma once

#include "bullet_sim/physics_world.h"
#include "bullet_sim/robot_config.h"
#include "bullet_sim/world_description.h"

#include <functional>
#include <string>

namespace bullet_sim::test {
inline std::string configPath(const std::string& relative) {
  return std::string(BULLET_SIM_CONFIG_DIR) + "/" + relative;
}

inline WorldDescription world(const std::string& name, uint32_t seed = 0) {
  return randomized(loadWorldFile(configPath("worlds/" + name + ".yaml")), seed);
}

// Steps until `done` holds or `seconds` of simulated time pass; returns whether it held.
inline bool stepUntil(PhysicsWorld& sim, double seconds, const std::function<bool()>& done) {
  const double end = sim.time() + seconds;
  while (sim.time() < end) {
    sim.step();
    if (done()) return true;
  }
  return false;
}

inline void stepFor(PhysicsWorld& sim, double seconds) {
  stepUntil(sim, seconds, [] { return false; });
}

// Commands every joint to hold its home position with the config's hold gains; "" or the error.
inline std::string holdHome(PhysicsWorld& sim, const RobotConfig& config) {
  std::vector<double> position, kp, kd;
  for (const auto& name : sim.jointNames()) {
    const JointTarget t = config.holdTarget(name);
    position.push_back(t.position);
    kp.push_back(t.kp);
    kd.push_back(t.kd);
  }
  std::string error;
  if (sim.servos().command(sim.jointNames(), position, {}, {}, kp, kd, &error)) return "";
  return error.empty() ? "the servos refused the hold command" : error;
}

inline ObjectState state(const PhysicsWorld& sim, const std::string& name) {
  ObjectState s;
  if (!sim.objectState(name, s)) throw std::runtime_error("no object " + name);
  return s;
}

inline double joint(const ObjectState& s, const std::string& name) {
  for (const auto& [n, v] : s.joints)
    if (n == name) return v;
  throw std::runtime_error("no joint " + name);
}
}  // namespace bullet_sim::test
