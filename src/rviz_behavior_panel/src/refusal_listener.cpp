#include "rviz_behavior_panel/refusal_listener.h"

namespace rviz_behavior_panel {

RefusalListener::RefusalListener(ros::NodeHandle& handle, const std::string& executor, std::uint64_t operator_id,
                                 Callback callback)
    : operator_id_(operator_id), callback_(std::move(callback)) {
  ros::NodeHandle executor_handle(handle, executor);
  subscriber_ = executor_handle.subscribe<behavior_msgs::EditRefusal>(
      "edit_refusals", 50, [this](const behavior_msgs::EditRefusal::ConstPtr& refusal) { onRefusal(*refusal); });
}

void RefusalListener::sent(std::uint32_t node_id, const std::string& field, std::uint64_t sequence) {
  first_send_[{node_id, field}] = sequence;
}

void RefusalListener::onRefusal(const behavior_msgs::EditRefusal& refusal) {
  if (refusal.sender_id != operator_id_) return;
  auto first = first_send_.find({refusal.node_id, refusal.field});
  if (first != first_send_.end() && refusal.sequence != first->second) return;  // a resend: see the header
  callback_(refusal);
}

}  // namespace rviz_behavior_panel
