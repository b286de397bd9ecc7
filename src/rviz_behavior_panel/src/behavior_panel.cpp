#include "rviz_behavior_panel/behavior_panel.h"

#include <algorithm>

#include <QTimer>
#include <QVBoxLayout>

#include <rviz/frame_manager.h>
#include <rviz/visualization_manager.h>
#include <tf2/exceptions.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>

#include "rviz_behavior_panel/behavior_panel_widget.h"
#include "rviz_behavior_panel/node_inspector.h"
#include "rviz_behavior_panel/panel_test_hook.h"
#include "rviz_behavior_panel/scene_publisher.h"

namespace rviz_behavior_panel {

BehaviorPanel::BehaviorPanel(QWidget* parent) : rviz::Panel(parent), widget_(new BehaviorPanelWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(widget_);
}

BehaviorPanel::~BehaviorPanel() = default;

void BehaviorPanel::onInitialize() {
  // Frame fields offer the frames of rviz's own tf buffer: whatever the robot and scene publish.
  std::shared_ptr<tf2_ros::Buffer> buffer = vis_manager_->getFrameManager()->getTF2BufferPtr();
  widget_->inspector()->setFrameSource([buffer] {
    std::vector<std::string> frames;
    if (buffer) buffer->_getFrameStrings(frames);
    std::sort(frames.begin(), frames.end());
    return frames;
  });
  test_hook_ = PanelTestHook::createIfEnabled(*widget_, getName().toStdString());
  // rviz loads a panel's config right after initializing it: connect once that is read.
  QTimer::singleShot(0, this, [this] {
    if (!connected_) connectWidget();
  });
}

void BehaviorPanel::connectWidget() {
  std::shared_ptr<tf2_ros::Buffer> buffer = vis_manager_->getFrameManager()->getTF2BufferPtr();
  SceneOptions options;
  options.marker_topic = marker_topic_.toStdString();
  options.gizmo_topic = gizmo_topic_.toStdString();
  options.selected_topic = selected_topic_.toStdString();
  options.fixed_frame = [this] { return vis_manager_->getFixedFrame().toStdString(); };
  options.frame_lookup = [buffer](const std::string& target, const std::string& source, tf2::Transform& out) {
    if (!buffer) return false;
    try {
      tf2::fromMsg(buffer->lookupTransform(target, source, ros::Time(0)).transform, out);
      return true;
    } catch (const tf2::TransformException&) {
      return false;  // not published yet: the arrow waits for the next update
    }
  };
  widget_->setSceneOptions(options);
  widget_->connectTo(executor_.toStdString());
  connected_ = true;
}

void BehaviorPanel::load(const rviz::Config& config) {
  rviz::Panel::load(config);
  bool changed = false;
  auto read = [&](const char* key, QString& target, bool allow_empty) {
    QString value;
    if (config.mapGetString(key, &value) && (allow_empty || !value.isEmpty()) && value != target) {
      target = value;
      changed = true;
    }
  };
  read("Executor", executor_, false);
  read("Marker Topic", marker_topic_, true);
  read("Gizmo Topic", gizmo_topic_, true);
  read("Selected Goal Topic", selected_topic_, true);
  if (changed && connected_) connectWidget();
}

void BehaviorPanel::save(rviz::Config config) const {
  rviz::Panel::save(config);
  config.mapSetValue("Executor", executor_);
  config.mapSetValue("Marker Topic", marker_topic_);
  config.mapSetValue("Gizmo Topic", gizmo_topic_);
  config.mapSetValue("Selected Goal Topic", selected_topic_);
}

}  // namespace rviz_behavior_panel
