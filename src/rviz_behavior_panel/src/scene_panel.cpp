#include "rviz_behavior_panel/scene_panel.h"

#include <chrono>

#include <QVBoxLayout>

#include "rviz_behavior_panel/scene_panel_test_hook.h"
#include "rviz_behavior_panel/scene_panel_widget.h"

namespace rviz_behavior_panel {

ScenePanel::ScenePanel(QWidget* parent) : rviz::Panel(parent), widget_(new ScenePanelWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(widget_);
  connect(&reply_timer_, &QTimer::timeout, this, &ScenePanel::collectReplies);
  reply_timer_.start(100);
}

ScenePanel::~ScenePanel() {
  for (auto& reply : pending_) reply.wait();  // the calls reference nothing of ours but the service name
}

void ScenePanel::onInitialize() {
  test_hook_ = ScenePanelTestHook::createIfEnabled(*widget_, getName().toStdString());
  // rviz loads a panel's config right after initializing it: connect once that is read.
  QTimer::singleShot(0, this, [this] { connectToExecutor(); });
}

void ScenePanel::load(const rviz::Config& config) {
  rviz::Panel::load(config);
  config.mapGetString("Executor", &executor_);
}

void ScenePanel::save(rviz::Config config) const {
  rviz::Panel::save(config);
  config.mapSetValue("Executor", executor_);
}

void ScenePanel::connectToExecutor() {
  const std::string executor = executor_.toStdString();
  widget_->setSource(executor_);
  // rviz spins the global queue on its GUI thread: the state lands here, where the widget lives.
  state_subscriber_ = node_handle_.subscribe<behavior_msgs::SceneState>(
      executor + "/scene/state", 1,
      [this](const behavior_msgs::SceneState::ConstPtr& state) { widget_->showState(*state); });
  const std::string service = executor + "/scene/edit";
  widget_->setEditSender([this, service](const behavior_msgs::EditScene::Request& request) {
    pending_.push_back(callServiceAsync<behavior_msgs::EditScene>(service, request, "(is the robot's scene running?)"));
  });
}

void ScenePanel::collectReplies() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      ++it;
      continue;
    }
    const ServiceReply reply = it->get();
    widget_->showEditResult(reply.success, QString::fromStdString(reply.message));
    it = pending_.erase(it);
  }
}

}  // namespace rviz_behavior_panel
