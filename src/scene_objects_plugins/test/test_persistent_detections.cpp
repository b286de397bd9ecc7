// Persistent detections: matching by class within the gate, the position filter, stability from the
// decaying detection frequency and mean confidence, unique ids, pruning; the paper's defaults.
#include <gtest/gtest.h>

#include "scene_objects_plugins/persistent_detections.h"

using namespace scene_objects_plugins;

namespace {
RawDetection raw(const std::string& cls, double confidence, double x, double y = 0.0, double z = 0.0) {
  return {cls, confidence, Eigen::Vector3d(x, y, z), nullptr};
}
}  // namespace

TEST(PersistentDetections, DefaultsAreThePapers) {
  PersistentDetectionParams p;
  EXPECT_DOUBLE_EQ(p.match_distance, 0.5);
  EXPECT_DOUBLE_EQ(p.history_window, 2.0);
  EXPECT_DOUBLE_EQ(p.position_alpha, 0.5);
  EXPECT_DOUBLE_EQ(p.stable_frequency, 1.0);
  EXPECT_DOUBLE_EQ(p.stable_confidence, 0.25);
}

TEST(PersistentDetections, MatchesByClassWithinTheGateAndFiltersThePosition) {
  PersistentDetections tracks;
  tracks.update(0.0, {raw("sports_ball", 0.9, 1.0), raw("cup", 0.9, 1.0)});
  ASSERT_EQ(tracks.all().size(), 2u);
  const std::uint64_t ball = tracks.all()[0].id;
  // 0.4 m away: inside the gate, so the same ball, moved half way (alpha 0.5).
  tracks.update(0.1, {raw("sports_ball", 0.9, 1.4)});
  ASSERT_EQ(tracks.all().size(), 2u);
  EXPECT_NEAR(tracks.find(ball)->position.x(), 1.2, 1e-9);
  // 0.6 m away from the filtered 1.2: outside the gate, a new track with a new id.
  tracks.update(0.2, {raw("sports_ball", 0.9, 1.8)});
  ASSERT_EQ(tracks.all().size(), 3u);
  EXPECT_NE(tracks.all()[2].id, ball);
  EXPECT_NEAR(tracks.find(ball)->position.x(), 1.2, 1e-9);
}

TEST(PersistentDetections, EachTrackTakesTheClosestDetectionOnce) {
  PersistentDetections tracks;
  tracks.update(0.0, {raw("sports_ball", 0.9, 0.0), raw("sports_ball", 0.9, 0.3)});
  ASSERT_EQ(tracks.all().size(), 2u);
  // Both move 0.05 m: each follows its own, though both are inside the other's gate.
  tracks.update(0.1, {raw("sports_ball", 0.9, 0.35), raw("sports_ball", 0.9, 0.05)});
  ASSERT_EQ(tracks.all().size(), 2u);
  EXPECT_NEAR(tracks.all()[0].position.x(), 0.025, 1e-9);
  EXPECT_NEAR(tracks.all()[1].position.x(), 0.325, 1e-9);
}

TEST(PersistentDetections, StableWhileFrequencyAndConfidenceHoldThenDecays) {
  PersistentDetections tracks;
  tracks.update(0.0, {raw("cup", 0.9, 0.0)});
  // One detection in a 2 s window is 0.5 Hz: not yet stable.
  EXPECT_TRUE(tracks.stable(0.0).empty());
  for (int i = 1; i <= 10; ++i) tracks.update(0.1 * i, {raw("cup", 0.9, 0.0)});
  EXPECT_EQ(tracks.stable(1.0, "cup").size(), 1u);
  EXPECT_TRUE(tracks.stable(1.0, "sports_ball").empty());
  // Not seen any more: the frequency decays as samples leave the window.
  EXPECT_EQ(tracks.stable(2.85).size(), 1u);  // samples at 0.9 and 1.0 remain: 1 Hz
  EXPECT_TRUE(tracks.stable(2.95).empty());   // only 1.0 remains: 0.5 Hz
  EXPECT_NEAR(tracks.all()[0].frequency(1.0, 2.0), 5.5, 1e-9);
}

TEST(PersistentDetections, LowMeanConfidenceIsNotStable) {
  PersistentDetections tracks;
  for (int i = 0; i < 10; ++i) tracks.update(0.1 * i, {raw("person", 0.2, 0.0)});
  EXPECT_TRUE(tracks.stable(1.0).empty());
  for (int i = 10; i < 20; ++i) tracks.update(0.1 * i, {raw("person", 0.9, 0.0)});
  EXPECT_EQ(tracks.stable(2.0).size(), 1u);  // mean of the window: (0.2 * 9 + 0.9 * 10) / 19 > 0.25
}

TEST(PersistentDetections, LostTracksArePrunedAndIdsNeverReused) {
  PersistentDetections tracks;
  tracks.update(0.0, {raw("cup", 0.9, 0.0)});
  const auto first = tracks.all()[0].id;
  tracks.prune(1.9);
  EXPECT_EQ(tracks.all().size(), 1u);
  tracks.prune(2.0);
  EXPECT_TRUE(tracks.all().empty());
  tracks.update(2.1, {raw("cup", 0.9, 0.0)});
  ASSERT_EQ(tracks.all().size(), 1u);
  EXPECT_GT(tracks.all()[0].id, first);
}

TEST(PersistentDetections, NonFiniteDetectionsAreIgnored) {
  PersistentDetections tracks;
  tracks.update(0.0, {raw("cup", std::nan(""), 0.0), raw("cup", 0.9, std::nan("")), raw("cup", 0.9, 1.0)});
  ASSERT_EQ(tracks.all().size(), 1u);
  EXPECT_DOUBLE_EQ(tracks.all()[0].position.x(), 1.0);
  tracks.update(std::nan(""), {raw("cup", 0.9, 1.0)});
  EXPECT_EQ(tracks.all()[0].history.size(), 1u);
}

TEST(PersistentDetections, OutOfOrderBatchesKeepTheHistorySorted) {
  PersistentDetections tracks;
  tracks.update(1.0, {raw("cup", 0.9, 0.0)});
  tracks.update(0.5, {raw("cup", 0.9, 0.0)});
  tracks.update(1.5, {raw("cup", 0.9, 0.0)});
  const auto& history = tracks.all()[0].history;
  ASSERT_EQ(history.size(), 3u);
  EXPECT_DOUBLE_EQ(history[0].stamp, 0.5);
  EXPECT_DOUBLE_EQ(history[2].stamp, 1.5);
  EXPECT_DOUBLE_EQ(tracks.all()[0].last_seen, 1.5);
}
