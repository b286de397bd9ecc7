#pragma once
// A recorded run played back in the panel: the replay timeline over the player's <ns>/status and
// <ns>/control (behavior_cli replay; the calls run off the GUI thread), and the replayed tree in a
// BehaviorPanelWidget following <ns><executor> read-only, its 3D scene on its own marker topic. The
// player refuses every edit; the tree widget's editing controls are off besides.

#include <deque>
#include <future>
#include <memory>
#include <string>
#include <utility>

#include <QTimer>
#include <QWidget>

#include <ros/ros.h>

#include <behavior_msgs/ReplayStatus.h>

#include "rviz_behavior_panel/async_service_call.h"
#include "rviz_behavior_panel/scene_publisher.h"

namespace rviz_behavior_panel {

class BehaviorPanelWidget;
class ReplayTimelineWidget;

class ReplayPanelWidget : public QWidget {
  Q_OBJECT
 public:
  explicit ReplayPanelWidget(QWidget* parent = nullptr);
  ~ReplayPanelWidget() override;

  // Follows the player under ns (e.g. "/replay"); the replayed tree's markers go where options say
  // (no gizmo: nothing is edited).
  void connectTo(const std::string& ns, SceneOptions options);

  ReplayTimelineWidget* timeline() const { return timeline_; }
  BehaviorPanelWidget* tree() const { return tree_; }
  const behavior_msgs::ReplayStatus& status() const { return status_; }

 signals:
  // After each status from the player was shown.
  void statusShown();

 private:
  void send(std::uint8_t action, double time);
  void startNext();
  void collectReplies();
  void onStatus(const behavior_msgs::ReplayStatus& status);

  ReplayTimelineWidget* timeline_;
  BehaviorPanelWidget* tree_;
  std::string ns_;
  std::string following_;
  SceneOptions options_;
  behavior_msgs::ReplayStatus status_;
  ros::NodeHandle node_handle_;
  ros::Subscriber status_subscriber_;
  // One call in flight at a time, in order (seeks while scrubbing must not overtake each other);
  // queued seeks collapse into the newest.
  std::future<ServiceReply> in_flight_;
  std::deque<std::pair<std::uint8_t, double>> queued_;
  QTimer reply_timer_;
};

}  // namespace rviz_behavior_panel
