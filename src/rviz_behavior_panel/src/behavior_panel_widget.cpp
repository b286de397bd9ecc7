#include "rviz_behavior_panel/behavior_panel_widget.h"

#include <chrono>

#include <QApplication>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QMenu>
#include <QScrollArea>
#include <QSplitter>
#include <QTreeView>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>

#include "rviz_behavior_panel/authority_bar.h"
#include "rviz_behavior_panel/execution_toolbar.h"
#include "rviz_behavior_panel/node_inspector.h"
#include "rviz_behavior_panel/refusal_listener.h"
#include "rviz_behavior_panel/scene_publisher.h"
#include "rviz_behavior_panel/structure_toolbar.h"
#include "rviz_behavior_panel/tree_item_model.h"
#include "rviz_behavior_panel/undo_redo_bar.h"
#include "rviz_behavior_panel/unsaved_changes.h"

namespace rviz_behavior_panel {

using behavior_core::NodeId;
using behavior_core::NodeState;
using behavior_core::sync::RootField;

namespace {
double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

BehaviorPanelWidget::BehaviorPanelWidget(QWidget* parent)
    : QWidget(parent),
      registry_(std::make_unique<behavior_core::PluginNodeTypeRegistry>()),
      unsaved_(std::make_unique<UnsavedChanges>()),
      scene_options_(std::make_unique<SceneOptions>()),
      model_(new TreeItemModel(this)),
      view_(new QTreeView(this)),
      inspector_(new NodeInspector(this)),
      execution_(new ExecutionToolbar(this)),
      authority_(new AuthorityBar(this)),
      structure_(new StructureToolbar(this)),
      undo_(new UndoRedoBar(this, this)),
      message_(new QLabel(this)),
      summary_(new QLabel(this)) {
  view_->setObjectName("tree_view");
  view_->setModel(model_);
  view_->setUniformRowHeights(true);  // keeps layout cost flat for big trees
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->setDragDropMode(QAbstractItemView::DragDrop);
  view_->setDefaultDropAction(Qt::MoveAction);
  view_->setDropIndicatorShown(true);
  view_->header()->setStretchLastSection(true);
  view_->header()->setSectionResizeMode(TreeItemModel::NameColumn, QHeaderView::Interactive);
  view_->setColumnWidth(TreeItemModel::NameColumn, 230);
  view_->setColumnWidth(TreeItemModel::IndexColumn, 32);
  view_->setColumnWidth(TreeItemModel::TypeColumn, 80);

  auto* scroll = new QScrollArea(this);
  scroll->setWidget(inspector_);
  scroll->setWidgetResizable(true);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(view_);
  splitter->addWidget(scroll);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);

  summary_->setObjectName("summary");
  summary_->setTextFormat(Qt::PlainText);
  message_->setObjectName("message");
  message_->setTextFormat(Qt::PlainText);
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(authority_);
  layout->addWidget(execution_);
  auto* edit_row = new QHBoxLayout;
  edit_row->addWidget(structure_, 1);
  edit_row->addWidget(undo_);
  layout->addLayout(edit_row);
  layout->addWidget(summary_);
  layout->addWidget(splitter, 1);
  layout->addWidget(message_);

  structure_->setNodeTypes(registry_->typeNames());
  for (const auto& error : registry_->loadErrors()) ROS_WARN_STREAM("[behavior panel] " << error);

  connect(execution_, &ExecutionToolbar::automaticExecutionToggled, this, &BehaviorPanelWidget::setAutomaticExecution);
  connect(execution_, &ExecutionToolbar::stepRequested, this, &BehaviorPanelWidget::step);
  connect(execution_, &ExecutionToolbar::stopRequested, this, &BehaviorPanelWidget::stopAll);
  connect(execution_, &ExecutionToolbar::resetFailuresRequested, this, &BehaviorPanelWidget::resetFailures);
  connect(execution_, &ExecutionToolbar::concurrencyToggled, this, &BehaviorPanelWidget::setConcurrency);
  connect(execution_, &ExecutionToolbar::previewToggled, this, &BehaviorPanelWidget::setPreview);
  connect(execution_, &ExecutionToolbar::makeNextRequested, this, &BehaviorPanelWidget::makeSelectedNext);
  connect(execution_, &ExecutionToolbar::saveRequested, this, &BehaviorPanelWidget::save);
  connect(execution_, &ExecutionToolbar::loadRequested, this, &BehaviorPanelWidget::load);
  connect(execution_, &ExecutionToolbar::loadMenuAboutToShow, this, &BehaviorPanelWidget::refreshFileMenus);
  connect(structure_, &StructureToolbar::insertFileMenuAboutToShow, this, &BehaviorPanelWidget::refreshFileMenus);
  connect(structure_, &StructureToolbar::addRequested, this, &BehaviorPanelWidget::addNode);
  connect(structure_, &StructureToolbar::insertFileRequested, this, &BehaviorPanelWidget::insertFile);
  connect(structure_, &StructureToolbar::deleteRequested, this, &BehaviorPanelWidget::deleteSelected);
  connect(structure_, &StructureToolbar::moveRequested, this, &BehaviorPanelWidget::moveSelected);
  connect(structure_, &StructureToolbar::copyRequested, this, &BehaviorPanelWidget::copySelected);
  connect(structure_, &StructureToolbar::pasteRequested, this, &BehaviorPanelWidget::paste);
  connect(structure_, &StructureToolbar::mirrorRequested, this, &BehaviorPanelWidget::mirrorSelected);
  connect(inspector_, &NodeInspector::fieldEdited, this, &BehaviorPanelWidget::writeField);
  connect(authority_, &AuthorityBar::takeOverRequested, this, &BehaviorPanelWidget::takeOverAuthority);
  connect(authority_, &AuthorityBar::releaseRequested, this, &BehaviorPanelWidget::releaseAuthority);
  connect(model_, &TreeItemModel::moveRequested, this, &BehaviorPanelWidget::moveNode);

  connect(view_->selectionModel(), &QItemSelectionModel::currentChanged, this, [this](const QModelIndex& current) {
    if (refreshing_) return;  // a model reset clears the selection; the id is restored afterwards
    selected_ = model_->nodeIdAt(current);
    if (!replica_) return;
    inspector_->showNode(replica_->replica().tree().find(selected_), replica_->replica().tree());
    if (scene_) scene_->update(replica_->replica().tree(), selected_);
  });
  view_->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(view_, &QTreeView::customContextMenuRequested, this, &BehaviorPanelWidget::showContextMenu);
  connect(view_, &QTreeView::doubleClicked, this,
          [this](const QModelIndex& index) { makeNext(model_->nodeIdAt(index)); });
  connect(view_, &QTreeView::collapsed, this, [this](const QModelIndex& index) {
    if (!refreshing_) collapsed_.insert(model_->nodeIdAt(index));
  });
  connect(view_, &QTreeView::expanded, this, [this](const QModelIndex& index) {
    if (!refreshing_) collapsed_.erase(model_->nodeIdAt(index));
  });
  undo_->setReplica(nullptr, {}, [this](const std::string& text, bool refused) { report(text, refused); });
  summary_->setText("not connected");
}

BehaviorPanelWidget::~BehaviorPanelWidget() = default;

void BehaviorPanelWidget::setSceneOptions(const SceneOptions& options) { *scene_options_ = options; }

void BehaviorPanelWidget::connectTo(const std::string& executor) {
  scene_.reset();
  refusals_.reset();
  replica_.reset();
  executor_ = executor;
  joined_ = false;
  ros::NodeHandle handle;
  replica_ = std::make_unique<behavior_core::OperatorReplica>(handle, executor, *registry_);
  // The gizmo's writes are the inspector's writes: same path, same report.
  scene_ = std::make_unique<ScenePublisher>(
      handle, *scene_options_, [this](NodeId id, const std::string& field, const std::string& value) {
        writeField(id, QString::fromStdString(field), QString::fromStdString(value));
      });
  replica_->setSnapshotCallback([this] { onSnapshot(); });
  replica_->setAuthorityCallback([this] { showAuthority(); });
  undo_->setReplica(
      replica_.get(), [this] { return reachable(); },
      [this](const std::string& text, bool refused) { report(text, refused); });
  refusals_ = std::make_unique<RefusalListener>(
      handle, executor, replica_->id(), [this](const behavior_msgs::EditRefusal& refusal) {
        std::string what = refusal.node_id == 0 ? "root field '" + refusal.field + "'" : "'" + refusal.field + "'";
        report("refused " + what + ": " + refusal.reason, true);
      });
  summary_->setText(QString::fromStdString("waiting for " + executor + "/tree_state"));
}

QString BehaviorPanelWidget::message() const { return message_->text(); }

void BehaviorPanelWidget::showAuthority() {
  const auto& state = replica_->authorityState();
  authority_->showState(state.holder, replica_->operatorId(), state.expires_in, state.last_event);
}

void BehaviorPanelWidget::takeOverAuthority(const QString& reason) {
  if (!reachable()) return;
  std::string message;
  bool ok = replica_->takeOverAuthority(reason.toStdString(), message);
  report(message, !ok);
}

void BehaviorPanelWidget::releaseAuthority() {
  if (!reachable()) return;
  std::string message;
  bool ok = replica_->releaseAuthority(message);
  report(message, !ok);
}

void BehaviorPanelWidget::report(const std::string& text, bool refused) {
  last_refused_ = refused;
  message_->setText(QString::fromStdString(text));
  message_->setStyleSheet(refused ? "QLabel { color: #b00000; font-weight: bold; }" : "QLabel { color: #205020; }");
  if (refused)
    ROS_WARN_STREAM("[behavior panel] " << text);
  else
    ROS_INFO_STREAM("[behavior panel] " << text);
}

bool BehaviorPanelWidget::reachable() {
  if (!replica_) {
    report("not connected to an executor", true);
    return false;
  }
  // Service calls block this thread while they wait for the executor; without recent snapshots
  // it is gone or unreachable, so say so at once instead of freezing rviz.
  if (steadySeconds() - last_snapshot_s_ > 1.0) {
    const double silent = steadySeconds() - last_snapshot_s_;
    report("the executor " + executor_ + " is not reachable (" +
               (silent > 1e8 ? std::string("no snapshot yet")
                             : "no snapshot for " + std::to_string(static_cast<int>(silent)) + " s") +
               ")",
           true);
    return false;
  }
  return true;
}

void BehaviorPanelWidget::onSnapshot() {
  last_snapshot_s_ = steadySeconds();
  auto& replica = replica_->replica();
  if (!replica.synchronized()) return;  // a half-received tree is not shown; the last whole one stays
  const double start = steadySeconds();
  auto& tree = replica.tree();
  if (!joined_) {
    unsaved_->markSaved(tree);
    joined_ = true;
  }
  const auto& dirty = unsaved_->update(tree);

  refreshing_ = true;
  if (model_->refresh(tree, start, dirty)) {
    view_->expandAll();
    for (NodeId id : collapsed_) view_->collapse(model_->indexOfNode(id));
    if (tree.find(selected_))
      view_->setCurrentIndex(model_->indexOfNode(selected_));
    else
      selected_ = 0;
  }
  refreshing_ = false;

  execution_->showControls(tree.controls());
  execution_->setUnsaved(unsaved_->any());
  inspector_->showNode(tree.find(selected_), tree);
  const double scene_start = steadySeconds();
  scene_->update(tree, selected_);
  last_scene_s_ = steadySeconds() - scene_start;

  const auto& controls = tree.controls();
  int executing = 0, failed = 0;
  for (const NodeState* leaf : tree.leaves()) {
    executing += leaf->leaf.isExecuting;
    failed += leaf->leaf.hasFailed;
  }
  std::string summary = (replica.behaviorFile().empty() ? std::string("(no file)") : replica.behaviorFile()) +
                        "  |  next " + std::to_string(controls.nextExecutionIndex) + "/" +
                        std::to_string(tree.leaves().size()) + "  |  auto " +
                        (controls.automaticExecution ? "on" : "off") + "  |  " + std::to_string(executing) +
                        " executing" + (failed ? ", " + std::to_string(failed) + " failed" : "");
  QString text = QString::fromStdString(summary);
  if (summary_->text() != text) summary_->setText(text);

  if (awaiting_ack_ && replica_->replica().pendingWrites() == 0) {
    awaiting_ack_ = false;
    if (!last_refused_) report("applied by the robot: " + pending_what_, false);
  }
  last_update_s_ = steadySeconds() - start;
  emit updated();
}

bool BehaviorPanelWidget::selectNode(NodeId id) {
  QModelIndex index = model_->indexOfNode(id);
  if (!index.isValid()) return false;
  view_->setCurrentIndex(index);
  view_->scrollTo(index);
  return selected_ == id;
}

void BehaviorPanelWidget::writeRoot(int field, const std::string& value_json, const std::string& what) {
  if (!replica_) return report("not connected to an executor", true);
  std::string error = replica_->setRootField(static_cast<RootField>(field), value_json);
  if (!error.empty()) return report("refused " + what + ": " + error, true);
  // setRootField sent it at once: the last sequence is its first send.
  refusals_->sent(0, behavior_core::sync::rootFieldName(static_cast<RootField>(field)),
                  replica_->replica().lastSentSequence());
  awaiting_ack_ = true;
  pending_what_ = what;
  report("sent " + what + ", waiting for the robot", false);
}

void BehaviorPanelWidget::writeField(uint node_id, const QString& field, const QString& value_json) {
  if (!replica_) return report("not connected to an executor", true);
  std::string what = field.toStdString() + " = " + value_json.toStdString();
  std::string error = replica_->setField(node_id, field.toStdString(), value_json.toStdString());
  if (!error.empty()) return report("refused " + what + ": " + error, true);
  refusals_->sent(node_id, field.toStdString(), replica_->replica().lastSentSequence());
  awaiting_ack_ = true;
  pending_what_ = what;
  report("sent " + what + ", waiting for the robot", false);
}

void BehaviorPanelWidget::setAutomaticExecution(bool on) {
  writeRoot(static_cast<int>(RootField::AutomaticExecution), on ? "true" : "false",
            std::string("automatic execution ") + (on ? "on" : "off"));
}
void BehaviorPanelWidget::step() { writeRoot(static_cast<int>(RootField::ManualStepRequested), "true", "single step"); }
// The root fields have no abort: stopping means no further leaf starts; executing motions finish.
void BehaviorPanelWidget::stopAll() { writeRoot(static_cast<int>(RootField::AutomaticExecution), "false", "stop"); }
void BehaviorPanelWidget::resetFailures() {
  writeRoot(static_cast<int>(RootField::ResetFailures), "true", "reset failures");
}
void BehaviorPanelWidget::setConcurrency(bool on) {
  writeRoot(static_cast<int>(RootField::ConcurrencyEnabled), on ? "true" : "false",
            std::string("concurrency ") + (on ? "on" : "off"));
}
void BehaviorPanelWidget::setPreview(bool on) {
  writeRoot(static_cast<int>(RootField::PreviewMode), on ? "true" : "false",
            std::string("preview ") + (on ? "on" : "off"));
}
void BehaviorPanelWidget::makeSelectedNext() { makeNext(selected_); }

void BehaviorPanelWidget::makeNext(NodeId id) {
  if (!replica_) return report("not connected to an executor", true);
  const NodeState* node = replica_->replica().tree().find(id);
  if (node == nullptr) return report("select a leaf to make it next", true);
  if (!node->isLeaf()) return report("'" + node->definition().name + "' is not a leaf; only leaves execute", true);
  writeRoot(static_cast<int>(RootField::NextExecutionIndex), std::to_string(node->leaf.index),
            "next leaf " + std::to_string(node->leaf.index) + " '" + node->definition().name + "'");
}

void BehaviorPanelWidget::save() {
  if (!reachable()) return;
  std::string message;
  bool ok = replica_->save(0, message);
  if (ok) {
    unsaved_->markSaved(replica_->replica().tree());
    execution_->setUnsaved(false);
    model_->refresh(replica_->replica().tree(), steadySeconds());
  }
  report(ok ? message : "save refused: " + message, !ok);
}

void BehaviorPanelWidget::load(const QString& file) {
  if (!reachable()) return;
  std::string message;
  bool ok = replica_->load(file.toStdString(), message);
  if (ok) {
    joined_ = false;  // the next snapshot is the freshly loaded file: nothing unsaved
    selected_ = 0;
    collapsed_.clear();
  }
  report(ok ? message : "load refused: " + message, !ok);
}

void BehaviorPanelWidget::refreshFileMenus() {
  if (!reachable()) return;
  std::vector<std::string> files;
  std::string message;
  if (!replica_->listBehaviors(files, message)) return report(message, true);
  execution_->setBehaviorFiles(files);
  structure_->setBehaviorFiles(files);
}

// Structural edits (insertAt .. mirrorSelected) are in behavior_panel_structure_edits.cpp.

// The row's actions where the operator points; the same slots as the toolbars.
void BehaviorPanelWidget::showContextMenu(const QPoint& position) {
  if (!replica_) return;
  QModelIndex index = view_->indexAt(position);
  if (index.isValid()) view_->setCurrentIndex(index);
  const NodeState* node = replica_->replica().tree().find(selected_);
  QMenu menu(this);
  if (node && node->isLeaf()) menu.addAction("Make next", this, &BehaviorPanelWidget::makeSelectedNext);
  QMenu* add = menu.addMenu("Add");
  for (const auto& type : registry_->typeNames()) {
    QString name = QString::fromStdString(type);
    add->addAction(name, this, [this, name] { addNode(name); });
  }
  if (node) {
    menu.addAction("Copy", this, &BehaviorPanelWidget::copySelected);
    menu.addAction("Mirror", this, &BehaviorPanelWidget::mirrorSelected);
    menu.addAction("Delete", this, &BehaviorPanelWidget::deleteSelected);
  }
  if (!clipboard_json_.empty() || !clipboard_file_.empty()) menu.addAction("Paste", this, &BehaviorPanelWidget::paste);
  menu.addSeparator();
  menu.addAction("Save", this, &BehaviorPanelWidget::save);
  menu.exec(view_->viewport()->mapToGlobal(position));
}

bool BehaviorPanelWidget::event(QEvent* event) {
  // rviz binds Ctrl+S to saving its config; inside this panel Ctrl+S saves the behavior.
  if (event->type() == QEvent::ShortcutOverride) {
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->matches(QKeySequence::Save)) {
      event->accept();
      return true;
    }
  }
  return QWidget::event(event);
}

void BehaviorPanelWidget::keyPressEvent(QKeyEvent* event) {
  if (event->matches(QKeySequence::Save)) {
    save();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace rviz_behavior_panel
