#include "rviz_behavior_panel/refusal_listener.h"

namespace rviz_behavior_panel {

RefusalListener::RefusalListener(ros::NodeHandle& handle, const std::string& executor, std::uint64_t operator_id,
                                 Callback callback)
    : operator_id_(operator_id), callback_(std::move(callback)) {
  ros::NodeHandle executor_handle(handle, executor);
  subscriber_ = executor_handle.subscribe<behavior_msgs::EditRefusal>(
      "edit_refusals", 50, [this](const behavior_msgs::EditRefusal::ConstPtr& refusal) {
        if (refusal->sender_id != operator_id_) return;
        // Unacknowledged writes are resent, and each resend is refused again: report a reason once.
        if (refusal->sequence > last_sequence_ + 1 || refusal->reason != last_reason_) callback_(*refusal);
        last_sequence_ = refusal->sequence;
        last_reason_ = refusal->reason;
      });
}

}  // namespace rviz_behavior_panel
