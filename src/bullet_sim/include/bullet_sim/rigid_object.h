// What a world-file object of a simple type (box, ball, bottle, cup, cylinder, capsule, person,
// table, bin) is made of: shapes, mass and contact properties. Pure data, no physics engine, so
// the catalogue of types can be read and tested on its own. Doors are articulated: see door.h.
#pragma once

#include "bullet_sim/shapes.h"
#include "bullet_sim/world_description.h"

#include <string>
#include <vector>

namespace bullet_sim {
struct RigidObjectSpec {
  std::vector<VisualPart> parts;                             // relative to the object frame; instance field unused (0)
  double mass = 0.0;                                         // kg; 0 = static
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // in the object frame
  double friction = 0.6;
  double rolling_friction = 0.0;  // m (Bullet's rolling resistance arm); balls roll, then stop
  double restitution = 0.0;
  std::string class_name;  // detector class, empty = never detected
};

// Object frames: ball and box at their center; bottle, cup, cylinder, table, bin and person on
// the floor (or table) at the middle of their footprint. Throws std::runtime_error for unknown types.
RigidObjectSpec makeRigidObjectSpec(const ObjectDescription& object);

// Named colors used by the world files (yellow, blue, red, green, white, black, grey, brown,
// orange); an object may also give color.r/g/b in 0..1.
Color objectColor(const ObjectDescription& object, const Color& fallback);
}  // namespace bullet_sim
