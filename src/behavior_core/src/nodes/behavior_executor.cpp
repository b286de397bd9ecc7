#include "behavior_executor.h"

#include <cstdlib>

#include <behavior_msgs/EditRefusal.h>
#include <behavior_msgs/LeafEvent.h>
#include <behavior_msgs/TreeSnapshot.h>
#include <std_msgs/Empty.h>

#include "behavior_core/mirror_table_file.h"
#include "behavior_core/robot_link.h"
#include "behavior_core/ros/ros_robot_link.h"
#include "behavior_core/tree_validation.h"

namespace behavior_core {

namespace {
constexpr std::size_t kInboxLimit = 200;  // a flooding operator cannot grow the robot's memory

// rosconsole, named after the node: "[behavior.Grasp lever] cannot start: ...".
class RosconsoleLogSink : public NodeLogSink {
 public:
  void write(LogLevel level, const std::string& node_name, const std::string& text) override {
    switch (level) {
      case LogLevel::Debug: ROS_DEBUG_STREAM_NAMED("behavior", "[" << node_name << "] " << text); break;
      case LogLevel::Info: ROS_INFO_STREAM_NAMED("behavior", "[" << node_name << "] " << text); break;
      case LogLevel::Warn: ROS_WARN_STREAM_NAMED("behavior", "[" << node_name << "] " << text); break;
      case LogLevel::Error: ROS_ERROR_STREAM_NAMED("behavior", "[" << node_name << "] " << text); break;
    }
  }
};

// ~edit_log_file, else $ROS_HOME/behavior_edit_log.jsonl (ROS_HOME defaults to ~/.ros).
std::string editLogPath(ros::NodeHandle& private_handle) {
  std::string path;
  if (private_handle.getParam("edit_log_file", path) && !path.empty()) return path;
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  std::string dir = ros_home && *ros_home ? ros_home : std::string(home && *home ? home : "/tmp") + "/.ros";
  return dir + "/behavior_edit_log.jsonl";
}

// ~mirror_table_file: config/robots/<robot>_mirror.yaml (behavior_core executor.launch).
MirrorTable loadMirrorTable(ros::NodeHandle& private_handle) {
  MirrorTable table;
  std::string path, error;
  if (!private_handle.getParam("mirror_table_file", path)) {
    ROS_WARN("no ~mirror_table_file: mirroring joint angles and right-side presets will be refused");
  } else if (!loadMirrorTableFile(path, table, error)) {
    ROS_ERROR_STREAM("~mirror_table_file: " << error << "; mirroring joint angles will be refused");
  }
  return table;
}
}  // namespace

BehaviorExecutorNode::BehaviorExecutorNode(ros::NodeHandle& node_handle, ros::NodeHandle& private_handle)
    : robot_id_(randomId()) {
  for (const auto& error : registry_.loadErrors()) ROS_ERROR_STREAM(error);
  ROS_INFO_STREAM("node types: " << registry_.knownTypesText());

  std::string behaviors_dir = private_handle.param<std::string>("behaviors_dir", "config/behaviors");
  double tick_rate = private_handle.param("tick_rate", 60.0);
  double sync_rate = private_handle.param("sync_rate", 30.0);
  files_ = std::make_unique<BehaviorFiles>(behaviors_dir, registry_);
  mirror_table_ = loadMirrorTable(private_handle);
  const double max_frame_age = private_handle.param("max_frame_age", kDefaultMaxFrameAge);
  std::shared_ptr<TfFrames> frames = makeTfFrames();
  robot_link_ = makeRosRobotLink(node_handle, max_frame_age, {}, frames);
  RobotLinkNames preview;
  preview.controller_namespace = private_handle.param<std::string>("preview_controller_namespace", "/preview/wbc");
  preview.robot_frame_prefix = private_handle.param<std::string>("preview_frame_prefix", "preview/");
  preview_link_ = makeRosRobotLink(node_handle, max_frame_age, preview, frames);
  link_ = std::make_unique<PreviewRobotLink>(*robot_link_, *preview_link_);
  preview_reset_publisher_ = node_handle.advertise<std_msgs::Empty>(preview.controller_namespace + "/reset", 2);
  log_sink_ = std::make_unique<RosconsoleLogSink>();
  BehaviorScene& scene = loadScene(node_handle, private_handle);
  robot_ = std::make_unique<RobotContext>(RobotContext{*link_, scene, mirror_table_, *log_sink_});
  tree_.setExecutorFactory(makeExecutorFactory(registry_, *robot_));
  executor_.setObserver(this);
  sync_ = std::make_unique<sync::RobotTreeSync>(tree_, robot_id_, randomId());
  editor_ = std::make_unique<TreeEditor>(tree_, *files_);
  history_ = std::make_unique<EditHistory>(tree_, *editor_);
  clock_ = std::make_unique<PeerClockSync>(private_handle, "clock", robot_id_);
  authority_ = std::make_unique<AuthorityServer>(private_handle);
  edit_log_ = std::make_unique<EditLogFile>(editLogPath(private_handle));
  if (!edit_log_->ok())
    ROS_ERROR_STREAM("cannot append to the edit log " << edit_log_->path() << "; edits go unrecorded");

  std::string behavior = private_handle.param<std::string>("behavior", "");
  if (!behavior.empty()) {
    std::string message;
    if (!loadFile(behavior, message)) ROS_ERROR_STREAM("cannot load ~behavior '" << behavior << "':\n" << message);
  }
  tree_.controls().automaticExecution = private_handle.param("auto", false) && tree_.root() != nullptr;

  snapshot_publisher_ = private_handle.advertise<behavior_msgs::TreeSnapshot>("tree_state", 5);
  refusal_publisher_ = private_handle.advertise<behavior_msgs::EditRefusal>("edit_refusals", 20);
  // Queue of 100: a burst of instant leaves in one tick (scene actions, checkpoints) loses none.
  leaf_event_publisher_ = private_handle.advertise<behavior_msgs::LeafEvent>("leaf_events", 100);
  edits_subscriber_ = private_handle.subscribe("operator_edits", 50, &BehaviorExecutorNode::onEdits, this,
                                               ros::TransportHints().tcpNoDelay());
  services_.push_back(private_handle.advertiseService("load", &BehaviorExecutorNode::onLoad, this));
  services_.push_back(private_handle.advertiseService("save", &BehaviorExecutorNode::onSave, this));
  services_.push_back(private_handle.advertiseService("list_behaviors", &BehaviorExecutorNode::onList, this));
  services_.push_back(private_handle.advertiseService("add_node", &BehaviorExecutorNode::onAdd, this));
  services_.push_back(private_handle.advertiseService("remove_node", &BehaviorExecutorNode::onRemove, this));
  services_.push_back(private_handle.advertiseService("move_node", &BehaviorExecutorNode::onMove, this));
  services_.push_back(private_handle.advertiseService("mirror_node", &BehaviorExecutorNode::onMirror, this));
  services_.push_back(private_handle.advertiseService("validate", &BehaviorExecutorNode::onValidate, this));
  services_.push_back(private_handle.advertiseService("edit_log", &BehaviorExecutorNode::onEditLog, this));
  services_.push_back(private_handle.advertiseService("undo", &BehaviorExecutorNode::onUndo, this));
  tick_timer_ = node_handle.createTimer(ros::Duration(1.0 / tick_rate), &BehaviorExecutorNode::tick, this);
  sync_timer_ = node_handle.createTimer(ros::Duration(1.0 / sync_rate), &BehaviorExecutorNode::publishTree, this);
  ROS_INFO_STREAM("behavior executor ticking at " << tick_rate << " Hz, publishing at " << sync_rate
                                                  << " Hz, behaviors root " << behaviors_dir);
}

// ~scene_plugin: a behavior_core::SceneProvider lookup name (e.g. scene_objects_plugins/RosScene);
// empty runs no perception. A plugin that fails to load leaves the executor running without a scene
// (every scene action then says why) rather than taking the robot's task down with it.
BehaviorScene& BehaviorExecutorNode::loadScene(ros::NodeHandle& node_handle, ros::NodeHandle& private_handle) {
  std::string plugin = private_handle.param<std::string>("scene_plugin", "");
  if (plugin.empty()) {
    ROS_INFO("no ~scene_plugin: this executor runs no behavior scene");
    return empty_scene_;
  }
  try {
    scene_loader_ =
        std::make_unique<pluginlib::ClassLoader<SceneProvider>>("behavior_core", "behavior_core::SceneProvider");
    scene_provider_ = scene_loader_->createUniqueInstance(plugin);
    scene_provider_->initialize("scene", node_handle);
    ROS_INFO_STREAM("behavior scene: " << plugin << " (parameters under ~scene)");
    return scene_provider_->scene();
  } catch (const std::exception& error) {
    ROS_ERROR_STREAM("~scene_plugin '" << plugin << "' failed to start: " << error.what()
                                       << "; running without a behavior scene");
    scene_provider_.reset();
    return empty_scene_;
  }
}

void BehaviorExecutorNode::onEdits(const behavior_msgs::OperatorEdits::ConstPtr& edits) {
  if (inbox_.size() >= kInboxLimit) inbox_.pop_front();
  inbox_.push_back(edits);
}

void BehaviorExecutorNode::tick(const ros::TimerEvent&) {
  double now = ros::Time::now().toSec();
  while (!inbox_.empty()) {
    const auto& edits = *inbox_.front();
    // Payload requests need no authority (anyone may watch); field writes do.
    const std::string unauthorized = edits.writes.empty() ? "" : authority_->authorizeEdit(edits.operator_id);
    for (const auto& refusal : sync_->applyEdits(edits, clock_->offset(edits.sender_id), now, unauthorized)) {
      ROS_WARN_STREAM("refused write of '" << refusal.field << "' on node " << refusal.node_id << " from operator '"
                                           << edits.operator_id << "' (replica " << std::hex << edits.sender_id
                                           << std::dec << "): " << refusal.reason);
      behavior_msgs::EditRefusal message;
      message.sender_id = edits.sender_id;
      message.sequence = edits.sequence;
      message.node_id = refusal.node_id;
      message.field = refusal.field;
      message.reason = refusal.reason;
      refusal_publisher_.publish(message);
    }
    for (auto& applied : sync_->takeAppliedWrites()) {
      if (applied.node_id != 0)
        history_->recordFieldWrite(edits.operator_id, {applied.node_id, applied.field, applied.before, applied.after},
                                   ros::WallTime::now().toSec());
      EditLogEntry entry;
      entry.operator_id = edits.operator_id;
      entry.kind = applied.node_id == 0 ? "control" : "field";
      entry.node_id = applied.node_id;
      entry.node = std::move(applied.node_name);
      entry.field = std::move(applied.field);
      entry.before = std::move(applied.before);
      entry.after = std::move(applied.after);
      logEdit(std::move(entry));
    }
    inbox_.pop_front();
  }
  if (tree_.controls().previewMode != link_->previewing()) switchPreview(now);
  if (tree_.root() != nullptr) executor_.tick(now);
  sync_->recordRobotWrites(now);
}

void BehaviorExecutorNode::switchPreview(double now) {
  const bool on = tree_.controls().previewMode;
  // What runs was commanded on the other link: it is stopped there (before the switch), and
  // nothing starts on the new one until the operator says so.
  if (tree_.root() != nullptr) executor_.haltAll(now);
  tree_.controls().automaticExecution = false;
  link_->setPreviewing(on);
  preview_reset_publisher_.publish(std_msgs::Empty());
  if (on)
    ROS_INFO_STREAM("preview on: actions command the kinematic preview on "
                    << preview_link_->commandTopicName(CommandTopic::BodyPartCommand)
                    << "; the robot holds still; automatic execution off");
  else
    ROS_INFO("preview off: actions command the robot again; automatic execution off");
}

void BehaviorExecutorNode::publishTree(const ros::TimerEvent&) {
  auto snapshot = boost::make_shared<behavior_msgs::TreeSnapshot>();
  sync_->buildSnapshot(*snapshot, ros::Time::now().toSec(), behavior_file_);
  snapshot_publisher_.publish(snapshot);
}

void BehaviorExecutorNode::structureChanged() { sync_->topologyChanged(ros::Time::now().toSec()); }

bool BehaviorExecutorNode::loadFile(const std::string& file, std::string& message) {
  LoadResult loaded = files_->loadRelative(file);
  if (!loaded.ok()) {
    message = formatProblems(loaded.problems);
    return false;  // the running tree stays as it was
  }
  executor_.haltAll(ros::Time::now().toSec());
  tree_.reset(loaded.root);
  history_->clear();
  tree_.controls().automaticExecution = false;
  behavior_file_ = loaded.root->filePath();
  structureChanged();
  message = "loaded " + behavior_file_ + " (" + std::to_string(tree_.leaves().size()) + " leaves)";
  ROS_INFO_STREAM(message);
  return true;
}

bool BehaviorExecutorNode::refusedAuthority(const std::string& operator_id, const char* edit, std::string& message) {
  std::string why = authority_->authorizeEdit(operator_id);
  if (why.empty()) return false;
  message = std::string(edit) + " refused: " + why;
  ROS_WARN_STREAM(message << " (operator '" << operator_id << "')");
  return true;
}

void BehaviorExecutorNode::logEdit(EditLogEntry entry) {
  entry.time = ros::WallTime::now().toSec();
  entry.behavior = behavior_file_;
  edit_log_->append(entry);
}

std::string BehaviorExecutorNode::nodeName(NodeId id) {
  const NodeState* node = tree_.find(id);
  return node ? node->definition().name : "";
}

bool BehaviorExecutorNode::onEditLog(behavior_msgs::GetEditLog::Request& request,
                                     behavior_msgs::GetEditLog::Response& response) {
  std::vector<std::string> problems;
  for (const auto& entry : readEditLog(edit_log_->path(), request.since, problems))
    response.lines.push_back(toJsonLine(entry));
  response.success = problems.empty() || !response.lines.empty();
  for (const auto& problem : problems) response.message += (response.message.empty() ? "" : "\n") + problem;
  return true;
}

bool BehaviorExecutorNode::onLoad(behavior_msgs::LoadBehavior::Request& request,
                                  behavior_msgs::LoadBehavior::Response& response) {
  if (refusedAuthority(request.operator_id, "load", response.message)) return true;
  response.success = loadFile(request.file, response.message);
  if (response.success) logEdit({0, request.operator_id, "load", 0, "", "", "", response.message});
  if (!response.success) ROS_WARN_STREAM("load refused: " << response.message);
  return true;
}

bool BehaviorExecutorNode::onSave(behavior_msgs::SaveBehavior::Request& request,
                                  behavior_msgs::SaveBehavior::Response& response) {
  if (refusedAuthority(request.operator_id, "save", response.message)) return true;
  if (tree_.root() == nullptr) {
    response.message = "no behavior is loaded";
    return true;
  }
  NodeState* node = request.node_id == 0 ? tree_.root() : tree_.find(request.node_id);
  if (node == nullptr) {
    response.message = "no node with id " + std::to_string(request.node_id);
    return true;
  }
  while (node->definition().filePath().empty() && node->parent() != nullptr) node = node->parent();
  auto problems = files_->save(node->definition(), &response.files_written);
  response.success = problems.empty();
  response.message = response.success ? "saved " + node->definition().filePath() + " (" +
                                            std::to_string(response.files_written.size()) + " files changed)"
                                      : formatProblems(problems);
  if (response.success)
    logEdit({0, request.operator_id, "save", node->id(), node->definition().name, "", "", response.message});
  if (!response.success) ROS_WARN_STREAM("save refused: " << response.message);
  return true;
}

bool BehaviorExecutorNode::onList(behavior_msgs::ListBehaviors::Request&,
                                  behavior_msgs::ListBehaviors::Response& response) {
  response.files = files_->listBehaviors();
  return true;
}

bool BehaviorExecutorNode::onAdd(behavior_msgs::AddNode::Request& request, behavior_msgs::AddNode::Response& response) {
  if (refusedAuthority(request.operator_id, "add_node", response.message)) return true;
  if (tree_.root() == nullptr) {
    response.message = "no behavior is loaded";
    return true;
  }
  EditResult result = editor_->add(request.parent_id, request.index, request.definition_json, request.file);
  if (result.ok) {
    structureChanged();
    logEdit({0, request.operator_id, "add", result.node_id, nodeName(result.node_id), "", "", result.message});
    history_->recordAdd(request.operator_id, result.node_id);
  } else {
    ROS_WARN_STREAM("add_node refused: " << result.message);
  }
  response.success = result.ok;
  response.message = result.message;
  response.node_id = result.node_id;
  return true;
}

bool BehaviorExecutorNode::onRemove(behavior_msgs::RemoveNode::Request& request,
                                    behavior_msgs::RemoveNode::Response& response) {
  if (refusedAuthority(request.operator_id, "remove_node", response.message)) return true;
  NodeState* node = tree_.find(request.node_id);
  if (node != nullptr && node->parent() != nullptr) executor_.haltSubtree(*node, ros::Time::now().toSec());
  const std::string name = nodeName(request.node_id);
  NodePlace was = history_->placeOf(request.node_id);
  EditResult result = node ? editor_->remove(request.node_id)
                           : EditResult::refused("no node with id " + std::to_string(request.node_id));
  if (result.ok) {
    structureChanged();
    logEdit({0, request.operator_id, "remove", request.node_id, name, "", "", result.message});
    history_->recordRemove(request.operator_id, request.node_id, std::move(was));
  } else {
    ROS_WARN_STREAM("remove_node refused: " << result.message);
  }
  response.success = result.ok;
  response.message = result.message;
  return true;
}

bool BehaviorExecutorNode::onMove(behavior_msgs::MoveNode::Request& request,
                                  behavior_msgs::MoveNode::Response& response) {
  if (refusedAuthority(request.operator_id, "move_node", response.message)) return true;
  NodePlace was = history_->placeOf(request.node_id);
  EditResult result = editor_->move(request.node_id, request.new_parent_id, request.index);
  if (result.ok) {
    structureChanged();
    logEdit({0, request.operator_id, "move", request.node_id, nodeName(request.node_id), "", "", result.message});
    history_->recordMove(request.operator_id, request.node_id, std::move(was));
  } else {
    ROS_WARN_STREAM("move_node refused: " << result.message);
  }
  response.success = result.ok;
  response.message = result.message;
  return true;
}

bool BehaviorExecutorNode::onMirror(behavior_msgs::MirrorNode::Request& request,
                                    behavior_msgs::MirrorNode::Response& response) {
  if (refusedAuthority(request.operator_id, "mirror_node", response.message)) return true;
  const std::string name = nodeName(request.node_id);
  MirrorEditResult result = editor_->mirror(request.node_id, mirror_table_);
  response.success = result.edit.ok;
  response.message = result.edit.message;
  if (!result.edit.ok) {
    ROS_WARN_STREAM("mirror_node refused: " << result.edit.message);
    return true;
  }
  const double now = ros::Time::now().toSec();
  for (const auto& [definition, field] : result.changed_fields) sync_->recordRobotFieldWrite(*definition, field, now);
  ROS_INFO_STREAM("mirror_node " << request.node_id << ": " << result.edit.message);
  logEdit({0, request.operator_id, "mirror", request.node_id, name, "", "", result.edit.message});
  history_->recordMirror(request.operator_id, request.node_id, result);
  return true;
}

bool BehaviorExecutorNode::onValidate(behavior_msgs::ValidateBehavior::Request& request,
                                      behavior_msgs::ValidateBehavior::Response& response) {
  LoadResult result =
      !request.file.empty() ? files_->loadRelative(request.file) : files_->parse(request.definition_json, "definition");
  for (const auto& problem : result.problems) response.problems.push_back(problem.format());
  response.success = result.ok();
  return true;
}

namespace {

// The leaf's latest warning or error: why it failed, for the leaf events.
std::string latestProblem(const NodeState& leaf) {
  std::string reason;
  for (const LogEntry& entry : leaf.log.entries())
    if (entry.level >= LogLevel::Warn) reason = entry.text;
  return reason;
}

}  // namespace

void BehaviorExecutorNode::publishLeafEvent(std::uint8_t event, const NodeState* leaf) {
  behavior_msgs::LeafEvent message;
  message.stamp = ros::Time::now();
  message.event = event;
  message.node_id = leaf ? leaf->id() : 0;
  message.index = leaf ? leaf->leaf.index : -1;
  if (leaf) {
    message.name = leaf->definition().name;
    message.type = leaf->definition().typeName();
    if (event == behavior_msgs::LeafEvent::FAILED || event == behavior_msgs::LeafEvent::HALTED)
      message.reason = latestProblem(*leaf);
  }
  leaf_event_publisher_.publish(message);
}

void BehaviorExecutorNode::onStart(double, const NodeState& leaf) {
  ROS_INFO_STREAM("start [" << leaf.leaf.index << "] " << leaf.definition().name);
  publishLeafEvent(behavior_msgs::LeafEvent::STARTED, &leaf);
}
void BehaviorExecutorNode::onFinish(double, const NodeState& leaf, bool succeeded) {
  if (succeeded)
    ROS_INFO_STREAM("success [" << leaf.leaf.index << "] " << leaf.definition().name);
  else
    ROS_WARN_STREAM("failure [" << leaf.leaf.index << "] " << leaf.definition().name);
  publishLeafEvent(succeeded ? behavior_msgs::LeafEvent::SUCCEEDED : behavior_msgs::LeafEvent::FAILED, &leaf);
}
void BehaviorExecutorNode::onHalted(double, const NodeState& leaf) {
  ROS_WARN_STREAM("automatic execution stopped at failed leaf [" << leaf.leaf.index << "] " << leaf.definition().name);
  publishLeafEvent(behavior_msgs::LeafEvent::HALTED, &leaf);
  EditLogEntry run{0, "", "run", leaf.id(), leaf.definition().name};
  run.outcome = "failed";
  logEdit(std::move(run));
}
void BehaviorExecutorNode::onSequenceComplete(double) {
  ROS_INFO("behavior complete");
  publishLeafEvent(behavior_msgs::LeafEvent::BEHAVIOR_COMPLETE, nullptr);
  EditLogEntry run{0, "", "run"};
  run.outcome = "succeeded";
  logEdit(std::move(run));
}

}  // namespace behavior_core
