#pragma once
// The replay timeline: a slider to scrub a recorded run, play/pause, step to the previous or next
// tree-state change, the replay time and what the player last said. It shows a
// behavior_msgs/ReplayStatus and asks for behavior_msgs/ReplayControl actions through a sender
// (no ROS node here: ReplayPanelWidget makes the calls off the GUI thread).

#include <cstdint>
#include <functional>

#include <QWidget>

#include <behavior_msgs/ReplayStatus.h>

class QLabel;
class QPushButton;
class QSlider;

namespace rviz_behavior_panel {

class ReplayTimelineWidget : public QWidget {
  Q_OBJECT
 public:
  // action: a behavior_msgs::ReplayControl::Request action; time: s, for SEEK.
  using Sender = std::function<void(std::uint8_t action, double time)>;

  explicit ReplayTimelineWidget(QWidget* parent = nullptr);
  void setSender(Sender sender) { sender_ = std::move(sender); }

  // The player's state; the slider follows it unless the operator is dragging it.
  void showStatus(const behavior_msgs::ReplayStatus& status);
  // What the player answered to the last action (an error names its problem).
  void showReply(bool success, const QString& message);
  // No player answers (yet).
  void showDisconnected(const QString& why);

  QSlider* slider() const { return slider_; }
  QPushButton* playButton() const { return play_; }
  QPushButton* stepButton() const { return step_; }
  QPushButton* stepBackButton() const { return step_back_; }
  QString timeText() const;
  QString messageText() const;

 private:
  void send(std::uint8_t action, double time = 0.0);
  double sliderSeconds() const;

  Sender sender_;
  QSlider* slider_;
  QPushButton* play_;
  QPushButton* step_back_;
  QPushButton* step_;
  QLabel* time_;
  QLabel* message_;
  bool playing_ = false;
  double last_scrub_ = -1.0;
};

}  // namespace rviz_behavior_panel
