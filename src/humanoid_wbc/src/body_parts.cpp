#include "humanoid_wbc/body_parts.h"

#include <array>

namespace humanoid_wbc {
namespace {

std::vector<std::string> prefixed(const std::string& side, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& name : names) out.push_back(side + "_" + name);
  return out;
}

std::array<BodyPartInfo, kBodyPartCount> buildTable() {
  const std::vector<std::string> arm = {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
                                        "wrist_yaw",      "wrist_pitch",   "wrist_roll"};
  const std::vector<std::string> hand = {"thumb_rotation", "thumb_flex", "index_flex",
                                         "middle_flex",    "ring_flex",  "pinky_flex"};
  const std::vector<std::string> leg = {"hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"};
  return {{
      {BodyPart::LeftArm, "LEFT_ARM", prefixed("left", arm), "left_palm_frame", FrameGoal::Pose},
      {BodyPart::RightArm, "RIGHT_ARM", prefixed("right", arm), "right_palm_frame", FrameGoal::Pose},
      {BodyPart::LeftHand, "LEFT_HAND", prefixed("left", hand), "", FrameGoal::None},
      {BodyPart::RightHand, "RIGHT_HAND", prefixed("right", hand), "", FrameGoal::None},
      {BodyPart::Spine, "SPINE", {"spine_yaw", "spine_pitch", "spine_roll"}, "chest", FrameGoal::Orientation},
      {BodyPart::Neck, "NECK", {"neck_yaw", "neck_pitch"}, "head", FrameGoal::Orientation},
      {BodyPart::Pelvis, "PELVIS", {}, "pelvis", FrameGoal::HeightAndOrientation},
      {BodyPart::LeftLeg, "LEFT_LEG", prefixed("left", leg), "left_sole_frame", FrameGoal::Pose},
      {BodyPart::RightLeg, "RIGHT_LEG", prefixed("right", leg), "right_sole_frame", FrameGoal::Pose},
  }};
}

}  // namespace

const BodyPartInfo& bodyPartInfo(BodyPart part) {
  static const std::array<BodyPartInfo, kBodyPartCount> table = buildTable();
  return table[static_cast<int>(part)];
}

bool bodyPartFromIndex(int index, BodyPart* part) {
  if (index < 0 || index >= kBodyPartCount) return false;
  *part = static_cast<BodyPart>(index);
  return true;
}

}  // namespace humanoid_wbc
