#pragma once
// One editor widget per declared field, chosen from the field's FieldSpec (kind, unit, range,
// choices), so a node type that declares its fields gets editors without any panel code.
// Values travel as JSON text, the form OperatorReplica::setField takes.

#include <memory>
#include <string>
#include <vector>

#include <QWidget>

#include <behavior_core/field.h>

namespace rviz_behavior_panel {

class FieldEditor : public QWidget {
  Q_OBJECT
 public:
  FieldEditor(const behavior_core::FieldSpec& spec, QWidget* parent);

  const std::string& fieldName() const { return name_; }
  // Shows a value from the replica. Ignored while the operator is typing in this editor, so a
  // snapshot never overwrites half-entered text.
  void showValue(const std::string& value_json);
  // The value the editor holds, as JSON.
  virtual std::string valueJson() const = 0;
  // Takes a value as if the operator had entered it and commits it (testing hooks use this).
  void enter(const std::string& value_json);
  // Choices that depend on the tree (leaf names for executeAfter, frames); the default ignores them.
  virtual void setSuggestions(const std::vector<std::string>& suggestions) {}

 signals:
  // The operator finished an edit: value_json differs from the last value shown.
  void committed(QString field, QString value_json);

 protected:
  virtual void setValue(const std::string& value_json) = 0;
  // Subclasses call this when their widget finished an edit.
  void commit();

 private:
  std::string name_;
  std::string shown_;
};

// The editor for one field; never null (an unknown kind gets a JSON text editor).
FieldEditor* createFieldEditor(const behavior_core::FieldSpec& spec, QWidget* parent);

}  // namespace rviz_behavior_panel
