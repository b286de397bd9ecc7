// Locomotion with the walking pattern generator and the balance stabilizer.
#include "humanoid_wbc/balance_stabilizer.h"
#include "humanoid_wbc/locomotion.h"

namespace humanoid_wbc {
namespace {

class WalkingLocomotion : public Locomotion {
 public:
  explicit WalkingLocomotion(const ControllerParameters& p)
      : generator_(p.walking, p.control_period), stabilizer_(p.balance, p.walking, p.control_period) {}

  void reset(const Eigen::Isometry3d& left, const Eigen::Isometry3d& right, const Eigen::Vector3d& com) override {
    generator_.reset(left, right, com);
    stabilizer_.reset();
  }
  std::string addFootsteps(const std::vector<PlannedFootstep>& steps, bool override_queue) override {
    return generator_.addFootsteps(steps, override_queue);
  }
  void stop(const std::string& reason) override { generator_.stop(reason); }
  bool isWalking() const override { return generator_.isWalking(); }
  const WalkingReference& update(const Eigen::Vector3d& com, const Eigen::Vector3d& com_velocity,
                                 bool balance) override {
    reference_ = generator_.update();
    if (balance) {
      const BalanceStabilizerOutput& output = stabilizer_.update(reference_, com, com_velocity);
      reference_.com_position.head<2>() = output.com_position.head<2>();
    }
    return reference_;
  }
  std::vector<FootstepEvent> takeEvents() override { return generator_.takeEvents(); }
  double plannedTimeLeft(const std::string& command_id) const override {
    return generator_.plannedTimeLeft(command_id);
  }

 private:
  WalkingPatternGenerator generator_;
  BalanceStabilizer stabilizer_;
  WalkingReference reference_;
};

}  // namespace

std::unique_ptr<Locomotion> Locomotion::create(const ControllerParameters& parameters) {
  return std::make_unique<WalkingLocomotion>(parameters);
}

}  // namespace humanoid_wbc
