#include "rviz_behavior_panel/replay_panel_widget.h"

#include <chrono>

#include <QVBoxLayout>

#include <behavior_msgs/ReplayControl.h>

#include "rviz_behavior_panel/behavior_panel_widget.h"
#include "rviz_behavior_panel/replay_timeline_widget.h"

namespace rviz_behavior_panel {

ReplayPanelWidget::ReplayPanelWidget(QWidget* parent)
    : QWidget(parent), timeline_(new ReplayTimelineWidget(this)), tree_(new BehaviorPanelWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(timeline_);
  layout->addWidget(tree_, 1);
  tree_->setReadOnly(true);
  timeline_->setSender([this](std::uint8_t action, double time) { send(action, time); });
  connect(&reply_timer_, &QTimer::timeout, this, &ReplayPanelWidget::collectReplies);
  reply_timer_.start(50);
}

ReplayPanelWidget::~ReplayPanelWidget() {
  if (in_flight_.valid()) in_flight_.wait();  // the call holds copies, nothing of ours
}

void ReplayPanelWidget::connectTo(const std::string& ns, SceneOptions options) {
  ns_ = ns;
  options.gizmo_topic.clear();
  options.selected_topic.clear();  // the robot's overlay draws the live panel's selection, not a replay's
  options_ = std::move(options);
  following_.clear();
  timeline_->showDisconnected(
      QString::fromStdString("waiting for a replay on " + ns + "/status (behavior_cli replay BAG)"));
  // rviz spins the global queue on its GUI thread: the status lands here, where the widgets live.
  status_subscriber_ = node_handle_.subscribe<behavior_msgs::ReplayStatus>(
      ns + "/status", 1, [this](const behavior_msgs::ReplayStatus::ConstPtr& status) { onStatus(*status); });
}

void ReplayPanelWidget::onStatus(const behavior_msgs::ReplayStatus& status) {
  status_ = status;
  timeline_->showStatus(status);
  const std::string executor = ns_ + status.executor;
  if (executor != following_) {
    following_ = executor;
    tree_->setSceneOptions(options_);
    tree_->connectTo(executor);
    tree_->setReadOnly(true);
  }
  emit statusShown();
}

void ReplayPanelWidget::send(std::uint8_t action, double time) {
  using Request = behavior_msgs::ReplayControl::Request;
  if (action == Request::SEEK && !queued_.empty() && queued_.back().first == Request::SEEK)
    queued_.back().second = time;
  else
    queued_.emplace_back(action, time);
  if (!in_flight_.valid()) startNext();
}

void ReplayPanelWidget::startNext() {
  if (queued_.empty()) return;
  const auto [action, time] = queued_.front();
  queued_.pop_front();
  behavior_msgs::ReplayControl::Request request;
  request.action = action;
  request.time = time;
  in_flight_ =
      callServiceAsync<behavior_msgs::ReplayControl>(ns_ + "/control", request, "(is behavior_cli replay running?)");
}

void ReplayPanelWidget::collectReplies() {
  if (!in_flight_.valid() || in_flight_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  const ServiceReply reply = in_flight_.get();
  timeline_->showReply(reply.success, QString::fromStdString(reply.message));
  startNext();
}

}  // namespace rviz_behavior_panel
