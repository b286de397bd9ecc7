#include "behavior_core/ros/replay_player.h"

#include <stdexcept>

#include <rosbag/view.h>
#include <topic_tools/shape_shifter.h>

#include <behavior_msgs/EditRefusal.h>
#include <behavior_msgs/ReplayStatus.h>
#include <tf2_msgs/TFMessage.h>

#include "behavior_core/definition_fields.h"

namespace behavior_core {

namespace {

constexpr double kTickRate = 30.0;     // Hz: snapshots and playback, as an executor syncs
constexpr double kStatusPeriod = 0.1;  // s
constexpr double kJumpSeconds = 2.0;   // a move this far is a jump: republish the state, not the stream
constexpr double kLatestWindow = 2.0;  // s of recording searched for each topic's state at a jump
const ros::Duration kAfter(0, 1);      // a range that starts just after a time

bool isTfStatic(const std::string& topic) {
  return topic.size() >= 9 && topic.compare(topic.size() - 9, 9, "tf_static") == 0;
}

ros::Time wallNow() {
  ros::WallTime now = ros::WallTime::now();
  return ros::Time(now.sec, now.nsec);
}

// When a replica fed the recording first holds the whole tree (the recorder's watching replica asks
// for every payload it misses, so this is within a sync period or two of the start).
double firstCompleteTime(RecordedRun& run, const NodeTypeRegistry& registry) {
  sync::ReplicaTree replica(registry, 1);
  rosbag::View view(run.bag(), rosbag::TopicQuery(run.treeTopic()));
  for (const rosbag::MessageInstance& message : view) {
    auto snapshot = message.instantiate<behavior_msgs::TreeSnapshot>();
    if (!snapshot) continue;
    replica.applySnapshot(*snapshot, 0.0);
    if (replica.synchronized()) return (message.getTime() - run.begin()).toSec();
  }
  throw std::runtime_error(run.path() + ": its tree state never becomes complete (a node's full payload is not " +
                           "in the recording, or a node type in it is not installed here)");
}

std::vector<double> changesAfter(const std::vector<double>& changes, double time) {
  std::vector<double> after;
  for (double change : changes)
    if (change > time) after.push_back(change);
  return after;
}

}  // namespace

ReplayPlayer::ReplayPlayer(ros::NodeHandle& node_handle, const std::string& bag_path, const NodeTypeRegistry& registry,
                           const Options& options)
    : run_(std::make_unique<RecordedRun>(bag_path)),
      registry_(registry),
      options_(options),
      first_complete_(firstCompleteTime(*run_, registry)),
      timeline_(run_->duration(), changesAfter(run_->treeChangeTimes(), first_complete_)),
      replay_handle_(node_handle, options.ns),
      executor_handle_(node_handle, options.ns + run_->executor()),
      robot_id_(randomId()) {
  if (std::string error = timeline_.setRate(options.rate); !error.empty())
    throw std::runtime_error(bag_path + ": --rate: " + error);
  if (std::string error = timeline_.seek(options.start); !error.empty())
    throw std::runtime_error(bag_path + ": --start: " + error);

  tree_publisher_ = executor_handle_.advertise<behavior_msgs::TreeSnapshot>("tree_state", 5);
  refusal_publisher_ = executor_handle_.advertise<behavior_msgs::EditRefusal>("edit_refusals", 20);
  authority_publisher_ = executor_handle_.advertise<behavior_msgs::AuthorityState>("authority_state", 1, true);
  status_publisher_ = replay_handle_.advertise<behavior_msgs::ReplayStatus>("status", 1, true);
  clock_ = std::make_unique<PeerClockSync>(executor_handle_, "clock", robot_id_);
  edits_subscriber_ = executor_handle_.subscribe("operator_edits", 50, &ReplayPlayer::onEdits, this);
  authority_service_ = executor_handle_.advertiseService("authority", &ReplayPlayer::onAuthority, this);
  control_service_ = replay_handle_.advertiseService("control", &ReplayPlayer::onControl, this);

  behavior_msgs::AuthorityState authority;
  authority.last_event = readOnlyReason();
  authority_publisher_.publish(authority);

  rebuild(timeline_.time());
  publishTree();
  if (!options.paused) timeline_.play();
  publishStatus();
  last_tick_ = ros::WallTime::now();
  timer_ = replay_handle_.createWallTimer(ros::WallDuration(1.0 / kTickRate), &ReplayPlayer::tick, this);
}

ReplayPlayer::~ReplayPlayer() {
  sync_.reset();  // it refers to the replica's tree
  replica_.reset();
}

std::string ReplayPlayer::readOnlyReason() const {
  return "read-only: " + options_.ns + run_->executor() + " replays " + run_->path() +
         "; edits are refused (edit the live executor " + run_->executor() + " instead)";
}

void ReplayPlayer::tick(const ros::WallTimerEvent&) {
  const ros::WallTime now = ros::WallTime::now();
  const double previous = timeline_.time();
  timeline_.advance((now - last_tick_).toSec());
  last_tick_ = now;
  if (timeline_.time() != previous) follow(previous);
  publishTree();
  if ((now - last_status_).toSec() >= kStatusPeriod || timeline_.time() != previous) publishStatus();
}

void ReplayPlayer::follow(double previous) {
  const double time = timeline_.time();
  if (time < previous) {
    // Back in time: the tree from the start, unless it still shows the first complete tree.
    if (time > first_complete_ || fed_until_ > first_complete_) {
      rebuild(time);
      return;
    }
    republishLatest(time);
    return;
  }
  if (time > fed_until_) feedTree(fed_until_, time, false);
  if (time - previous > kJumpSeconds)
    republishLatest(time);
  else
    republish(previous, time);
}

void ReplayPlayer::rebuild(double time) {
  // A new instance id: replicas following the replay start over from the tree at this time.
  sync_.reset();
  replica_ = std::make_unique<sync::ReplicaTree>(registry_, randomId());
  sync_ = std::make_unique<sync::RobotTreeSync>(replica_->tree(), robot_id_, randomId());
  published_definitions_.clear();
  layout_.clear();
  feedTree(0.0, std::max(time, first_complete_), true);
  republishLatest(time);
}

void ReplayPlayer::feedTree(double from, double to, bool include_from) {
  const ros::Time begin = run_->begin();
  ros::Time start = begin + ros::Duration(std::max(0.0, from));
  if (!include_from) start += kAfter;
  const ros::Time end = begin + ros::Duration(to);
  fed_until_ = to;
  if (start > end) return;
  rosbag::View view(run_->bag(), rosbag::TopicQuery(run_->treeTopic()), start, end);
  for (const rosbag::MessageInstance& message : view)
    if (auto snapshot = message.instantiate<behavior_msgs::TreeSnapshot>()) replica_->applySnapshot(*snapshot, 0.0);

  // The replica's tree is the robot's tree of this player: its layout changes and definition
  // changes become the player's own, so the replicas following it adopt them.
  const double now = ros::WallTime::now().toSec();
  std::string layout;
  for (const NodeState* node : replica_->tree().nodes())
    layout += std::to_string(node->id()) + ":" + std::to_string(node->children().size()) + ",";
  if (layout != layout_) {
    sync_->topologyChanged(now);
    layout_ = std::move(layout);
  }
  std::unordered_map<const NodeDefinition*, std::string> definitions;
  for (const NodeState* node : replica_->tree().nodes()) {
    const NodeDefinition& definition = node->definition();
    if (definitions.count(&definition)) continue;
    std::string json = definition.filePath() + "\n" + fieldsToJson(definition);
    auto published = published_definitions_.find(&definition);
    if (published != published_definitions_.end() && published->second != json)
      ++sync_->metadata().of(definition).revision;
    definitions.emplace(&definition, std::move(json));
  }
  published_definitions_ = std::move(definitions);
}

void ReplayPlayer::republish(double from, double to) {
  if (run_->otherTopics().empty()) return;
  rosbag::View view(run_->bag(), rosbag::TopicQuery(run_->otherTopics()), run_->begin() + ros::Duration(from) + kAfter,
                    run_->begin() + ros::Duration(to));
  for (const rosbag::MessageInstance& message : view) publishRecorded(message);
}

void ReplayPlayer::republishLatest(double time) {
  if (run_->otherTopics().empty()) return;
  const ros::Time at = run_->begin() + ros::Duration(time);
  std::vector<std::string> static_topics, streams;
  for (const auto& topic : run_->otherTopics()) (isTfStatic(topic) ? static_topics : streams).push_back(topic);
  if (!static_topics.empty()) {
    rosbag::View view(run_->bag(), rosbag::TopicQuery(static_topics), run_->begin(), at);
    for (const rosbag::MessageInstance& message : view) publishRecorded(message);
  }
  if (streams.empty()) return;
  // Each publisher's last message on each topic: the state of the scene, robot and camera then.
  // In seconds: a run recorded on sim time starts near 0, and a ros::Time cannot go below it.
  const ros::Time from(std::max(run_->begin().toSec(), at.toSec() - kLatestWindow));
  rosbag::View view(run_->bag(), rosbag::TopicQuery(streams), from, at);
  std::map<std::pair<std::string, std::string>, rosbag::MessageInstance> latest;
  for (const rosbag::MessageInstance& message : view) {
    std::pair<std::string, std::string> key{message.getTopic(), message.getCallerId()};
    latest.erase(key);  // a MessageInstance cannot be assigned
    latest.emplace(std::move(key), message);
  }
  for (const auto& [key, message] : latest) publishRecorded(message);
}

void ReplayPlayer::publishRecorded(const rosbag::MessageInstance& message) {
  const std::string& topic = message.getTopic();
  const std::string relative = !topic.empty() && topic.front() == '/' ? topic.substr(1) : topic;  // under <ns>
  auto publisher = recorded_publishers_.find(topic);
  const bool tf = message.getDataType() == "tf2_msgs/TFMessage" && !isTfStatic(topic);
  if (tf) {
    auto transforms = message.instantiate<tf2_msgs::TFMessage>();
    if (!transforms) return;
    if (publisher == recorded_publishers_.end())
      publisher =
          recorded_publishers_.emplace(topic, replay_handle_.advertise<tf2_msgs::TFMessage>(relative, 100)).first;
    // Stamped now: rviz drops transforms older than what it holds, and scrubbing goes back.
    const ros::Time now = wallNow();
    for (auto& transform : transforms->transforms) transform.header.stamp = now;
    publisher->second.publish(transforms);
    return;
  }
  auto shape = message.instantiate<topic_tools::ShapeShifter>();
  if (!shape) return;
  if (publisher == recorded_publishers_.end())
    publisher = recorded_publishers_.emplace(topic, shape->advertise(replay_handle_, relative, 10, true)).first;
  publisher->second.publish(*shape);
}

void ReplayPlayer::publishTree() {
  auto snapshot = boost::make_shared<behavior_msgs::TreeSnapshot>();
  sync_->buildSnapshot(*snapshot, ros::WallTime::now().toSec(), replica_->behaviorFile());
  tree_publisher_.publish(snapshot);
}

void ReplayPlayer::fillStatus(behavior_msgs::ReplayStatus& status) const {
  status.bag = run_->path();
  status.executor = run_->executor();
  status.time = timeline_.time();
  status.duration = timeline_.duration();
  status.recorded_stamp = run_->begin() + ros::Duration(timeline_.time());
  status.playing = timeline_.playing();
  status.rate = timeline_.rate();
  status.tree_changes = timeline_.changeTimes().size();
  status.tree_change_index = timeline_.changesSoFar();
}

void ReplayPlayer::publishStatus() {
  behavior_msgs::ReplayStatus status;
  fillStatus(status);
  status_publisher_.publish(status);
  last_status_ = ros::WallTime::now();
}

void ReplayPlayer::onEdits(const behavior_msgs::OperatorEdits::ConstPtr& edits) {
  // Payload requests are answered (anyone may watch); every write is refused.
  const double now = ros::WallTime::now().toSec();
  for (const auto& refusal : sync_->applyEdits(*edits, clock_->offset(edits->sender_id), now, readOnlyReason())) {
    behavior_msgs::EditRefusal message;
    message.sender_id = edits->sender_id;
    message.sequence = edits->sequence;
    message.node_id = refusal.node_id;
    message.field = refusal.field;
    message.reason = refusal.reason;
    refusal_publisher_.publish(message);
  }
}

bool ReplayPlayer::onAuthority(behavior_msgs::OperatorAuthority::Request& request,
                               behavior_msgs::OperatorAuthority::Response& response) {
  response.state.last_event = readOnlyReason();
  response.success = request.action == behavior_msgs::OperatorAuthority::Request::QUERY;
  response.message = response.success ? "nobody holds the lease of a replay: " + readOnlyReason() : readOnlyReason();
  return true;
}

bool ReplayPlayer::onControl(behavior_msgs::ReplayControl::Request& request,
                             behavior_msgs::ReplayControl::Response& response) {
  using Request = behavior_msgs::ReplayControl::Request;
  const double previous = timeline_.time();
  std::string error;
  switch (request.action) {
    case Request::PLAY: error = timeline_.play(); break;
    case Request::PAUSE: timeline_.pause(); break;
    case Request::STEP: error = timeline_.stepForward(); break;
    case Request::STEP_BACK: error = timeline_.stepBack(); break;
    case Request::SEEK: error = timeline_.seek(request.time); break;
    case Request::SET_RATE: error = timeline_.setRate(request.rate); break;
    default: error = "unknown action " + std::to_string(request.action);
  }
  if (timeline_.time() != previous) follow(previous);
  last_tick_ = ros::WallTime::now();
  publishTree();
  publishStatus();
  response.success = error.empty();
  response.message = error.empty() ? "ok" : run_->path() + ": " + error;
  fillStatus(response.status);
  return true;
}

}  // namespace behavior_core
