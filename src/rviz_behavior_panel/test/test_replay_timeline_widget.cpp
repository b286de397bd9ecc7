// The replay timeline offscreen, no master: it shows the player's status (slider, time, play/pause)
// and its buttons and slider ask for the player's actions (step, step back, play, pause, seek).
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include <QApplication>
#include <QPushButton>
#include <QSlider>
#include <QTest>

#include <behavior_msgs/ReplayControl.h>

#include "rviz_behavior_panel/replay_timeline_widget.h"

using rviz_behavior_panel::ReplayTimelineWidget;
using Request = behavior_msgs::ReplayControl::Request;

namespace {

behavior_msgs::ReplayStatus status(double time, bool playing) {
  behavior_msgs::ReplayStatus s;
  s.bag = "/tmp/run.bag";
  s.executor = "/behavior_executor";
  s.time = time;
  s.duration = 12.5;
  s.playing = playing;
  s.rate = 1.0;
  s.tree_changes = 7;
  s.tree_change_index = 3;
  return s;
}

struct Fixture {
  ReplayTimelineWidget widget;
  std::vector<std::pair<std::uint8_t, double>> sent;
  Fixture() {
    widget.setSender([this](std::uint8_t action, double time) { sent.emplace_back(action, time); });
    widget.resize(500, 120);
    widget.show();
  }
};

}  // namespace

TEST(ReplayTimelineWidget, DisabledUntilAPlayerSpeaksThenShowsItsStatus) {
  Fixture f;
  EXPECT_FALSE(f.widget.isEnabled());
  f.widget.showStatus(status(4.25, false));
  EXPECT_TRUE(f.widget.isEnabled());
  EXPECT_EQ(f.widget.slider()->maximum(), 12500);
  EXPECT_EQ(f.widget.slider()->value(), 4250);
  EXPECT_TRUE(f.widget.timeText().startsWith("4.250 s / 12.500 s")) << f.widget.timeText().toStdString();
  EXPECT_TRUE(f.widget.timeText().contains("change 3 of 7"));
  EXPECT_EQ(f.widget.playButton()->text(), "Play");
  f.widget.showStatus(status(5.0, true));
  EXPECT_EQ(f.widget.playButton()->text(), "Pause");
  EXPECT_TRUE(f.sent.empty());  // showing a status asks for nothing
}

TEST(ReplayTimelineWidget, ButtonsAskForStepsPlayAndPause) {
  Fixture f;
  f.widget.showStatus(status(1.0, false));
  QTest::mouseClick(f.widget.stepButton(), Qt::LeftButton);
  QTest::mouseClick(f.widget.stepBackButton(), Qt::LeftButton);
  QTest::mouseClick(f.widget.playButton(), Qt::LeftButton);
  f.widget.showStatus(status(1.5, true));
  QTest::mouseClick(f.widget.playButton(), Qt::LeftButton);
  ASSERT_EQ(f.sent.size(), 4u);
  EXPECT_EQ(f.sent[0].first, Request::STEP);
  EXPECT_EQ(f.sent[1].first, Request::STEP_BACK);
  EXPECT_EQ(f.sent[2].first, Request::PLAY);
  EXPECT_EQ(f.sent[3].first, Request::PAUSE);
}

TEST(ReplayTimelineWidget, ScrubbingSeeksToTheSliderTime) {
  Fixture f;
  f.widget.showStatus(status(0.0, false));
  QSlider* slider = f.widget.slider();
  slider->setSliderDown(true);
  slider->setSliderPosition(8000);         // a drag: sliderMoved
  f.widget.showStatus(status(0.5, true));  // the player's status does not yank the slider back
  EXPECT_EQ(slider->sliderPosition(), 8000);
  slider->setSliderDown(false);  // released: sliderReleased
  ASSERT_FALSE(f.sent.empty());
  EXPECT_EQ(f.sent.back().first, Request::SEEK);
  EXPECT_DOUBLE_EQ(f.sent.back().second, 8.0);
  f.sent.clear();
  slider->triggerAction(QAbstractSlider::SliderPageStepAdd);  // a click on the groove, a key
  ASSERT_EQ(f.sent.size(), 1u);
  EXPECT_EQ(f.sent[0].first, Request::SEEK);
  EXPECT_DOUBLE_EQ(f.sent[0].second, (8000 + slider->pageStep()) / 1000.0);
}

TEST(ReplayTimelineWidget, ShowsThePlayersRefusal) {
  Fixture f;
  f.widget.showStatus(status(0.0, false));
  f.widget.showReply(false, "/tmp/run.bag: seek to 99.000 s is outside the recording (0 to 12.500 s)");
  EXPECT_TRUE(f.widget.messageText().contains("outside the recording"));
  f.widget.showReply(true, "ok");
  EXPECT_TRUE(f.widget.messageText().isEmpty());
  f.widget.showDisconnected("waiting for a replay on /replay/status");
  EXPECT_FALSE(f.widget.isEnabled());
  EXPECT_EQ(f.widget.timeText(), "no replay");
  EXPECT_EQ(f.widget.messageText(), "waiting for a replay on /replay/status");
  f.widget.showStatus(status(0.0, false));
  EXPECT_TRUE(f.widget.messageText().isEmpty());
}

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication application(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
