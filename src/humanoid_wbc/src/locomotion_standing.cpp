// Locomotion of a build without the walking generator: stand on both feet, CoM between them.
#include "humanoid_wbc/locomotion.h"

namespace humanoid_wbc {
namespace {

class StandingLocomotion : public Locomotion {
 public:
  void reset(const Eigen::Isometry3d& left, const Eigen::Isometry3d& right, const Eigen::Vector3d& com) override {
    reference_ = WalkingReference();
    reference_.sole[0] = left;
    reference_.sole[1] = right;
    reference_.com_position = com;
    reference_.com_position.head<2>() = 0.5 * (left.translation() + right.translation()).head<2>();
  }
  std::string addFootsteps(const std::vector<PlannedFootstep>&, bool) override {
    return "this controller was built without the walking pattern generator";
  }
  void stop(const std::string&) override {}
  bool isWalking() const override { return false; }
  const WalkingReference& update(const Eigen::Vector3d&, const Eigen::Vector3d&, bool) override { return reference_; }
  std::vector<FootstepEvent> takeEvents() override { return {}; }
  double plannedTimeLeft(const std::string&) const override { return -1.0; }

 private:
  WalkingReference reference_;
};

}  // namespace

std::unique_ptr<Locomotion> Locomotion::create(const ControllerParameters&) {
  return std::make_unique<StandingLocomotion>();
}

}  // namespace humanoid_wbc
