#pragma once
// The robot's authority lease: ROS 1 has no authentication, so the executor accepts structural
// edits, field writes, loads and saves from one operator at a time, the one holding this lease.
// An operator asks for it, renews it (an accepted edit renews it too), releases it, or takes it
// over from another with a reason; a holder that goes silent for lease_duration loses it. An
// allowlist of operator ids closes the robot to unknown clients. Times are seconds on any
// monotonic clock the caller chooses (the executor uses wall time: silence is a wall-clock thing).

#include <string>
#include <vector>

namespace behavior_core {

struct AuthorityParameters {
  double lease_duration = 30.0;        // s from the last renewal or accepted edit
  std::vector<std::string> allowlist;  // operator ids that may hold the lease; empty: any id
};

struct AuthorityDecision {
  bool granted = false;
  std::string message;  // what happened, or why not (naming the holder)
};

struct AuthoritySnapshot {
  std::string holder;  // "" when nobody holds it
  double held_for = 0.0;
  double expires_in = 0.0;
  double lease_duration = 0.0;
  bool allowlist = false;
  std::string last_event;
};

class OperatorAuthority {
 public:
  explicit OperatorAuthority(AuthorityParameters parameters);

  // Granted when nobody holds the lease or the operator already does (then it is a renewal).
  AuthorityDecision request(const std::string& operator_id, double now);
  AuthorityDecision renew(const std::string& operator_id, double now);
  AuthorityDecision release(const std::string& operator_id, double now);
  // Granted to any permitted operator with a non-empty reason, even while another holds it.
  AuthorityDecision takeOver(const std::string& operator_id, const std::string& reason, double now);

  // "" when this operator may edit now (and the lease is renewed), else why not.
  std::string authorizeEdit(const std::string& operator_id, double now);

  AuthoritySnapshot snapshot(double now);
  // Bumped on every change of holder, so a publisher knows when to tell everyone.
  unsigned revision() const { return revision_; }

 private:
  // "" when the id is well formed and permitted to hold the lease, else why not.
  std::string refusePermission(const std::string& operator_id) const;
  std::string heldByText(double now) const;
  void lapseIfSilent(double now);
  void grant(const std::string& operator_id, double now, std::string event);

  AuthorityParameters parameters_;
  std::string holder_;
  double granted_at_ = 0.0;
  double renewed_at_ = 0.0;
  std::string last_event_;
  unsigned revision_ = 0;
};

}  // namespace behavior_core
