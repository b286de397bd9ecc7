#pragma once
// Mirroring a behavior left <-> right: a right-hand door opening becomes a left-hand one. Each
// field's declared MirrorRule says what happens to it (field.h): sides and names swap, y
// coordinates and roll/yaw angles change sign (a reflection across the parent frame's x-z plane),
// joint angles go through the robot's mirror table. Mirroring twice gives back the original.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "behavior_core/node_definition.h"

namespace behavior_core {

// Per robot: for each joint group ("arm", "leg", ...), the sign each joint's angle takes on the
// other side, in the group's joint order (config/robots/<robot>_mirror.yaml).
struct MirrorTable {
  std::map<std::string, std::vector<double>> joint_signs;
};

// left <-> right, Left <-> Right, LEFT <-> RIGHT where they stand as words or camel-case parts
// ("left_palm_frame", "GraspLeftLever"), never inside other words ("upright", "Bright").
std::string swapSides(const std::string& text);

// Mirrors one value of a field with this spec. Returns an error naming the problem (a joint
// group the table lacks, a list of the wrong length), leaving value unchanged.
std::string mirrorValue(const FieldSpec& spec, const MirrorTable& table, nlohmann::ordered_json& value);

// Mirrors a definition and the descendants defined in the same file; children that are the root
// of another file are kept as they are (their paths go to kept_files, when given). All or nothing:
// on error (which names the node and the field) every definition is as it was.
std::string mirrorSubtree(NodeDefinition& root, const MirrorTable& table,
                          std::vector<std::string>* kept_files = nullptr);

}  // namespace behavior_core
