#include "rviz_behavior_panel/behavior_panel.h"

#include <algorithm>

#include <QVBoxLayout>

#include <rviz/visualization_manager.h>
#include <rviz/frame_manager.h>
#include <tf2_ros/buffer.h>

#include "rviz_behavior_panel/behavior_panel_widget.h"
#include "rviz_behavior_panel/node_inspector.h"
#include "rviz_behavior_panel/panel_test_hook.h"

namespace rviz_behavior_panel {

BehaviorPanel::BehaviorPanel(QWidget* parent) : rviz::Panel(parent), widget_(new BehaviorPanelWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(widget_);
}

BehaviorPanel::~BehaviorPanel() = default;

void BehaviorPanel::onInitialize() {
  initialized_ = true;
  // Frame fields offer the frames of rviz's own tf buffer: whatever the robot and scene publish.
  std::shared_ptr<tf2_ros::Buffer> buffer = vis_manager_->getFrameManager()->getTF2BufferPtr();
  widget_->inspector()->setFrameSource([buffer] {
    std::vector<std::string> frames;
    if (buffer) buffer->_getFrameStrings(frames);
    std::sort(frames.begin(), frames.end());
    return frames;
  });
  widget_->connectTo(executor_.toStdString());
  test_hook_ = PanelTestHook::createIfEnabled(*widget_, getName().toStdString());
}

void BehaviorPanel::load(const rviz::Config& config) {
  rviz::Panel::load(config);
  QString executor;
  if (config.mapGetString("Executor", &executor) && !executor.isEmpty() && executor != executor_) {
    executor_ = executor;
    if (initialized_) widget_->connectTo(executor_.toStdString());
  }
}

void BehaviorPanel::save(rviz::Config config) const {
  rviz::Panel::save(config);
  config.mapSetValue("Executor", executor_);
}

}  // namespace rviz_behavior_panel
