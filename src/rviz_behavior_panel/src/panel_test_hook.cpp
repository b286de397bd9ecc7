#include "rviz_behavior_panel/panel_test_hook.h"

#include <cctype>
#include <cstdlib>
#include <functional>

#include <QAbstractButton>
#include <QAction>
#include <QMimeData>
#include <QTreeView>

#include <nlohmann/json.hpp>

#include <behavior_core/ros/operator_replica.h>

#include "rviz_behavior_panel/authority_bar.h"
#include "rviz_behavior_panel/behavior_panel_widget.h"
#include "rviz_behavior_panel/field_editor.h"
#include "rviz_behavior_panel/node_inspector.h"
#include "rviz_behavior_panel/subtree_json.h"
#include "rviz_behavior_panel/tree_item_model.h"

namespace rviz_behavior_panel {

using nlohmann::json;

namespace {
// Rows as the view shows them, depth-first.
json rows(const BehaviorPanelWidget& panel) {
  json out = json::array();
  const QAbstractItemModel& model = panel.model();
  std::function<void(const QModelIndex&)> visit = [&](const QModelIndex& parent) {
    for (int r = 0; r < model.rowCount(parent); ++r) {
      QModelIndex index = model.index(r, 0, parent);
      json row;
      row["id"] = model.data(index, TreeItemModel::NodeIdRole).toUInt();
      row["label"] = model.data(index).toString().toStdString();
      row["index"] = model.data(index.siblingAtColumn(TreeItemModel::IndexColumn)).toString().toStdString();
      row["type"] = model.data(index.siblingAtColumn(TreeItemModel::TypeColumn)).toString().toStdString();
      row["status"] = model.data(index.siblingAtColumn(TreeItemModel::StatusColumn)).toString().toStdString();
      out.push_back(std::move(row));
      visit(index);
    }
  };
  visit(QModelIndex());
  return out;
}
}  // namespace

bool testHooksEnabled() {
  const char* enabled = std::getenv("BEHAVIOR_PANEL_TEST_HOOKS");
  return enabled != nullptr && std::string(enabled) == "1";
}

std::string testHookNamespace(const std::string& panel_name) {
  std::string safe;
  for (char c : panel_name)
    safe += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_';
  return "/behavior_panel_test/" + (safe.empty() ? std::string("panel") : safe);
}

std::unique_ptr<PanelTestHook> PanelTestHook::createIfEnabled(BehaviorPanelWidget& panel, const std::string& name) {
  if (!testHooksEnabled()) return nullptr;
  return std::make_unique<PanelTestHook>(panel, name);
}

PanelTestHook::PanelTestHook(BehaviorPanelWidget& panel, const std::string& name) : panel_(panel) {
  ros::NodeHandle handle(testHookNamespace(name));
  state_ = handle.advertise<std_msgs::String>("state", 10, true);
  commands_ = handle.subscribe("command", 50, &PanelTestHook::onCommand, this);
  ROS_INFO_STREAM("[behavior panel] test hooks on " << handle.getNamespace());
}

void PanelTestHook::onCommand(const std_msgs::String::ConstPtr& command) {
  json in = json::parse(command->data, nullptr, false);
  json out;
  out["seq"] = in.value("seq", 0);
  std::string error;
  const std::string op = in.is_object() ? in.value("op", "") : "";
  auto* replica = panel_.replica();
  if (op == "select") {
    auto* node = replica ? replica->replica().findNode(in.value("node", "")) : nullptr;
    if (node == nullptr || !panel_.selectNode(node->id())) error = "no row for node '" + in.value("node", "") + "'";
  } else if (op == "click") {
    auto* button = panel_.findChild<QAbstractButton*>(QString::fromStdString(in.value("button", "")));
    if (button)
      button->click();
    else
      error = "no button '" + in.value("button", "") + "'";
  } else if (op == "action") {  // a panel action, as its keys fire it (undo_action: Ctrl+Z, redo_action)
    auto* action = panel_.findChild<QAction*>(QString::fromStdString(in.value("name", "")));
    if (action)
      action->trigger();
    else
      error = "no action '" + in.value("name", "") + "'";
  } else if (op == "add") {
    auto* action = panel_.findChild<QAction*>(QString::fromStdString("add:" + in.value("type", "")));
    if (action)
      action->trigger();
    else
      error = "no add action for type '" + in.value("type", "") + "'";
  } else if (op == "edit") {
    FieldEditor* editor = panel_.inspector()->editor(in.value("field", ""));
    if (editor)
      editor->enter(in.value("value", ""));
    else
      error = "the inspector shows no field '" + in.value("field", "") + "'";
  } else if (op == "double_click") {
    auto* node = replica ? replica->replica().findNode(in.value("node", "")) : nullptr;
    if (node)
      emit panel_.view()->doubleClicked(panel_.model().indexOfNode(node->id()));
    else
      error = "no node '" + in.value("node", "") + "'";
  } else if (op == "drop") {
    // What the view does when a row is dragged onto another: the model's own drop path.
    auto* moved = replica ? replica->replica().findNode(in.value("node", "")) : nullptr;
    auto* onto = replica ? replica->replica().findNode(in.value("onto", "")) : nullptr;
    if (moved && onto) {
      TreeItemModel& model = panel_.model();
      std::unique_ptr<QMimeData> data(model.mimeData({model.indexOfNode(moved->id())}));
      model.dropMimeData(data.get(), Qt::MoveAction, in.value("row", -1), 0, model.indexOfNode(onto->id()));
    } else {
      error = "no node '" + in.value("node", "") + "' or '" + in.value("onto", "") + "'";
    }
  } else if (op == "load") {
    panel_.load(QString::fromStdString(in.value("file", "")));
  } else if (op == "take_over") {
    panel_.takeOverAuthority(QString::fromStdString(in.value("reason", "")));
  } else if (op == "insert_file") {
    panel_.insertFile(QString::fromStdString(in.value("file", "")));
  } else if (op != "state") {
    error = "unknown op '" + op + "'";
  }
  out["error"] = error;
  out["message"] = panel_.message().toStdString();
  out["refused"] = panel_.lastMessageWasRefusal();
  out["selected"] = panel_.selectedNode();
  out["synchronized"] = replica && replica->replica().synchronized();
  if (replica) {
    out["automatic"] = replica->replica().tree().controls().automaticExecution;
    out["operator_id"] = replica->id();
    out["authority_holder"] = replica->authorityState().holder;
    out["holds_authority"] = replica->holdsAuthority();
    out["authority_text"] = panel_.authority()->text().toStdString();
    // The panel's whole replica, so a test can compare what two panels and the robot hold.
    const auto& tree = replica->replica().tree();
    out["tree_json"] = tree.rootDefinition() ? subtreeJson(*tree.rootDefinition()) : "";
  }
  out["rows"] = rows(panel_);
  std_msgs::String reply;
  reply.data = out.dump();
  state_.publish(reply);
}

}  // namespace rviz_behavior_panel
