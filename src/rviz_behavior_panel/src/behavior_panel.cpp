#include "rviz_behavior_panel/behavior_panel.h"

#include <QVBoxLayout>

#include "rviz_behavior_panel/behavior_panel_widget.h"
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
