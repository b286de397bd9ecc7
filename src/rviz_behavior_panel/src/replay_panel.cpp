#include "rviz_behavior_panel/replay_panel.h"

#include <QTimer>
#include <QVBoxLayout>

#include <rviz/visualization_manager.h>

#include "rviz_behavior_panel/replay_panel_widget.h"

namespace rviz_behavior_panel {

ReplayPanel::ReplayPanel(QWidget* parent) : rviz::Panel(parent), widget_(new ReplayPanelWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(widget_);
}

void ReplayPanel::onInitialize() {
  // rviz loads a panel's config right after initializing it: connect once that is read.
  QTimer::singleShot(0, this, [this] {
    if (!connected_) connectWidget();
  });
}

void ReplayPanel::connectWidget() {
  SceneOptions options;
  options.marker_topic = marker_topic_.toStdString();
  options.fixed_frame = [this] { return vis_manager_->getFixedFrame().toStdString(); };
  widget_->connectTo(namespace_.toStdString(), options);
  connected_ = true;
}

void ReplayPanel::load(const rviz::Config& config) {
  rviz::Panel::load(config);
  QString value;
  bool changed = false;
  if (config.mapGetString("Replay Namespace", &value) && !value.isEmpty() && value != namespace_) {
    namespace_ = value;
    changed = true;
  }
  if (config.mapGetString("Marker Topic", &value) && value != marker_topic_) {
    marker_topic_ = value;
    changed = true;
  }
  if (changed && connected_) connectWidget();
}

void ReplayPanel::save(rviz::Config config) const {
  rviz::Panel::save(config);
  config.mapSetValue("Replay Namespace", namespace_);
  config.mapSetValue("Marker Topic", marker_topic_);
}

}  // namespace rviz_behavior_panel
