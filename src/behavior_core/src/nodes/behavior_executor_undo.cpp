// ~undo (behavior_msgs/UndoEdit): the asking operator's own last edit undone or redone through the
// edit history, as a new edit by that operator: it needs the authority lease, field values go to
// the sync as the robot's new write (replicas adopt it, it wins over what is there now), structure
// goes through the tree editor, and the edit log records it as kind undo or redo.
#include "behavior_executor.h"

namespace behavior_core {

bool BehaviorExecutorNode::onUndo(behavior_msgs::UndoEdit::Request& request,
                                  behavior_msgs::UndoEdit::Response& response) {
  const char* verb = request.redo ? "redo" : "undo";
  if (refusedAuthority(request.operator_id, verb, response.message)) return true;
  const double now = ros::Time::now().toSec();
  UndoHooks hooks;
  hooks.removing = [this, now](NodeState& node) { executor_.haltSubtree(node, now); };
  hooks.field_written = [this, now](const NodeDefinition& definition, std::size_t index) {
    sync_->recordRobotFieldWrite(definition, index, now);
  };
  UndoOutcome outcome =
      request.redo ? history_->redo(request.operator_id, hooks) : history_->undo(request.operator_id, hooks);
  response.success = outcome.ok;
  response.message = outcome.message;
  response.kind = outcome.kind;
  response.node_id = outcome.node_id;
  response.node = outcome.node;
  response.field = outcome.field;
  if (!outcome.ok) {
    ROS_WARN_STREAM(verb << " refused (operator '" << request.operator_id << "'): " << outcome.message);
    return true;
  }
  if (outcome.structure_changed) structureChanged();
  ROS_INFO_STREAM(verb << " (operator '" << request.operator_id << "'): " << outcome.message);
  EditLogEntry entry{0,
                     request.operator_id,
                     verb,
                     outcome.node_id,
                     outcome.node,
                     outcome.field,
                     outcome.before,
                     outcome.field.empty() ? outcome.message : outcome.after};
  entry.undoes = outcome.kind;
  logEdit(std::move(entry));
  return true;
}

}  // namespace behavior_core
