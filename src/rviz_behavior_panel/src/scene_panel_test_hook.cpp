#include "rviz_behavior_panel/scene_panel_test_hook.h"

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>

#include <nlohmann/json.hpp>

#include "rviz_behavior_panel/panel_test_hook.h"
#include "rviz_behavior_panel/scene_panel_widget.h"

namespace rviz_behavior_panel {

using nlohmann::json;

namespace {
json cells(const QTableWidget& table) {
  json rows = json::array();
  for (int row = 0; row < table.rowCount(); ++row) {
    json cells = json::array();
    for (int column = 0; column < table.columnCount(); ++column) {
      const QTableWidgetItem* item = table.item(row, column);
      cells.push_back(item ? item->text().toStdString() : "");
    }
    rows.push_back(std::move(cells));
  }
  return rows;
}
}  // namespace

std::unique_ptr<ScenePanelTestHook> ScenePanelTestHook::createIfEnabled(ScenePanelWidget& panel,
                                                                        const std::string& name) {
  if (!testHooksEnabled()) return nullptr;
  return std::make_unique<ScenePanelTestHook>(panel, name);
}

ScenePanelTestHook::ScenePanelTestHook(ScenePanelWidget& panel, const std::string& name) : panel_(panel) {
  ros::NodeHandle handle(testHookNamespace(name));
  state_ = handle.advertise<std_msgs::String>("state", 10, true);
  commands_ = handle.subscribe("command", 50, &ScenePanelTestHook::onCommand, this);
  ROS_INFO_STREAM("[scene panel] test hooks on " << handle.getNamespace());
}

void ScenePanelTestHook::onCommand(const std_msgs::String::ConstPtr& command) {
  const json in = json::parse(command->data, nullptr, false);
  json out;
  out["seq"] = in.is_object() ? in.value("seq", 0) : 0;
  std::string error;
  const std::string op = in.is_object() ? in.value("op", "") : "";
  if (op == "setup") {  // what an operator types, then the Set up button
    panel_.setupName()->setText(QString::fromStdString(in.value("name", "")));
    panel_.setupType()->setCurrentText(QString::fromStdString(in.value("type", "")));
    panel_.setupFields()->setText(QString::fromStdString(in.value("fields", "")));
    panel_.button("setup")->click();
  } else if (op == "select") {
    const QString name = QString::fromStdString(in.value("object", ""));
    int found = -1;
    for (int row = 0; row < panel_.objects()->rowCount(); ++row)
      if (panel_.objects()->item(row, 0) && panel_.objects()->item(row, 0)->text() == name) found = row;
    if (found < 0)
      error = "no row for object '" + name.toStdString() + "'";
    else
      panel_.objects()->selectRow(found);
  } else if (op == "click") {
    QPushButton* button = panel_.button(QString::fromStdString(in.value("button", "")));
    if (button)
      button->click();
    else
      error = "no button '" + in.value("button", "") + "'";
  } else if (op != "state") {
    error = "unknown op '" + op + "'";
  }
  out["error"] = error;
  out["objects"] = cells(*panel_.objects());
  out["detections"] = cells(*panel_.detections());
  out["status"] = panel_.status()->text().toStdString();
  std_msgs::String reply;
  reply.data = out.dump();
  state_.publish(reply);
}

}  // namespace rviz_behavior_panel
