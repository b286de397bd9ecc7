#include "behavior_core/ros/recorded_run.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <rosbag/view.h>

namespace behavior_core {

namespace {

const char* const kSyncTopics[] = {"/operator_edits", "/edit_refusals", "/clock", "/authority_state"};

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

template <class T>
void appendBytes(std::string& out, const std::vector<T>& values) {
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  out.push_back('|');
}

}  // namespace

std::string treeStateSignature(const behavior_msgs::TreeSnapshot& s) {
  std::string out = std::to_string(s.instance_id) + "|" + s.behavior_file + "|" +
                    std::to_string(s.automatic_execution) + std::to_string(s.next_execution_index) +
                    std::to_string(s.manual_step_requested) + std::to_string(s.concurrency_enabled) +
                    std::to_string(s.preview_mode) + std::to_string(s.reset_failures_requested) + "|" +
                    std::to_string(s.root_id) + "|" + std::to_string(s.next_node_id) + "|";
  appendBytes(out, s.ids);
  appendBytes(out, s.child_counts);
  appendBytes(out, s.definition_ids);
  appendBytes(out, s.definition_revisions);
  appendBytes(out, s.status_bits);
  return out;
}

RecordedRun::RecordedRun(const std::string& path) : path_(path), bag_(std::make_unique<rosbag::Bag>()) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw std::runtime_error(path + ": no such bag file");
  try {
    bag_->open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": not a readable bag (" + std::string(e.what()) + ")");
  }
  std::vector<std::string> tree_topics;
  std::vector<std::string> all_topics;
  {
    rosbag::View everything(*bag_);
    for (const rosbag::ConnectionInfo* connection : everything.getConnections()) {
      const std::string& topic = connection->topic;
      if (std::find(all_topics.begin(), all_topics.end(), topic) != all_topics.end()) continue;
      all_topics.push_back(topic);
      if (connection->datatype == "behavior_msgs/TreeSnapshot" && endsWith(topic, "tree_state"))
        tree_topics.push_back(topic);
    }
    if (everything.size() > 0) {
      begin_ = everything.getBeginTime();
      end_ = everything.getEndTime();
    }
  }
  if (tree_topics.empty()) {
    std::string listed;
    for (const auto& topic : all_topics) listed += (listed.empty() ? "" : ", ") + topic;
    throw std::runtime_error(path + ": holds no tree state (no behavior_msgs/TreeSnapshot on <executor>/tree_state; " +
                             "recorded topics: " + (listed.empty() ? "none" : listed) + ")");
  }
  if (tree_topics.size() > 1)
    throw std::runtime_error(path + ": holds the tree state of " + std::to_string(tree_topics.size()) + " executors (" +
                             tree_topics[0] + ", " + tree_topics[1] + "); replay plays one");
  tree_topic_ = tree_topics.front();
  executor_ = tree_topic_.substr(0, tree_topic_.size() - std::string("tree_state").size());
  if (!executor_.empty() && executor_.back() == '/') executor_.pop_back();
  if (executor_.empty() || executor_.front() != '/') executor_ = "/" + executor_;  // bags may name topics relative
  for (const auto& topic : all_topics) {
    bool sync = topic == tree_topic_;
    const std::string absolute = topic.empty() || topic.front() != '/' ? "/" + topic : topic;
    for (const char* suffix : kSyncTopics) sync = sync || absolute == executor_ + suffix;
    if (!sync) other_topics_.push_back(topic);
  }

  std::string last;
  std::map<std::uint32_t, std::size_t> log_sizes;
  try {
    rosbag::View tree_view(*bag_, rosbag::TopicQuery(tree_topic_));
    for (const rosbag::MessageInstance& message : tree_view) {
      auto snapshot = message.instantiate<behavior_msgs::TreeSnapshot>();
      if (!snapshot) continue;
      std::string signature = treeStateSignature(*snapshot);
      bool changed = signature != last;
      for (const auto& payload : snapshot->full_payloads) {
        auto [it, inserted] = log_sizes.try_emplace(payload.id, payload.log.size());
        if (!inserted && it->second != payload.log.size()) changed = true;
        it->second = payload.log.size();
      }
      if (changed) change_times_.push_back((message.getTime() - begin_).toSec());
      last = std::move(signature);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": its tree state cannot be read (" + std::string(e.what()) + ")");
  }
  if (change_times_.empty()) throw std::runtime_error(path + ": holds no tree state (" + tree_topic_ + " is empty)");
}

}  // namespace behavior_core
