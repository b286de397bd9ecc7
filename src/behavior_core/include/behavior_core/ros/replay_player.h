#pragma once
// Plays a recorded run back on a timeline, read-only (behavior_cli replay BAG). Under a replay
// namespace (default /replay) it stands in for the recorded executor: <ns><executor>/tree_state is
// the recorded tree at the replay time (so OperatorReplica, the CLI and the rviz panel follow it as
// they follow a robot), every edit is refused naming the bag, and no edit service is offered. The
// other recorded topics come back under <ns> (/tf as <ns>/tf, restamped now so rviz keeps them
// across scrubs; the live tf tree is untouched). <ns>/control (behavior_msgs/ReplayControl) plays,
// pauses, steps and seeks; <ns>/status (behavior_msgs/ReplayStatus) says where it stands.

#include <map>
#include <memory>
#include <string>
#include <unordered_map>

#include <ros/ros.h>

#include <behavior_msgs/OperatorAuthority.h>
#include <behavior_msgs/OperatorEdits.h>
#include <behavior_msgs/ReplayControl.h>

#include "behavior_core/node_type_registry.h"
#include "behavior_core/replay_timeline.h"
#include "behavior_core/ros/peer_clock_sync.h"
#include "behavior_core/ros/recorded_run.h"
#include "behavior_core/sync/replica_tree.h"
#include "behavior_core/sync/robot_tree_sync.h"

namespace behavior_core {

class ReplayPlayer {
 public:
  struct Options {
    std::string ns = "/replay";
    double rate = 1.0;
    double start = 0.0;  // s from the start of the recording
    bool paused = false;
  };
  // Throws std::runtime_error naming the file and what is wrong with it or with the options.
  ReplayPlayer(ros::NodeHandle& node_handle, const std::string& bag_path, const NodeTypeRegistry& registry,
               const Options& options);
  ~ReplayPlayer();

  const ReplayTimeline& timeline() const { return timeline_; }
  const RecordedRun& run() const { return *run_; }
  // Why an edit of the replay is refused.
  std::string readOnlyReason() const;

 private:
  void tick(const ros::WallTimerEvent&);
  // Brings what is published to the replay time after the timeline moved from previous.
  void follow(double previous);
  void rebuild(double time);
  void feedTree(double from, double to, bool include_from);
  void republish(double from, double to);
  void republishLatest(double time);
  void publishRecorded(const rosbag::MessageInstance& message);
  void publishTree();
  void publishStatus();
  void onEdits(const behavior_msgs::OperatorEdits::ConstPtr& edits);
  bool onAuthority(behavior_msgs::OperatorAuthority::Request& request,
                   behavior_msgs::OperatorAuthority::Response& response);
  bool onControl(behavior_msgs::ReplayControl::Request& request, behavior_msgs::ReplayControl::Response& response);
  void fillStatus(behavior_msgs::ReplayStatus& status) const;

  std::unique_ptr<RecordedRun> run_;
  const NodeTypeRegistry& registry_;
  Options options_;
  double first_complete_;  // s: the first recorded snapshot with the whole tree; earlier times show it
  ReplayTimeline timeline_;
  double fed_until_ = -1.0;  // s: the tree holds every recorded snapshot up to here

  ros::NodeHandle replay_handle_;    // <ns>
  ros::NodeHandle executor_handle_;  // <ns><executor>
  std::uint64_t robot_id_;
  std::unique_ptr<sync::ReplicaTree> replica_;
  std::unique_ptr<sync::RobotTreeSync> sync_;
  std::unordered_map<const NodeDefinition*, std::string> published_definitions_;
  std::string layout_;
  std::unique_ptr<PeerClockSync> clock_;

  ros::Publisher tree_publisher_, refusal_publisher_, authority_publisher_, status_publisher_;
  ros::Subscriber edits_subscriber_;
  ros::ServiceServer authority_service_, control_service_;
  std::map<std::string, ros::Publisher> recorded_publishers_;
  ros::WallTimer timer_;
  ros::WallTime last_tick_;
  ros::WallTime last_status_;
};

}  // namespace behavior_core
