#include "rviz_behavior_panel/replay_timeline_widget.h"

#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <behavior_msgs/ReplayControl.h>

namespace rviz_behavior_panel {

namespace {
using Request = behavior_msgs::ReplayControl::Request;
constexpr int kTicksPerSecond = 1000;  // the slider counts milliseconds
constexpr double kScrubPeriod = 0.2;   // s: seeks while dragging, at most this often

QString seconds(double value) { return QString::number(value, 'f', 3) + " s"; }
}  // namespace

ReplayTimelineWidget::ReplayTimelineWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("replay_slider");
  slider_->setRange(0, 0);
  slider_->setToolTip("Scrub the recorded run (seek)");
  layout->addWidget(slider_);

  auto* row = new QHBoxLayout();
  auto button = [this, row](const char* name, const QString& text, const QString& tip) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(name);
    b->setToolTip(tip);
    row->addWidget(b);
    return b;
  };
  step_back_ = button("replay_step_back", "|<", "Pause and go to the previous tree-state change");
  play_ = button("replay_play", "Play", "Play / pause the recorded run");
  step_ = button("replay_step", ">|", "Pause and go to the next tree-state change");
  time_ = new QLabel("no replay", this);
  time_->setObjectName("replay_time");
  row->addWidget(time_, 1);
  layout->addLayout(row);
  message_ = new QLabel(this);
  message_->setObjectName("replay_message");
  message_->setWordWrap(true);
  layout->addWidget(message_);

  connect(play_, &QPushButton::clicked, this, [this] { send(playing_ ? Request::PAUSE : Request::PLAY); });
  connect(step_, &QPushButton::clicked, this, [this] { send(Request::STEP); });
  connect(step_back_, &QPushButton::clicked, this, [this] { send(Request::STEP_BACK); });
  // sliderMoved comes before the value follows: seek to the position it carries.
  connect(slider_, &QSlider::sliderMoved, this, [this](int position) {
    const double now = QDateTime::currentMSecsSinceEpoch() / 1000.0;
    if (now - last_scrub_ < kScrubPeriod) return;
    last_scrub_ = now;
    send(Request::SEEK, position / static_cast<double>(kTicksPerSecond));
  });
  connect(slider_, &QSlider::sliderReleased, this, [this] { send(Request::SEEK, sliderSeconds()); });
  // Clicks on the groove and the keyboard move the slider without dragging it.
  connect(slider_, &QSlider::actionTriggered, this, [this](int action) {
    if (action == QAbstractSlider::SliderMove || slider_->isSliderDown()) return;
    send(Request::SEEK, slider_->sliderPosition() / static_cast<double>(kTicksPerSecond));
  });
  setEnabled(false);
}

double ReplayTimelineWidget::sliderSeconds() const {
  return slider_->sliderPosition() / static_cast<double>(kTicksPerSecond);
}

void ReplayTimelineWidget::send(std::uint8_t action, double time) {
  if (sender_) sender_(action, time);
}

void ReplayTimelineWidget::showStatus(const behavior_msgs::ReplayStatus& status) {
  if (!isEnabled()) message_->clear();  // no longer "waiting for a replay"
  setEnabled(true);
  playing_ = status.playing;
  play_->setText(playing_ ? "Pause" : "Play");
  if (!slider_->isSliderDown()) {
    slider_->blockSignals(true);
    slider_->setRange(0, static_cast<int>(status.duration * kTicksPerSecond));
    slider_->setValue(static_cast<int>(status.time * kTicksPerSecond));
    slider_->blockSignals(false);
  }
  time_->setText(seconds(status.time) + " / " + seconds(status.duration) +
                 QString("  change %1 of %2  x%3")
                     .arg(status.tree_change_index)
                     .arg(status.tree_changes)
                     .arg(status.rate, 0, 'g', 3));
  setToolTip(QString::fromStdString(status.bag + " (" + status.executor + ", read-only)"));
}

void ReplayTimelineWidget::showReply(bool success, const QString& message) {
  message_->setText(success ? QString() : message);
  message_->setStyleSheet(success ? QString() : "color: #c00000;");
}

void ReplayTimelineWidget::showDisconnected(const QString& why) {
  setEnabled(false);
  time_->setText("no replay");
  message_->setText(why);
}

QString ReplayTimelineWidget::timeText() const { return time_->text(); }
QString ReplayTimelineWidget::messageText() const { return message_->text(); }

}  // namespace rviz_behavior_panel
