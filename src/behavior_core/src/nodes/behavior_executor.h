#pragma once
// The robot-side executor node: owns the tree, ticks it on ROS time, serves structural edits and
// publishes the tree for operators. It never waits on an operator.

#include <deque>
#include <memory>
#include <string>

#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>

#include <behavior_msgs/AddNode.h>
#include <behavior_msgs/GetEditLog.h>
#include <behavior_msgs/ListBehaviors.h>
#include <behavior_msgs/LoadBehavior.h>
#include <behavior_msgs/MirrorNode.h>
#include <behavior_msgs/MoveNode.h>
#include <behavior_msgs/OperatorEdits.h>
#include <behavior_msgs/RemoveNode.h>
#include <behavior_msgs/SaveBehavior.h>
#include <behavior_msgs/UndoEdit.h>
#include <behavior_msgs/ValidateBehavior.h>

#include "behavior_core/behavior_files.h"
#include "behavior_core/behavior_scene.h"
#include "behavior_core/behavior_tree.h"
#include "behavior_core/edit_history.h"
#include "behavior_core/edit_log.h"
#include "behavior_core/mirror.h"
#include "behavior_core/plugin_node_type_registry.h"
#include "behavior_core/preview_robot_link.h"
#include "behavior_core/robot_context.h"
#include "behavior_core/robot_link.h"
#include "behavior_core/ros/peer_clock_sync.h"
#include "behavior_core/scene_provider.h"
#include "behavior_core/sync/robot_tree_sync.h"
#include "behavior_core/tree_editor.h"
#include "behavior_core/tree_executor.h"
#include "authority_server.h"

namespace behavior_core {

class BehaviorExecutorNode : public ExecutionObserver {
 public:
  BehaviorExecutorNode(ros::NodeHandle& node_handle, ros::NodeHandle& private_handle);

 private:
  void tick(const ros::TimerEvent&);
  void publishTree(const ros::TimerEvent&);
  void onEdits(const behavior_msgs::OperatorEdits::ConstPtr& edits);
  bool loadFile(const std::string& file, std::string& message);
  void structureChanged();
  // previewMode changed: halt what runs, turn automatic execution off, switch the executors' link
  // and reset the preview's ghost to the robot. Nothing moves the robot until the operator starts it.
  void switchPreview(double now);
  BehaviorScene& loadScene(ros::NodeHandle& node_handle, ros::NodeHandle& private_handle);
  // True (with the reason in message, logged) when operator_id may not make this edit now.
  bool refusedAuthority(const std::string& operator_id, const char* edit, std::string& message);
  // Appends an accepted edit or a run's end to ~edit_log_file, stamped with wall time and the behavior.
  void logEdit(EditLogEntry entry);
  std::string nodeName(NodeId id);

  bool onLoad(behavior_msgs::LoadBehavior::Request& request, behavior_msgs::LoadBehavior::Response& response);
  bool onSave(behavior_msgs::SaveBehavior::Request& request, behavior_msgs::SaveBehavior::Response& response);
  bool onList(behavior_msgs::ListBehaviors::Request& request, behavior_msgs::ListBehaviors::Response& response);
  bool onAdd(behavior_msgs::AddNode::Request& request, behavior_msgs::AddNode::Response& response);
  bool onRemove(behavior_msgs::RemoveNode::Request& request, behavior_msgs::RemoveNode::Response& response);
  bool onMove(behavior_msgs::MoveNode::Request& request, behavior_msgs::MoveNode::Response& response);
  bool onMirror(behavior_msgs::MirrorNode::Request& request, behavior_msgs::MirrorNode::Response& response);
  bool onValidate(behavior_msgs::ValidateBehavior::Request& request,
                  behavior_msgs::ValidateBehavior::Response& response);
  bool onEditLog(behavior_msgs::GetEditLog::Request& request, behavior_msgs::GetEditLog::Response& response);
  // ~undo: the asking operator's own last edit undone or redone (behavior_executor_undo.cpp).
  bool onUndo(behavior_msgs::UndoEdit::Request& request, behavior_msgs::UndoEdit::Response& response);

  // ExecutionObserver: execution events go to rosconsole and ~leaf_events.
  void onStart(double t, const NodeState& leaf) override;
  void onFinish(double t, const NodeState& leaf, bool succeeded) override;
  void onHalted(double t, const NodeState& leaf) override;
  void onSequenceComplete(double t) override;
  // One message on ~leaf_events; leaf is null for BEHAVIOR_COMPLETE.
  void publishLeafEvent(std::uint8_t event, const NodeState* leaf);

  // Declared first: the plugin libraries must outlive every definition and executor.
  PluginNodeTypeRegistry registry_;
  std::uint64_t robot_id_;
  std::unique_ptr<BehaviorFiles> files_;
  // What every executor is given (robot_context.h); declared before the tree, which holds executors.
  MirrorTable mirror_table_;
  // The robot's link and the kinematic preview's (~preview_controller_namespace); executors get
  // the one preview mode selects (preview_robot_link.h).
  std::unique_ptr<RobotLink> robot_link_, preview_link_;
  std::unique_ptr<PreviewRobotLink> link_;
  // The behavior scene: the SceneProvider plugin ~scene_plugin names, else none (EmptyScene). The
  // loader is declared before the provider, whose code lives in its library.
  EmptyScene empty_scene_;
  std::unique_ptr<pluginlib::ClassLoader<SceneProvider>> scene_loader_;
  pluginlib::UniquePtr<SceneProvider> scene_provider_;
  std::unique_ptr<NodeLogSink> log_sink_;
  std::unique_ptr<RobotContext> robot_;
  BehaviorTree tree_;
  TreeExecutor executor_{tree_};
  std::unique_ptr<sync::RobotTreeSync> sync_;
  std::unique_ptr<TreeEditor> editor_;
  std::unique_ptr<EditHistory> history_;  // each operator's undo and redo steps
  std::unique_ptr<PeerClockSync> clock_;
  std::unique_ptr<AuthorityServer> authority_;
  std::unique_ptr<EditLogFile> edit_log_;
  std::string behavior_file_;
  std::deque<behavior_msgs::OperatorEdits::ConstPtr> inbox_;

  ros::Publisher snapshot_publisher_;
  ros::Publisher refusal_publisher_;
  ros::Publisher leaf_event_publisher_;  // ~leaf_events: every start and end, as it happens
  ros::Publisher preview_reset_publisher_;
  ros::Subscriber edits_subscriber_;
  ros::Timer tick_timer_;
  ros::Timer sync_timer_;
  std::vector<ros::ServiceServer> services_;
};

}  // namespace behavior_core
