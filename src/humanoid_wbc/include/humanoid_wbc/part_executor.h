#pragma once
// Runs the commands of one body part: starts the queue's next command (resolving its frames),
// turns it into a drive for the whole-body IK each tick (fixed joint targets for jointspace
// commands, a weighted task for taskspace goals and trajectories), holds the result afterwards,
// and reports completion or failure from the measured robot.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "humanoid_wbc/controller_parameters.h"
#include "humanoid_wbc/motion_interpolation.h"
#include "humanoid_wbc/part_command_queue.h"
#include "humanoid_wbc/robot_model.h"
#include "humanoid_wbc/whole_body_ik.h"

namespace humanoid_wbc {

// Resolves a pose in any frame to the world frame, or says why it cannot.
using FrameResolver = std::function<bool(const FramePose& pose, Eigen::Isometry3d* world, std::string* error)>;

class PartExecutor {
 public:
  enum class Drive { None, Joints, Frame };

  PartExecutor(BodyPart part, const RobotModel& model, const ControllerParameters& parameters);

  BodyPart part() const { return part_; }
  PartCommandQueue& queue() { return queue_; }
  Drive drive() const { return drive_; }
  bool executing() const { return executing_; }
  const std::string& activeId() const { return active_id_; }
  int controlLink() const { return control_link_; }

  // Idle drives: keep the part's joints of q, keep the control frame at a world pose, or nothing
  // (the controller's default tasks drive the part).
  void holdJoints(const Eigen::VectorXd& q);
  void holdFrame(const Eigen::Isometry3d& world_pose);
  void release();

  // Starts the queue's active command when it has not started; `desired` is the IK's model
  // (start of interpolation), `measured` the robot's.
  void startPending(double now, const RobotModel& desired, const Eigen::Isometry3d& world_to_model,
                    const FrameResolver& resolver, std::vector<CommandStatusUpdate>* updates);

  // world_to_model maps world goals into the IK's model (the measured-to-desired base offset);
  // appends this part's drive.
  void contribute(double now, const Eigen::Isometry3d& world_to_model, std::vector<IkTask>* tasks,
                  std::vector<int>* task_owner, std::vector<bool>* fixed, Eigen::VectorXd* fixed_position) const;

  // Reports on the running command from the measured robot and the IK's error for this part's task.
  void evaluate(double now, const RobotModel& measured, const RobotModel& desired, const IkTaskError* model_error,
                std::vector<CommandStatusUpdate>* updates);

  // When the running command should end (s, controller clock): its duration's end, or, running
  // late (settling into tolerance after it), now + one status period; 0 when none runs.
  double expectedCompletion(double now) const;
  // When the command queued last would complete: after the running command (or, when the active
  // command has not started yet, `start_delay` s and its nominal duration), each queued command
  // for its nominal duration; 0 when one of them cannot tell.
  double expectedCompletionOfQueue(double now, double start_delay) const;

  // Aborts through the queue and holds where the part is now (desired model).
  void abort(double now, const std::string& id, const std::string& reason, const RobotModel& desired,
             std::vector<CommandStatusUpdate>* updates);

 private:
  void startCommand(const PartCommand& command, double now, const RobotModel& desired,
                    const Eigen::Isometry3d& world_to_model, const FrameResolver& resolver,
                    std::vector<CommandStatusUpdate>* updates);
  void finish(CommandState state, const std::string& reason, std::vector<CommandStatusUpdate>* updates);
  void holdAfter(const RobotModel& desired);
  bool keepsFrame() const;
  CommandStatusUpdate report(CommandState state, const std::string& reason) const;
  CommandStatusUpdate executingReport(double now) const;  // with the expected completion
  void measure(const RobotModel& measured, double* position_error, double* orientation_error) const;
  Eigen::Isometry3d frameGoal(double now) const;

  BodyPart part_;
  const BodyPartInfo& info_;
  const ControllerParameters& parameters_;
  std::vector<int> joints_;  // model indices, command order
  int control_link_ = -1;
  PartCommandQueue queue_;

  Drive drive_ = Drive::None;
  Eigen::VectorXd joint_start_, joint_goal_;
  std::optional<PoseTrajectory> trajectory_;
  Eigen::Isometry3d held_frame_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d correction_ = Eigen::Vector3d::Zero();
  double start_time_ = 0.0, end_time_ = 0.0, last_report_ = -1e9;
  bool executing_ = false;
  bool hold_in_world_ = false;
  std::string active_id_;
  double position_tolerance_ = 0.0, orientation_tolerance_ = 0.0;  // m, rad
  double position_weight_ = 0.0, orientation_weight_ = 0.0;
  double last_position_error_ = 0.0, last_orientation_error_ = 0.0;
  IkTaskError last_model_error_;
};

}  // namespace humanoid_wbc
