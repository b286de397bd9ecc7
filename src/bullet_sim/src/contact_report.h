// Reads Bullet's contact manifolds after a step into one BodyContact per touching pair of bodies.
#pragma once

#include "bullet_sim/physics_world.h"

#include <functional>
#include <string>
#include <vector>

class btCollisionObject;
class btDispatcher;

namespace bullet_sim {
// `name_of` names a collision object; pairs are keyed by the names, so the several colliders of
// one body (a door frame's posts and wall) sum into one entry. Points farther apart than
// `max_distance` (kept in Bullet's cache but not touching) are left out.
std::vector<BodyContact> collectContacts(const btDispatcher& dispatcher, double dt,
                                         const std::function<std::string(const btCollisionObject*)>& name_of,
                                         double max_distance = 0.001);
}  // namespace bullet_sim
