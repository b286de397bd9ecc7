#pragma once
// The body parts a command can address, their joints (in command order) and control frames.
// Indices match behavior_msgs/BodyPartCommand's part constants.

#include <string>
#include <vector>

namespace humanoid_wbc {

enum class BodyPart {
  LeftArm = 0,
  RightArm = 1,
  LeftHand = 2,
  RightHand = 3,
  Spine = 4,
  Neck = 5,
  Pelvis = 6,
  LeftLeg = 7,
  RightLeg = 8,
};
constexpr int kBodyPartCount = 9;

// What a taskspace goal of the part constrains.
enum class FrameGoal { Pose, Orientation, HeightAndOrientation, None };

struct BodyPartInfo {
  BodyPart part;
  std::string name;                 // e.g. "LEFT_ARM"
  std::vector<std::string> joints;  // command order (README)
  std::string control_frame;        // empty: no taskspace goals (hands)
  FrameGoal frame_goal;
};

const BodyPartInfo& bodyPartInfo(BodyPart part);
inline bool isLeg(BodyPart part) { return part == BodyPart::LeftLeg || part == BodyPart::RightLeg; }
// The leg of a foot side (0 left, 1 right, as FootSide).
inline BodyPart legOf(int side) { return side == 0 ? BodyPart::LeftLeg : BodyPart::RightLeg; }
// False when `index` is no part constant.
bool bodyPartFromIndex(int index, BodyPart* part);

}  // namespace humanoid_wbc
