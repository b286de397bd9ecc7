#include "contact_report.h"

#include "bullet_helpers.h"

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include <map>
#include <utility>

namespace bullet_sim {
std::vector<BodyContact> collectContacts(const btDispatcher& dispatcher, double dt,
                                         const std::function<std::string(const btCollisionObject*)>& name_of,
                                         double max_distance) {
  struct Sum {
    BodyContact contact;
    Eigen::Vector3d plain_sum = Eigen::Vector3d::Zero();  // for pairs whose points carry no force yet
  };
  std::map<std::pair<std::string, std::string>, Sum> pairs;
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = const_cast<btDispatcher&>(dispatcher).getManifoldByIndexInternal(i);
    std::string a = name_of(manifold->getBody0()), b = name_of(manifold->getBody1());
    if (b < a) std::swap(a, b);
    for (int j = 0; j < manifold->getNumContacts(); ++j) {
      const btManifoldPoint& point = manifold->getContactPoint(j);
      if (point.getDistance() > max_distance) continue;
      Sum& sum = pairs[{a, b}];
      const Eigen::Vector3d at = 0.5 * (toEigen(point.getPositionWorldOnA()) + toEigen(point.getPositionWorldOnB()));
      const double force = std::max(0.0, static_cast<double>(point.getAppliedImpulse())) / dt;
      sum.contact.point += force * at;
      sum.contact.normal_force += force;
      sum.plain_sum += at;
      ++sum.contact.points;
    }
  }
  std::vector<BodyContact> contacts;
  for (auto& [names, sum] : pairs) {
    BodyContact contact = sum.contact;
    contact.body_a = names.first;
    contact.body_b = names.second;
    contact.point = contact.normal_force > 0.0 ? Eigen::Vector3d(contact.point / contact.normal_force)
                                               : Eigen::Vector3d(sum.plain_sum / contact.points);
    contacts.push_back(contact);
  }
  return contacts;
}
}  // namespace bullet_sim
