// The authority lease (operator_authority.h): one operator edits at a time, others are told who.
#include <gtest/gtest.h>

#include "behavior_core/operator_authority.h"

using behavior_core::AuthorityParameters;
using behavior_core::OperatorAuthority;

namespace {
OperatorAuthority leaseOf(double duration, std::vector<std::string> allowlist = {}) {
  AuthorityParameters parameters;
  parameters.lease_duration = duration;
  parameters.allowlist = std::move(allowlist);
  return OperatorAuthority(parameters);
}
}  // namespace

TEST(OperatorAuthority, NobodyMayEditBeforeAskingAndTheFirstToAskGetsIt) {
  auto authority = leaseOf(30.0);
  EXPECT_NE(authority.authorizeEdit("alice", 0.0), "");
  EXPECT_TRUE(authority.request("alice", 1.0).granted);
  EXPECT_EQ(authority.authorizeEdit("alice", 2.0), "");
  EXPECT_EQ(authority.snapshot(2.0).holder, "alice");
}

TEST(OperatorAuthority, OthersAreRefusedWithTheHoldersName) {
  auto authority = leaseOf(30.0);
  authority.request("alice", 0.0);
  auto refused = authority.request("bob", 5.0);
  EXPECT_FALSE(refused.granted);
  EXPECT_NE(refused.message.find("held by 'alice'"), std::string::npos) << refused.message;
  std::string edit = authority.authorizeEdit("bob", 5.0);
  EXPECT_NE(edit.find("held by 'alice'"), std::string::npos) << edit;
  EXPECT_FALSE(authority.renew("bob", 5.0).granted);
  EXPECT_FALSE(authority.release("bob", 5.0).granted);
  EXPECT_EQ(authority.snapshot(5.0).holder, "alice");
}

TEST(OperatorAuthority, ASilentHolderLosesTheLeaseAndRenewalsOrEditsKeepIt) {
  auto authority = leaseOf(10.0);
  authority.request("alice", 0.0);
  EXPECT_TRUE(authority.renew("alice", 8.0).granted);
  EXPECT_EQ(authority.authorizeEdit("alice", 16.0), "");  // an accepted edit renews
  EXPECT_EQ(authority.snapshot(25.0).holder, "alice");
  EXPECT_NEAR(authority.snapshot(25.0).expires_in, 1.0, 1e-9);
  auto lapsed = authority.snapshot(26.5);
  EXPECT_EQ(lapsed.holder, "");
  EXPECT_NE(lapsed.last_event.find("expired"), std::string::npos) << lapsed.last_event;
  EXPECT_NE(authority.authorizeEdit("alice", 26.5), "");
  EXPECT_TRUE(authority.request("bob", 27.0).granted);
}

TEST(OperatorAuthority, TakingOverNeedsAReasonAndTheOldHolderIsThenRefused) {
  auto authority = leaseOf(30.0);
  authority.request("alice", 0.0);
  EXPECT_FALSE(authority.takeOver("bob", "  ", 1.0).granted);
  EXPECT_EQ(authority.snapshot(1.0).holder, "alice");
  auto taken = authority.takeOver("bob", "alice's laptop froze", 2.0);
  ASSERT_TRUE(taken.granted);
  EXPECT_EQ(taken.message, "'bob' took over the authority lease from 'alice': alice's laptop froze");
  EXPECT_EQ(authority.snapshot(2.0).last_event, taken.message);
  EXPECT_NE(authority.authorizeEdit("alice", 3.0).find("held by 'bob'"), std::string::npos);
  EXPECT_EQ(authority.authorizeEdit("bob", 3.0), "");
}

TEST(OperatorAuthority, ReleasedLeaseIsFreeForTheNext) {
  auto authority = leaseOf(30.0);
  unsigned before = authority.revision();
  authority.request("alice", 0.0);
  EXPECT_GT(authority.revision(), before);
  EXPECT_TRUE(authority.release("alice", 1.0).granted);
  EXPECT_EQ(authority.snapshot(1.0).holder, "");
  EXPECT_NE(authority.authorizeEdit("alice", 1.0), "");
  EXPECT_TRUE(authority.request("bob", 2.0).granted);
}

TEST(OperatorAuthority, AnAllowlistClosesTheRobotToUnknownIds) {
  auto authority = leaseOf(30.0, {"alice", "bob"});
  EXPECT_TRUE(authority.snapshot(0.0).allowlist);
  auto stranger = authority.request("mallory", 0.0);
  EXPECT_FALSE(stranger.granted);
  EXPECT_NE(stranger.message.find("not on this robot's allowlist"), std::string::npos) << stranger.message;
  EXPECT_FALSE(authority.takeOver("mallory", "because", 0.0).granted);
  EXPECT_NE(authority.authorizeEdit("mallory", 0.0).find("allowlist"), std::string::npos);
  EXPECT_TRUE(authority.request("bob", 0.0).granted);
}

TEST(OperatorAuthority, MalformedIdsAreRefusedWithWhy) {
  auto authority = leaseOf(30.0);
  EXPECT_NE(authority.request("", 0.0).message.find("no operator id"), std::string::npos);
  EXPECT_NE(authority.request(std::string(65, 'a'), 0.0).message.find("longer than 64"), std::string::npos);
  EXPECT_NE(authority.request("al\nice", 0.0).message.find("control character"), std::string::npos);
  EXPECT_EQ(authority.snapshot(0.0).holder, "");
}

TEST(OperatorAuthority, ANonsenseLeaseDurationFallsBackToTheDefault) {
  auto authority = leaseOf(-1.0);
  EXPECT_DOUBLE_EQ(authority.snapshot(0.0).lease_duration, AuthorityParameters{}.lease_duration);
}
