#include "sim_node.h"

#include "bullet_sim/real_time_pacer.h"
#include "camera_publisher.h"
#include "ground_truth_publisher.h"
#include "robot_interface.h"
#include "sim_services.h"

#include <rosgraph_msgs/Clock.h>

#include <chrono>
#include <thread>

namespace bullet_sim {
SimNode::SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
  nh_.setCallbackQueue(&queue_);
  pnh_.setCallbackQueue(&queue_);
  std::string world_file, robot_file, support;
  if (!pnh_.getParam("world_file", world_file) || !pnh_.getParam("robot_file", robot_file))
    throw std::runtime_error("~world_file and ~robot_file are required");
  int seed = 0;
  pnh_.param("seed", seed, 0);
  seed_ = static_cast<uint32_t>(seed);
  double physics_rate, joint_state_rate, ground_truth_rate;
  pnh_.param("physics_rate", physics_rate, 1000.0);
  pnh_.param("joint_state_rate", joint_state_rate, 500.0);
  pnh_.param("ground_truth_rate", ground_truth_rate, 50.0);
  pnh_.param("real_time_factor", real_time_factor_, 1.0);
  pnh_.param("duration", duration_, 0.0);
  pnh_.param("wait_for_command", wait_for_command_, false);
  pnh_.param("lockstep", lockstep_, false);
  pnh_.param("lockstep_timeout", lockstep_timeout_, 0.1);
  pnh_.param<std::string>("pelvis_support", support, "none");
  if (support != "none" && support != "soft")
    throw std::runtime_error("~pelvis_support must be none or soft, not '" + support + "'");
  support_.enabled = support == "soft";
  pnh_.param("pelvis_support_stiffness", support_.linear_stiffness, support_.linear_stiffness);
  pnh_.param("pelvis_support_damping", support_.linear_damping, support_.linear_damping);
  pnh_.param("pelvis_support_angular_stiffness", support_.angular_stiffness, support_.angular_stiffness);
  pnh_.param("pelvis_support_angular_damping", support_.angular_damping, support_.angular_damping);
  dt_ = 1.0 / physics_rate;
  joint_state_every_ = std::max(1, static_cast<int>(std::lround(physics_rate / joint_state_rate)));
  ground_truth_every_ = std::max(1, static_cast<int>(std::lround(physics_rate / ground_truth_rate)));

  robot_config_ = loadRobotConfig(robot_file);
  nominal_world_ = loadWorldFile(world_file);
  world_ = makeWorld(seed_);

  std::string world_frame;
  pnh_.param<std::string>("world_frame", world_frame, "world");
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("clock", 10);
  robot_ = std::make_unique<RobotInterface>(nh_, pnh_, robot_config_.base_link);
  ground_truth_ = std::make_unique<GroundTruthPublisher>(nh_, world_frame);
  camera_ = std::make_unique<CameraPublisher>(nh_, pnh_, robot_file);
  services_ = std::make_unique<SimServices>(
      nh_, world_, [this](bool use_seed, uint32_t seed, std::string* error) { return reset(use_seed, seed, error); });
  ROS_INFO(
      "sim: world '%s' seed %u, %zu objects, %zu robot joints, physics %.0f Hz, real-time factor %s, pelvis "
      "support %s",
      nominal_world_.name.c_str(), seed_, nominal_world_.objects.size(), world_->jointNames().size(), physics_rate,
      real_time_factor_ > 0 ? std::to_string(real_time_factor_).c_str() : "unbounded", support.c_str());
}

SimNode::~SimNode() = default;

std::unique_ptr<PhysicsWorld> SimNode::makeWorld(uint32_t seed) const {
  auto world = std::make_unique<PhysicsWorld>(randomized(nominal_world_, seed), robot_config_, dt_);
  world->setPelvisSupport(support_);
  return world;
}

bool SimNode::reset(bool use_seed, uint32_t seed, std::string* error) {
  try {
    // Build first: a world file that fails to load leaves the running world untouched.
    auto fresh = makeWorld(use_seed ? seed : seed_);
    if (world_->hasRobot() && fresh->hasRobot())
      fresh->servos().copyTargets(world_->servos());  // the controller's last commands persist
    time_offset_ += world_->time();
    world_ = std::move(fresh);
    if (use_seed) seed_ = seed;
    return true;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

ros::Time SimNode::now() const { return ros::Time(time_offset_ + world_->time()); }

void SimNode::waitForController(const ros::Time& stamp) {
  // Lockstep: the controller's answer to this state is applied before the next step, however
  // loaded the machine is; a silent controller costs at most lockstep_timeout of wall time. The
  // queue's wait is a condition variable: the command's arrival wakes this thread at once.
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration<double>(lockstep_timeout_);
  while (running() && robot_->lastCommandStamp() < stamp) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0) break;
    queue_.callAvailable(ros::WallDuration(left));
  }
  lockstep_wait_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
}

// A dead controller must not slow the world to one step per lockstep_timeout: once it misses one,
// physics runs on at its own pace (the servos keep their last targets) until a command arrives again.
void SimNode::lockstep(const ros::Time& stamp) {
  if (controller_silent_) {
    if (robot_->lastCommandStamp() == silent_since_command_) return;
    controller_silent_ = false;
    ROS_WARN_THROTTLE(5.0, "sim: the controller answers again; lockstep resumes");
  }
  waitForController(stamp);
  if (robot_->lastCommandStamp() < stamp) {
    controller_silent_ = true;
    silent_since_command_ = robot_->lastCommandStamp();
    ROS_WARN_THROTTLE(5.0,
                      "sim: no answer from the controller within %.3f s; running without lockstep until it answers",
                      lockstep_timeout_);
  }
}

bool SimNode::run() {
  using Clock = std::chrono::steady_clock;
  if (wait_for_command_ && world_->hasRobot()) {
    // A limp robot would fall before its controller connects: hold physics (and /clock) still.
    ROS_INFO("sim: waiting for the first joint command before starting physics");
    rosgraph_msgs::Clock clock;
    clock.clock = now();
    while (running() && !robot_->commandPending()) {
      clock_pub_.publish(clock);
      robot_->publish(*world_, clock.clock);
      queue_.callAvailable(ros::WallDuration(0.02));
    }
  }
  const RealTimePacer pacer(real_time_factor_);
  const auto wall_start = Clock::now();
  const double sim_start = time_offset_ + world_->time();
  long step = 0;
  rosgraph_msgs::Clock clock;
  bool duration_reached = false;
  while (running()) {
    queue_.callAvailable();  // commands and services run here, between steps, on this thread
    robot_->applyCommands(*world_);
    world_->step();
    ++step;
    const ros::Time stamp = now();
    clock.clock = stamp;
    clock_pub_.publish(clock);
    if (step % joint_state_every_ == 0) {
      robot_->publish(*world_, stamp);
      if (lockstep_) lockstep(stamp);
    }
    if (step % ground_truth_every_ == 0) ground_truth_->publish(*world_, stamp);
    camera_->update(*world_, stamp);

    const double sim_elapsed = stamp.toSec() - sim_start;
    const double wall_elapsed = std::chrono::duration<double>(Clock::now() - wall_start).count();
    if (duration_ > 0 && sim_elapsed >= duration_) {
      duration_reached = true;
      break;
    }
    const double wait = pacer.waitSeconds(sim_elapsed, wall_elapsed);
    if (wait > 0.002)  // sleep in chunks; the OS cannot sleep 1 ms precisely anyway
      std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    if (step % 10000 == 0)
      ROS_DEBUG("sim: %.1f s simulated, real-time factor %.2f", sim_elapsed,
                RealTimePacer::achieved(sim_elapsed, wall_elapsed));
  }
  const double sim_elapsed = now().toSec() - sim_start;
  const double wall_elapsed = std::chrono::duration<double>(Clock::now() - wall_start).count();
  ROS_INFO("sim: simulated %.2f s in %.2f s wall, real-time factor %.2f", sim_elapsed, wall_elapsed,
           RealTimePacer::achieved(sim_elapsed, wall_elapsed));
  // Where the wall time went: what bounds the factor (physics and camera, or the controller's answers).
  if (lockstep_)
    ROS_INFO("sim: %.2f s of the wall time waiting for the controller's answers (%.0f us per joint state)",
             lockstep_wait_seconds_, 1e6 * lockstep_wait_seconds_ / std::max(1L, step / joint_state_every_));
  return duration_reached;
}
}  // namespace bullet_sim
