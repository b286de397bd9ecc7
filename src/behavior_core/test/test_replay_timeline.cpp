// The replay timeline without ROS: seek, step between tree-state changes, play/pause, rate, ends.
#include <gtest/gtest.h>

#include "behavior_core/replay_timeline.h"

using behavior_core::ReplayTimeline;

TEST(ReplayTimeline, StartsPausedAtZeroAndDropsChangesOutsideTheRecording) {
  ReplayTimeline timeline(10.0, {5.0, 1.0, -1.0, 12.0, 1.0, 3.0});
  EXPECT_DOUBLE_EQ(timeline.time(), 0.0);
  EXPECT_FALSE(timeline.playing());
  EXPECT_EQ(timeline.changeTimes(), (std::vector<double>{1.0, 3.0, 5.0}));
  EXPECT_EQ(timeline.changesSoFar(), 0u);
}

TEST(ReplayTimeline, SeekInsideMovesAndPausesOutsideIsRefusedNamingTheRange) {
  ReplayTimeline timeline(10.0, {1.0, 3.0});
  timeline.play();
  EXPECT_EQ(timeline.seek(3.5), "");
  EXPECT_DOUBLE_EQ(timeline.time(), 3.5);
  EXPECT_FALSE(timeline.playing());
  EXPECT_EQ(timeline.changesSoFar(), 2u);
  const std::string error = timeline.seek(11.0);
  EXPECT_NE(error.find("outside the recording"), std::string::npos) << error;
  EXPECT_NE(error.find("10.000 s"), std::string::npos) << error;
  EXPECT_DOUBLE_EQ(timeline.time(), 3.5);
  EXPECT_NE(timeline.seek(-0.1), "");
  EXPECT_EQ(timeline.seek(10.0), "");
  EXPECT_TRUE(timeline.atEnd());
}

TEST(ReplayTimeline, StepsGoToTheNextAndPreviousChangeAndStopAtTheEnds) {
  ReplayTimeline timeline(10.0, {1.0, 3.0, 5.0});
  timeline.play();
  EXPECT_EQ(timeline.stepForward(), "");
  EXPECT_DOUBLE_EQ(timeline.time(), 1.0);
  EXPECT_FALSE(timeline.playing());
  EXPECT_EQ(timeline.stepForward(), "");
  EXPECT_DOUBLE_EQ(timeline.time(), 3.0);
  EXPECT_EQ(timeline.stepForward(), "");
  EXPECT_DOUBLE_EQ(timeline.time(), 5.0);
  EXPECT_NE(timeline.stepForward().find("no tree-state change after"), std::string::npos);
  EXPECT_DOUBLE_EQ(timeline.time(), 5.0);
  EXPECT_EQ(timeline.stepBack(), "");
  EXPECT_DOUBLE_EQ(timeline.time(), 3.0);
  ASSERT_EQ(timeline.seek(2.0), "");
  EXPECT_EQ(timeline.stepBack(), "");
  EXPECT_DOUBLE_EQ(timeline.time(), 1.0);
  EXPECT_NE(timeline.stepBack(), "");
  EXPECT_DOUBLE_EQ(timeline.time(), 1.0);
}

TEST(ReplayTimeline, AdvancesOnlyWhilePlayingAtItsRate) {
  ReplayTimeline timeline(10.0, {});
  EXPECT_DOUBLE_EQ(timeline.advance(1.0), 0.0);  // paused
  timeline.play();
  EXPECT_DOUBLE_EQ(timeline.advance(1.0), 1.0);
  ASSERT_EQ(timeline.setRate(2.5), "");
  EXPECT_DOUBLE_EQ(timeline.advance(2.0), 6.0);
  timeline.pause();
  EXPECT_DOUBLE_EQ(timeline.advance(1.0), 6.0);
  EXPECT_NE(timeline.setRate(0.0), "");
  EXPECT_NE(timeline.setRate(-1.0), "");
  EXPECT_DOUBLE_EQ(timeline.rate(), 2.5);
}

TEST(ReplayTimeline, PlayingStopsAtTheEndAndPlayAtTheEndStartsOver) {
  ReplayTimeline timeline(4.0, {});
  timeline.play();
  EXPECT_DOUBLE_EQ(timeline.advance(10.0), 4.0);
  EXPECT_TRUE(timeline.atEnd());
  EXPECT_FALSE(timeline.playing());
  timeline.play();
  EXPECT_TRUE(timeline.playing());
  EXPECT_DOUBLE_EQ(timeline.time(), 0.0);
}

TEST(ReplayTimeline, AnEmptyRecordingHasNothingToStepTo) {
  ReplayTimeline timeline(0.0, {0.0});
  EXPECT_TRUE(timeline.atEnd());
  EXPECT_EQ(timeline.seek(0.0), "");
  EXPECT_NE(timeline.stepForward(), "");
}
