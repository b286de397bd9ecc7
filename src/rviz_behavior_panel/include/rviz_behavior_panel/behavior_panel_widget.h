#pragma once
// The operator's panel over one OperatorReplica: the tree view, the execution and structure
// toolbars, the node inspector and a message line that shows what the robot said (applied, or the
// reason it refused). It is a plain QWidget, so rviz wraps it as a panel and the benchmark runs it
// alone. All ROS traffic goes through the replica; ROS callbacks run wherever the global queue is
// spun (rviz spins it on the UI thread).

#include <memory>
#include <set>
#include <string>
#include <vector>

#include <QWidget>

#include <behavior_core/behavior_tree.h>  // node_state.h alone leaves NodeExecutor incomplete

class QLabel;
class QTreeView;

namespace behavior_core {
class OperatorReplica;
class PluginNodeTypeRegistry;
}  // namespace behavior_core

namespace rviz_behavior_panel {

class AuthorityBar;
class ExecutionToolbar;
class NodeInspector;
class StructureToolbar;
class UndoRedoBar;
class TreeItemModel;
class UnsavedChanges;
class RefusalListener;
class ScenePublisher;
struct SceneOptions;

class BehaviorPanelWidget : public QWidget {
  Q_OBJECT
 public:
  explicit BehaviorPanelWidget(QWidget* parent = nullptr);
  ~BehaviorPanelWidget() override;

  // Follows the executor node with that name (e.g. "/behavior_executor"), replacing any replica.
  void connectTo(const std::string& executor);
  // Where the 3D scene goes (marker and gizmo topics, tf); used by the next connectTo.
  void setSceneOptions(const SceneOptions& options);
  ScenePublisher* scene() const { return scene_.get(); }
  const std::string& executor() const { return executor_; }

  behavior_core::OperatorReplica* replica() const { return replica_.get(); }
  TreeItemModel& model() const { return *model_; }
  QTreeView* view() const { return view_; }
  NodeInspector* inspector() const { return inspector_; }
  AuthorityBar* authority() const { return authority_; }
  UndoRedoBar* undoRedo() const { return undo_; }
  // The last message shown: what the robot applied, or why it refused.
  QString message() const;
  bool lastMessageWasRefusal() const { return last_refused_; }
  // Seconds the last sync update took on this thread (model, marks, inspector), for the benchmark.
  double lastUpdateSeconds() const { return last_update_s_; }
  // The part of it the 3D scene took (markers and gizmo).
  double lastSceneSeconds() const { return last_scene_s_; }
  bool selectNode(behavior_core::NodeId id);
  // A replay (replay_panel_widget.h): no editing controls; what gets through the player refuses.
  void setReadOnly(bool read_only);
  behavior_core::NodeId selectedNode() const { return selected_; }

 public slots:
  void setAutomaticExecution(bool on);
  void step();
  void stopAll();
  void resetFailures();
  void setConcurrency(bool on);
  void setPreview(bool on);
  void makeSelectedNext();
  void makeNext(behavior_core::NodeId leaf);
  void save();
  void load(const QString& file);
  void addNode(const QString& type);
  void insertFile(const QString& file);
  void deleteSelected();
  void moveSelected(int direction);
  void moveNode(uint node_id, uint new_parent_id, int index);
  void copySelected();
  void paste();
  void mirrorSelected();
  void writeField(uint node_id, const QString& field, const QString& value_json);
  void takeOverAuthority(const QString& reason);
  void releaseAuthority();

 signals:
  // After each merged snapshot was shown.
  void updated();

 protected:
  bool event(QEvent* event) override;
  void keyPressEvent(class QKeyEvent* event) override;

 private:
  void onSnapshot();
  bool reachable();
  void showContextMenu(const QPoint& position);
  void onRefusal(const std::string& field, const std::string& reason);
  void report(const std::string& text, bool refused);
  void writeRoot(int field, const std::string& value_json, const std::string& what);
  bool insertAt(behavior_core::NodeId& parent, int& index) const;
  void afterStructureEdit(bool ok, const std::string& message, behavior_core::NodeId select = 0);
  void refreshFileMenus();
  void showAuthority();

  std::unique_ptr<behavior_core::PluginNodeTypeRegistry> registry_;
  std::unique_ptr<behavior_core::OperatorReplica> replica_;
  std::unique_ptr<RefusalListener> refusals_;
  std::unique_ptr<UnsavedChanges> unsaved_;
  std::unique_ptr<SceneOptions> scene_options_;
  std::unique_ptr<ScenePublisher> scene_;
  std::string executor_;
  TreeItemModel* model_;
  QTreeView* view_;
  NodeInspector* inspector_;
  ExecutionToolbar* execution_;
  AuthorityBar* authority_;
  StructureToolbar* structure_;
  UndoRedoBar* undo_;
  QLabel* message_;
  QLabel* summary_;
  behavior_core::NodeId selected_ = 0;
  std::set<behavior_core::NodeId> collapsed_;
  std::string clipboard_json_;
  std::string clipboard_file_;
  std::string pending_what_;
  bool refreshing_ = false;
  bool awaiting_ack_ = false;
  bool last_refused_ = false;
  bool joined_ = false;
  double last_update_s_ = 0.0;
  double last_scene_s_ = 0.0;
  double last_snapshot_s_ = -1e9;
};

}  // namespace rviz_behavior_panel
