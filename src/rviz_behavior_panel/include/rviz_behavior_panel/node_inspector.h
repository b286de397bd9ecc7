#pragma once
// The selected node: its type, id, file and live status, one generated editor per declared field,
// its cannot-execute reason and its recent log. Editors are rebuilt only when the selection or
// the node's type changes; otherwise fresh values are shown in place, so typing is never disturbed.

#include <functional>
#include <string>
#include <vector>

#include <QWidget>

#include <behavior_core/behavior_tree.h>

class QFormLayout;
class QLabel;
class QPlainTextEdit;

namespace rviz_behavior_panel {

class FieldEditor;

class NodeInspector : public QWidget {
  Q_OBJECT
 public:
  explicit NodeInspector(QWidget* parent = nullptr);

  // node may be null (nothing selected).
  void showNode(const behavior_core::NodeState* node, const behavior_core::BehaviorTree& tree);
  behavior_core::NodeId nodeId() const { return node_id_; }
  // Frame names offered by FrameName editors (rviz passes its tf buffer's frames).
  void setFrameSource(std::function<std::vector<std::string>()> frames) { frames_ = std::move(frames); }
  // The editor of one field of the shown node, or null.
  FieldEditor* editor(const std::string& field) const;

 signals:
  void fieldEdited(uint node_id, QString field, QString value_json);

 private:
  void rebuild(const behavior_core::NodeState& node);
  static std::vector<std::string> executeAfterChoices(const behavior_core::NodeState& node,
                                                      const behavior_core::BehaviorTree& tree);

  behavior_core::NodeId node_id_ = 0;
  std::string type_;
  QLabel* header_;
  QLabel* status_;
  QWidget* fields_widget_;
  QFormLayout* fields_layout_;
  QPlainTextEdit* log_;
  std::vector<FieldEditor*> editors_;
  std::string log_text_;
  std::function<std::vector<std::string>()> frames_;
};

}  // namespace rviz_behavior_panel
