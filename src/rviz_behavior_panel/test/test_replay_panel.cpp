// The replay panel driving a real player, offscreen: a run recorded here (executor.launch
// record:=true, recorded_test_run.h) played by behavior_cli replay; the timeline's buttons and
// slider move the player, and the panel's read-only tree shows the recorded values at that time.
#include <gtest/gtest.h>

#include <QApplication>
#include <QPushButton>
#include <QSlider>
#include <QTest>

#include <behavior_core/ros/operator_replica.h>
#include <behavior_core/testing/recorded_test_run.h>

#include "rviz_behavior_panel/behavior_panel_widget.h"
#include "rviz_behavior_panel/node_inspector.h"
#include "rviz_behavior_panel/replay_panel_widget.h"
#include "rviz_behavior_panel/replay_timeline_widget.h"

using namespace rviz_behavior_panel;
namespace fs = std::filesystem;

namespace {

// Qt events and ROS callbacks on this thread, as in rviz, until done() or timeout.
template <class Done>
bool processUntil(Done done, double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline && !done()) {
    QApplication::processEvents();
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

double durationOf(BehaviorPanelWidget& tree, const std::string& name) {
  return tree.replica() ? behavior_core::testing::durationOf(tree.replica()->replica().tree(), name) : -1.0;
}

}  // namespace

TEST(ReplayPanel, TheTimelineDrivesThePlayerAndTheTreeShowsTheRecordedRun) {
  const fs::path dir = fs::temp_directory_path() / ("replay_panel_" + std::to_string(::getpid()));
  std::string error;
  const std::string bag = behavior_core::testing::recordTestRun("panel_rec_executor", dir, error);
  ASSERT_FALSE(bag.empty()) << error;
  behavior_core::testing::ChildProcess player(
      {"rosrun", "behavior_core", "behavior_cli", "replay", bag, "--paused", "--ns", "/panel_replay"});

  ReplayPanelWidget panel;
  panel.resize(600, 700);
  panel.show();
  SceneOptions options;
  options.marker_topic = "/panel_replay/behavior_markers";
  panel.connectTo("/panel_replay", options);
  ReplayTimelineWidget& timeline = *panel.timeline();
  BehaviorPanelWidget& tree = *panel.tree();
  ASSERT_TRUE(processUntil([&] { return timeline.isEnabled() && panel.status().duration > 1.0; }, 20.0));
  EXPECT_EQ(tree.executor(), "/panel_replay/panel_rec_executor");
  EXPECT_FALSE(panel.status().playing);
  // The tree is the recorded one at the start: before the edit. Its editing controls are off.
  EXPECT_TRUE(processUntil([&] { return durationOf(tree, "One") == 0.5; }, 10.0)) << durationOf(tree, "One");
  EXPECT_FALSE(tree.inspector()->isEnabled());

  // Step: the player moves to the next tree-state change, paused.
  QTest::mouseClick(timeline.stepButton(), Qt::LeftButton);
  ASSERT_TRUE(processUntil([&] { return panel.status().tree_change_index == 1; }, 10.0))
      << panel.status().tree_change_index;
  EXPECT_GT(panel.status().time, 0.0);
  EXPECT_FALSE(panel.status().playing);

  // Scrub to the end: the tree shows the edited value.
  QSlider& slider = *timeline.slider();
  slider.setSliderDown(true);
  slider.setSliderPosition(slider.maximum());
  slider.setSliderDown(false);
  ASSERT_TRUE(processUntil([&] { return panel.status().time > panel.status().duration - 0.01; }, 10.0))
      << panel.status().time << " of " << panel.status().duration << ", slider " << slider.value() << " of "
      << slider.maximum() << ": " << timeline.messageText().toStdString();
  EXPECT_TRUE(processUntil([&] { return durationOf(tree, "One") == 0.2; }, 10.0)) << durationOf(tree, "One");

  // Play from the start, then pause.
  slider.setSliderDown(true);
  slider.setSliderPosition(0);
  slider.setSliderDown(false);
  ASSERT_TRUE(processUntil([&] { return panel.status().time == 0.0; }, 10.0));
  EXPECT_TRUE(processUntil([&] { return durationOf(tree, "One") == 0.5; }, 10.0));
  QTest::mouseClick(timeline.playButton(), Qt::LeftButton);
  ASSERT_TRUE(processUntil([&] { return panel.status().playing && panel.status().time > 0.2; }, 10.0));
  QTest::mouseClick(timeline.playButton(), Qt::LeftButton);
  ASSERT_TRUE(processUntil([&] { return !panel.status().playing; }, 10.0));

  // An edit that gets through (a double-click's "make next") is refused by the replay, saying why.
  tree.makeNext(tree.replica()->replica().tree().findByName("Two")->id());
  EXPECT_TRUE(processUntil([&] { return tree.message().contains("read-only"); }, 5.0)) << tree.message().toStdString();
  fs::remove_all(dir);
}

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  ros::init(argc, argv, "test_replay_panel");
  ros::NodeHandle handle;
  QApplication application(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
