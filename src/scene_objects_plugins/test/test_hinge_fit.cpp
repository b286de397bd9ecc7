// The hinge fit on a synthetic door swinging about a known vertical axis: the panel's face points
// seen from a camera at several open angles, with depth noise and outliers (a hand on the handle,
// the door frame's edge); the axis comes back within 1 cm and every angle within 1 deg, a door
// that does not move or too few frames are refused with the reason.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "scene_objects_plugins/hinge_fit.h"

using namespace scene_objects_plugins;

namespace {
constexpr double kDeg = M_PI / 180.0;

struct SwingingDoor {
  Eigen::Vector2d axis{1.6, -0.45};
  double closed_normal_yaw = M_PI;  // the face looks back at a camera at the origin
  double face_offset = 0.0;  // the face's distance from the axis along its normal: 0 on a pull door (bullet_sim's)
  double width = 0.91;
  double latch_side = 1.0;  // the latch edge lies this side (+1: to the left of the normal) of the axis
};

// The face's points at open angle `open` (rad, about +z), a 2 cm grid with noise, and `outliers`
// points off the face.
PanelObservation observe(const SwingingDoor& door, double open, double stamp, std::mt19937& random, double noise,
                         int outliers) {
  std::normal_distribution<double> depth(0.0, noise);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PanelObservation frame;
  frame.stamp = stamp;
  const double yaw = door.closed_normal_yaw + open;
  const Eigen::Vector2d normal(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d along = door.latch_side * Eigen::Vector2d(-normal.y(), normal.x());
  for (double s = 0.04; s <= door.width; s += 0.02)
    for (double z = 0.05; z <= 2.0; z += 0.1) {
      const Eigen::Vector2d xy = door.axis + door.face_offset * normal + s * along + depth(random) * normal;
      frame.points.emplace_back(xy.x(), xy.y(), z);
    }
  for (int i = 0; i < outliers; ++i) {  // 5 - 15 cm in front of the face, anywhere along it
    const Eigen::Vector2d xy =
        door.axis + (door.face_offset + 0.05 + 0.1 * unit(random)) * normal + door.width * unit(random) * along;
    frame.points.emplace_back(xy.x(), xy.y(), 1.0);
  }
  frame.normal_yaw = yaw + 2.0 * kDeg * (unit(random) - 0.5);  // a plane fit's estimate, off by up to 1 deg
  return frame;
}
}  // namespace

TEST(HingeFit, FindsTheAxisAndEveryAngleOfASwingingDoor) {
  for (double latch_side : {1.0, -1.0}) {
    SwingingDoor door;
    door.latch_side = latch_side;
    std::mt19937 random(11);
    std::vector<PanelObservation> frames;
    for (int i = 0; i < 8; ++i)
      frames.push_back(observe(door, -latch_side * 5.0 * i * kDeg, 0.1 * i, random, 0.008, 60));
    // The guess: where the panel's far edge seemed to be when closed, 5 cm off.
    HingeFitResult result;
    ASSERT_EQ(fitHinge(frames, door.axis + Eigen::Vector2d(0.05, -0.03), HingeFitOptions{}, result), "");
    EXPECT_LT((result.axis_xy - door.axis).norm(), 0.01) << "latch side " << latch_side;
    EXPECT_NEAR(result.face_offset, door.face_offset, 0.01);
    ASSERT_EQ(result.normal_yaw.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i)
      EXPECT_NEAR(
          std::remainder(result.normal_yaw[i] - (door.closed_normal_yaw - latch_side * 5.0 * i * kDeg), 2 * M_PI), 0.0,
          1.0 * kDeg)
          << "frame " << i;
    EXPECT_LT(result.rms, 0.012);
    EXPECT_GT(result.iterations, 0);
  }
}

TEST(HingeFit, AClosedDoorOrTooFewFramesAreRefusedWithTheReason) {
  SwingingDoor door;
  std::mt19937 random(3);
  std::vector<PanelObservation> still;
  for (int i = 0; i < 5; ++i) still.push_back(observe(door, 0.0, 0.1 * i, random, 0.005, 0));
  HingeFitResult result;
  const std::string error = fitHinge(still, door.axis, HingeFitOptions{}, result);
  EXPECT_NE(error.find("the door has not moved"), std::string::npos) << error;
  std::vector<PanelObservation> two(still.begin(), still.begin() + 2);
  EXPECT_EQ(fitHinge(two, door.axis, HingeFitOptions{}, result), "the panel seen in 2 frames (at least 3)");
  std::vector<PanelObservation> empty_frame = {observe(door, 0.0, 0.0, random, 0.0, 0),
                                               observe(door, 0.2, 0.1, random, 0.0, 0), PanelObservation{}};
  empty_frame[2].normal_yaw = door.closed_normal_yaw + 0.4;
  EXPECT_EQ(fitHinge(empty_frame, door.axis, HingeFitOptions{}, result), "frame 2 holds no finite panel point");
}

// With a small swing the axis and the face offset trade against each other (one-sided outliers
// move it by centimeters); a wide swing pins the offset without the prior.
TEST(HingeFit, AWideSwingFindsAnUnknownFaceOffset) {
  SwingingDoor door;
  door.face_offset = 0.035;  // a push door's near face, its thickness in front of the axis
  std::mt19937 random(17);
  std::vector<PanelObservation> frames;
  for (int i = 0; i < 9; ++i) frames.push_back(observe(door, -10.0 * i * kDeg, 0.1 * i, random, 0.008, 60));
  HingeFitOptions options;
  options.face_offset_sigma = 100.0;  // no prior to speak of
  HingeFitResult result;
  ASSERT_EQ(fitHinge(frames, door.axis + Eigen::Vector2d(-0.04, 0.05), options, result), "");
  EXPECT_LT((result.axis_xy - door.axis).norm(), 0.01);
  EXPECT_NEAR(result.face_offset, door.face_offset, 0.005);
}

// A door swung past the camera's line of sight: the plane fit turns the face's normal to the
// camera, so later frames come with the opposite normal; the fit keeps one continuous swing.
TEST(HingeFit, AFrameSeenFromTheFacesOtherSideStaysInTheSwing) {
  SwingingDoor door;
  std::mt19937 random(23);
  std::vector<PanelObservation> frames;
  for (int i = 0; i < 8; ++i) {
    frames.push_back(observe(door, -5.0 * i * kDeg, 0.1 * i, random, 0.006, 20));
    if (i >= 5) frames.back().normal_yaw += M_PI;
  }
  HingeFitResult result;
  ASSERT_EQ(fitHinge(frames, door.axis + Eigen::Vector2d(0.03, 0.03), HingeFitOptions{}, result), "");
  EXPECT_LT((result.axis_xy - door.axis).norm(), 0.01);
  for (std::size_t i = 0; i < frames.size(); ++i)
    EXPECT_NEAR(std::remainder(result.normal_yaw[i] - (door.closed_normal_yaw - 5.0 * i * kDeg), 2 * M_PI), 0.0,
                1.0 * kDeg)
        << "frame " << i;
}

// One more frame's normal from the fitted axis: the median of its points' bearings, on the swing's
// side, within half a degree with noise and outliers (a plane fit of the oblique panel is not).
TEST(HingeFit, TheNormalOfOneMoreFrameComesFromTheAxis) {
  for (double offset : {0.0, -0.04}) {
    SwingingDoor door;
    door.face_offset = offset;
    HingeFitResult fit;
    fit.axis_xy = door.axis;
    fit.face_offset = offset;
    std::mt19937 random(29);
    for (double open_deg : {0.0, 12.0, 37.0}) {
      const PanelObservation frame = observe(door, -open_deg * kDeg, 0.0, random, 0.008, 80);
      const double expected = door.closed_normal_yaw - open_deg * kDeg;
      const double yaw = normalYawAboutAxis(frame.points, fit, expected + 0.05);  // the last frame's, 3 deg off
      EXPECT_NEAR(std::remainder(yaw - expected, 2 * M_PI), 0.0, 0.5 * kDeg) << open_deg << " deg, offset " << offset;
    }
  }
  EXPECT_TRUE(std::isnan(normalYawAboutAxis({}, HingeFitResult{}, 0.0)));
}

// A wrap of the angles through +-180 deg (a door whose normal looks along -x) is one continuous swing.
TEST(HingeFit, AnglesAcrossTheWrapAreOneSwing) {
  SwingingDoor door;
  door.closed_normal_yaw = M_PI - 4.0 * kDeg;
  std::mt19937 random(5);
  std::vector<PanelObservation> frames;
  for (int i = 0; i < 6; ++i) frames.push_back(observe(door, 3.0 * i * kDeg, 0.1 * i, random, 0.004, 0));
  HingeFitResult result;
  ASSERT_EQ(fitHinge(frames, door.axis, HingeFitOptions{}, result), "");
  EXPECT_LT((result.axis_xy - door.axis).norm(), 0.01);
  EXPECT_NEAR(std::remainder(result.normal_yaw.back() - (M_PI + 11.0 * kDeg), 2 * M_PI), 0.0, 1.0 * kDeg);
}
