#include "behavior_core/operator_authority.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace behavior_core {

namespace {
constexpr std::size_t kMaxOperatorIdLength = 64;

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.0f s", std::max(0.0, value));
  return text;
}

std::string quoted(const std::string& id) { return "'" + id + "'"; }
}  // namespace

OperatorAuthority::OperatorAuthority(AuthorityParameters parameters) : parameters_(std::move(parameters)) {
  if (!(parameters_.lease_duration > 0.0) || !std::isfinite(parameters_.lease_duration))
    parameters_.lease_duration = AuthorityParameters{}.lease_duration;
}

std::string OperatorAuthority::refusePermission(const std::string& operator_id) const {
  if (operator_id.empty())
    return "no operator id: edits must name their operator (behavior_cli --operator ID, or BEHAVIOR_OPERATOR)";
  if (operator_id.size() > kMaxOperatorIdLength)
    return "operator id is longer than " + std::to_string(kMaxOperatorIdLength) + " characters";
  for (char c : operator_id) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "operator id contains a control character";
  }
  const auto& allowed = parameters_.allowlist;
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), operator_id) == allowed.end())
    return "operator " + quoted(operator_id) + " is not on this robot's allowlist (~authority/operators)";
  return {};
}

std::string OperatorAuthority::heldByText(double now) const {
  return "the authority lease is held by " + quoted(holder_) + " (for " + seconds(now - granted_at_) + ", expires in " +
         seconds(renewed_at_ + parameters_.lease_duration - now) +
         " unless renewed); watch, or take it over with a reason";
}

void OperatorAuthority::lapseIfSilent(double now) {
  if (holder_.empty() || now - renewed_at_ <= parameters_.lease_duration) return;
  last_event_ = quoted(holder_) + "'s lease expired after " + seconds(now - renewed_at_) + " of silence";
  holder_.clear();
  ++revision_;
}

void OperatorAuthority::grant(const std::string& operator_id, double now, std::string event) {
  holder_ = operator_id;
  granted_at_ = renewed_at_ = now;
  last_event_ = std::move(event);
  ++revision_;
}

AuthorityDecision OperatorAuthority::request(const std::string& operator_id, double now) {
  lapseIfSilent(now);
  if (std::string why = refusePermission(operator_id); !why.empty()) return {false, why};
  if (holder_ == operator_id) {
    renewed_at_ = now;
    return {true, quoted(operator_id) + " already holds the authority lease; renewed"};
  }
  if (!holder_.empty()) return {false, heldByText(now)};
  grant(operator_id, now, quoted(operator_id) + " was granted the authority lease");
  return {true, last_event_};
}

AuthorityDecision OperatorAuthority::renew(const std::string& operator_id, double now) {
  lapseIfSilent(now);
  if (holder_.empty()) return {false, "nobody holds the authority lease; request it"};
  if (holder_ != operator_id) return {false, heldByText(now)};
  renewed_at_ = now;
  return {true, "renewed for " + seconds(parameters_.lease_duration)};
}

AuthorityDecision OperatorAuthority::release(const std::string& operator_id, double now) {
  lapseIfSilent(now);
  if (holder_.empty()) return {false, "nobody holds the authority lease"};
  if (holder_ != operator_id) return {false, heldByText(now)};
  holder_.clear();
  last_event_ = quoted(operator_id) + " released the authority lease";
  ++revision_;
  return {true, last_event_};
}

AuthorityDecision OperatorAuthority::takeOver(const std::string& operator_id, const std::string& reason, double now) {
  lapseIfSilent(now);
  if (std::string why = refusePermission(operator_id); !why.empty()) return {false, why};
  if (reason.find_first_not_of(" \t\r\n") == std::string::npos)
    return {false, "taking over the authority lease needs a reason (it is logged and shown to the holder)"};
  if (holder_ == operator_id) {
    renewed_at_ = now;
    return {true, quoted(operator_id) + " already holds the authority lease; renewed"};
  }
  std::string event =
      holder_.empty() ? quoted(operator_id) + " took the free authority lease: " + reason
                      : quoted(operator_id) + " took over the authority lease from " + quoted(holder_) + ": " + reason;
  grant(operator_id, now, std::move(event));
  return {true, last_event_};
}

std::string OperatorAuthority::authorizeEdit(const std::string& operator_id, double now) {
  lapseIfSilent(now);
  if (std::string why = refusePermission(operator_id); !why.empty()) return why;
  if (holder_.empty()) return "operator " + quoted(operator_id) + " does not hold the authority lease; request it";
  if (holder_ != operator_id) return heldByText(now);
  renewed_at_ = now;
  return {};
}

AuthoritySnapshot OperatorAuthority::snapshot(double now) {
  lapseIfSilent(now);
  AuthoritySnapshot state;
  state.holder = holder_;
  state.lease_duration = parameters_.lease_duration;
  state.allowlist = !parameters_.allowlist.empty();
  state.last_event = last_event_;
  if (!holder_.empty()) {
    state.held_for = now - granted_at_;
    state.expires_in = std::max(0.0, renewed_at_ + parameters_.lease_duration - now);
  }
  return state;
}

}  // namespace behavior_core
