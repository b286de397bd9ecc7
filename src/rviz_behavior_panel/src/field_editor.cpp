#include "rviz_behavior_panel/field_editor.h"

#include <QApplication>

namespace rviz_behavior_panel {

FieldEditor::FieldEditor(const behavior_core::FieldSpec& spec, QWidget* parent) : QWidget(parent), name_(spec.name) {
  setObjectName(QString::fromStdString("field:" + spec.name));
  if (!spec.description.empty()) setToolTip(QString::fromStdString(spec.description));
}

void FieldEditor::showValue(const std::string& value_json) {
  if (value_json == shown_) return;
  QWidget* focus = QApplication::focusWidget();
  if (focus && (focus == this || isAncestorOf(focus))) return;  // the operator is typing here
  shown_ = value_json;
  const bool blocked = blockSignals(true);
  setValue(value_json);
  blockSignals(blocked);
}

void FieldEditor::enter(const std::string& value_json) {
  setValue(value_json);
  commit();
}

void FieldEditor::commit() {
  std::string value = valueJson();
  if (value == shown_) return;
  shown_ = value;
  emit committed(QString::fromStdString(name_), QString::fromStdString(value));
}

}  // namespace rviz_behavior_panel
