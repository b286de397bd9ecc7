#include "rviz_behavior_panel/node_inspector.h"

#include <QFormLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

#include "rviz_behavior_panel/field_editor.h"
#include "rviz_behavior_panel/node_status_text.h"

namespace rviz_behavior_panel {

using behavior_core::BehaviorTree;
using behavior_core::NodeState;

namespace {
const char* levelName(behavior_core::LogLevel level) {
  switch (level) {
    case behavior_core::LogLevel::Debug: return "debug";
    case behavior_core::LogLevel::Info: return "info";
    case behavior_core::LogLevel::Warn: return "warn";
    case behavior_core::LogLevel::Error: return "error";
  }
  return "";
}
}  // namespace

NodeInspector::NodeInspector(QWidget* parent)
    : QWidget(parent),
      header_(new QLabel(this)),
      status_(new QLabel(this)),
      fields_widget_(new QWidget(this)),
      fields_layout_(new QFormLayout(fields_widget_)),
      log_(new QPlainTextEdit(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  header_->setObjectName("inspector_header");
  header_->setTextFormat(Qt::PlainText);
  header_->setWordWrap(true);
  status_->setObjectName("inspector_status");
  status_->setTextFormat(Qt::PlainText);
  status_->setWordWrap(true);
  fields_layout_->setContentsMargins(0, 0, 0, 0);
  log_->setObjectName("inspector_log");
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(behavior_core::LogRing::kCapacity);
  log_->setPlaceholderText("recent log messages");
  log_->setMaximumHeight(90);
  layout->addWidget(header_);
  layout->addWidget(status_);
  layout->addWidget(fields_widget_);
  layout->addWidget(log_);
  header_->setText("select a node");
}

std::vector<std::string> NodeInspector::executeAfterChoices(const NodeState& node, const BehaviorTree& tree) {
  std::vector<std::string> choices{behavior_core::kExecuteAfterPrevious, behavior_core::kExecuteAfterBeginning};
  for (const NodeState* leaf : tree.leaves()) {
    if (leaf->leaf.index >= node.leaf.index) break;  // only earlier leaves can be waited for
    choices.push_back(leaf->definition().name);
  }
  return choices;
}

FieldEditor* NodeInspector::editor(const std::string& field) const {
  for (FieldEditor* editor : editors_)
    if (editor->fieldName() == field) return editor;
  return nullptr;
}

void NodeInspector::rebuild(const NodeState& node) {
  for (FieldEditor* editor : editors_) editor->deleteLater();
  editors_.clear();
  while (fields_layout_->rowCount() > 0) fields_layout_->removeRow(0);
  for (const auto& field : node.definition().fields().all()) {
    FieldEditor* editor = createFieldEditor(field->spec(), fields_widget_);
    connect(editor, &FieldEditor::committed, this,
            [this](const QString& name, const QString& value) { emit fieldEdited(node_id_, name, value); });
    QString label = QString::fromStdString(field->name());
    fields_layout_->addRow(label, editor);
    editors_.push_back(editor);
  }
}

void NodeInspector::showNode(const NodeState* node, const BehaviorTree& tree) {
  if (node == nullptr) {
    if (node_id_ != 0) {
      node_id_ = 0;
      type_.clear();
      for (FieldEditor* editor : editors_) editor->deleteLater();
      editors_.clear();
      while (fields_layout_->rowCount() > 0) fields_layout_->removeRow(0);
      header_->setText("select a node");
      status_->clear();
      log_->clear();
      log_text_.clear();
    }
    return;
  }
  const auto& definition = node->definition();
  if (node->id() != node_id_ || definition.typeName() != type_) {
    node_id_ = node->id();
    type_ = definition.typeName();
    rebuild(*node);
  }

  std::string header =
      definition.typeName() + "  (id " + std::to_string(node->id()) + ", " + behavior_core::toString(definition.role());
  if (node->isLeaf()) header += ", leaf " + std::to_string(node->leaf.index);
  header += ")";
  if (!definition.filePath().empty()) header += "\nfile: " + definition.filePath();
  header_->setText(QString::fromStdString(header));

  std::string status = statusText(*node, -1.0);
  if (node->isLeaf() && !node->leaf.canExecute && status.find("cannot") == std::string::npos)
    status += std::string(status.empty() ? "" : "; ") + "cannot execute: " + node->leaf.cannotExecuteReason;
  status_->setText(QString::fromStdString(status));

  for (FieldEditor* editor : editors_) {
    if (auto* field = definition.fields().find(editor->fieldName())) {
      nlohmann::ordered_json value;
      field->write(value);
      editor->showValue(value.dump());
      if (field->spec().kind == behavior_core::FieldKind::FrameName && frames_) editor->setSuggestions(frames_());
      if (field->spec().kind != behavior_core::FieldKind::NodeReference) continue;
      if (field->name() == "executeAfter") {
        editor->setSuggestions(executeAfterChoices(*node, tree));
      } else {
        std::vector<std::string> names;  // e.g. a goto target: any node
        for (const NodeState* other : tree.nodes()) names.push_back(other->definition().name);
        editor->setSuggestions(names);
      }
    }
  }

  std::string log_text;
  for (const auto& entry : node->log.entries())
    log_text += std::string(levelName(entry.level)) + ": " + entry.text + "\n";
  if (log_text != log_text_) {
    log_text_ = log_text;
    log_->setPlainText(QString::fromStdString(log_text));
  }
}

}  // namespace rviz_behavior_panel
