#pragma once
// A recorded run (a bag written by `executor.launch record:=true`), opened for replay: the
// executor whose tree state it holds, its time range and when that tree state changed.
// Opening checks what replay needs and throws std::runtime_error naming the file and the problem.

#include <memory>
#include <string>
#include <vector>

#include <rosbag/bag.h>

#include <behavior_msgs/TreeSnapshot.h>

namespace behavior_core {

class RecordedRun {
 public:
  explicit RecordedRun(const std::string& path);

  const std::string& path() const { return path_; }
  rosbag::Bag& bag() { return *bag_; }
  // The executor node whose ~tree_state was recorded, e.g. "/behavior_executor".
  const std::string& executor() const { return executor_; }
  const std::string& treeTopic() const { return tree_topic_; }
  // Every other recorded topic but the executor's sync protocol (edits, refusals, clock, authority).
  const std::vector<std::string>& otherTopics() const { return other_topics_; }
  ros::Time begin() const { return begin_; }
  ros::Time end() const { return end_; }
  double duration() const { return (end_ - begin_).toSec(); }
  // s from begin() at which the recorded tree state changed (status, root fields, definitions,
  // layout, logs), the first snapshot included.
  const std::vector<double>& treeChangeTimes() const { return change_times_; }

 private:
  std::string path_;
  std::unique_ptr<rosbag::Bag> bag_;
  std::string executor_;
  std::string tree_topic_;
  std::vector<std::string> other_topics_;
  ros::Time begin_, end_;
  std::vector<double> change_times_;
};

// What identifies a tree state in a snapshot (not its sequence, stamps or acknowledgements).
std::string treeStateSignature(const behavior_msgs::TreeSnapshot& snapshot);

}  // namespace behavior_core
