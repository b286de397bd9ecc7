#include "sim_services.h"

#include "bullet_sim/seeded_random.h"
#include "bullet_sim/world_description.h"

#include <tf2_eigen/tf2_eigen.h>

namespace bullet_sim {
namespace {
Eigen::Vector3d toEigen(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }
Eigen::Vector3d toEigen(const geometry_msgs::Point& p) { return {p.x, p.y, p.z}; }

template <typename Response>
bool answer(Response& res, bool ok, const std::string& error, const char* what) {
  res.success = ok;
  res.message = ok ? "" : error;
  if (ok)
    ROS_INFO("sim: %s", what);
  else
    ROS_WARN("sim: %s refused: %s", what, error.c_str());
  return true;  // a refused request is still a handled call; the reason is in the response
}
}  // namespace

SimServices::SimServices(ros::NodeHandle& nh, std::unique_ptr<PhysicsWorld>& world, ResetFunction reset)
    : world_(world), reset_(std::move(reset)) {
  servers_.push_back(nh.advertiseService("sim/apply_wrench", &SimServices::applyWrench, this));
  servers_.push_back(nh.advertiseService("sim/apply_impulse", &SimServices::applyImpulse, this));
  servers_.push_back(nh.advertiseService("sim/set_object_pose", &SimServices::setPose, this));
  servers_.push_back(nh.advertiseService("sim/add_object", &SimServices::addObject, this));
  servers_.push_back(nh.advertiseService("sim/remove_object", &SimServices::removeObject, this));
  servers_.push_back(nh.advertiseService("sim/reset", &SimServices::reset, this));
}

bool SimServices::applyWrench(behavior_msgs::SimApplyWrench::Request& req,
                              behavior_msgs::SimApplyWrench::Response& res) {
  std::string error;
  const bool ok = world_->applyWrench(req.body, toEigen(req.wrench.force), toEigen(req.wrench.torque),
                                      toEigen(req.point), req.at_center_of_mass, req.duration, &error);
  return answer(res, ok, error, ("apply_wrench on " + req.body).c_str());
}

bool SimServices::applyImpulse(behavior_msgs::SimApplyImpulse::Request& req,
                               behavior_msgs::SimApplyImpulse::Response& res) {
  std::string error;
  const bool ok =
      world_->applyImpulse(req.body, toEigen(req.linear), toEigen(req.point), req.at_center_of_mass, &error);
  return answer(res, ok, error, ("apply_impulse on " + req.body).c_str());
}

bool SimServices::setPose(behavior_msgs::SimSetObjectPose::Request& req,
                          behavior_msgs::SimSetObjectPose::Response& res) {
  Eigen::Isometry3d pose;
  tf2::fromMsg(req.pose, pose);
  const Eigen::Vector3d spread = toEigen(req.position_spread);
  if (spread.squaredNorm() > 0 || req.yaw_spread > 0) {
    SeededRandom random(req.seed);
    for (int i = 0; i < 3; ++i) pose.translation()[i] = random.around(pose.translation()[i], spread[i]);
    pose.linear() = Eigen::AngleAxisd(random.around(0.0, req.yaw_spread), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                    pose.linear();
  }
  std::string error;
  const bool ok = world_->setObjectPose(req.name, pose, &error);
  res.pose = tf2::toMsg(pose);
  return answer(res, ok, error, ("set_object_pose of " + req.name).c_str());
}

bool SimServices::addObject(behavior_msgs::SimAddObject::Request& req, behavior_msgs::SimAddObject::Response& res) {
  std::string error;
  bool ok = false;
  try {
    ok = world_->addObject(parseObjectYaml(req.description), &error);
  } catch (const std::exception& e) {
    error = e.what();
  }
  return answer(res, ok, error, "add_object");
}

bool SimServices::removeObject(behavior_msgs::SimRemoveObject::Request& req,
                               behavior_msgs::SimRemoveObject::Response& res) {
  std::string error;
  const bool ok = world_->removeObject(req.name, &error);
  return answer(res, ok, error, ("remove_object " + req.name).c_str());
}

bool SimServices::reset(behavior_msgs::SimReset::Request& req, behavior_msgs::SimReset::Response& res) {
  std::string error;
  const bool ok = reset_(req.use_seed, req.seed, &error);
  return answer(res, ok, error, "reset");
}
}  // namespace bullet_sim
