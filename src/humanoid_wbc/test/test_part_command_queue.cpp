#include <gtest/gtest.h>

#include "humanoid_wbc/part_command_queue.h"

namespace humanoid_wbc {
namespace {

PartCommand command(const std::string& id, bool queue) {
  PartCommand c;
  c.id = id;
  c.queue = queue;
  c.mode = CommandMode::Hold;
  return c;
}

TEST(PartCommandQueue, QueuedCommandsWaitForTheRunningOne) {
  PartCommandQueue queue;
  std::vector<CommandStatusUpdate> updates;
  queue.submit(command("a", true), &updates);
  EXPECT_TRUE(updates.empty());
  ASSERT_TRUE(queue.active());
  EXPECT_EQ(queue.active()->id, "a");
  queue.markStarted();
  queue.submit(command("b", true), &updates);
  ASSERT_EQ(updates.size(), 1u);
  EXPECT_EQ(updates[0].command_id, "b");
  EXPECT_EQ(updates[0].state, CommandState::Queued);
  EXPECT_EQ(queue.active()->id, "a");
  queue.finishActive();
  ASSERT_TRUE(queue.active());
  EXPECT_EQ(queue.active()->id, "b");
  EXPECT_FALSE(queue.started());
}

TEST(PartCommandQueue, OverrideAbortsTheRunningAndQueuedCommands) {
  PartCommandQueue queue;
  std::vector<CommandStatusUpdate> updates;
  queue.submit(command("a", false), &updates);
  queue.markStarted();
  queue.submit(command("b", true), &updates);
  updates.clear();
  queue.submit(command("c", false), &updates);
  ASSERT_EQ(updates.size(), 2u);
  for (const auto& update : updates) {
    EXPECT_EQ(update.state, CommandState::Aborted);
    EXPECT_EQ(update.reason, "replaced by c");
  }
  EXPECT_EQ(queue.active()->id, "c");
  EXPECT_EQ(queue.queuedCount(), 0u);
}

TEST(PartCommandQueue, AbortByIdLeavesOthers) {
  PartCommandQueue queue;
  std::vector<CommandStatusUpdate> updates;
  queue.submit(command("a", false), &updates);
  queue.markStarted();
  queue.submit(command("b", true), &updates);
  updates.clear();
  EXPECT_FALSE(queue.abort("zzz", "stopped", &updates));
  EXPECT_TRUE(queue.abort("b", "stopped", &updates));
  ASSERT_EQ(updates.size(), 1u);
  EXPECT_EQ(updates[0].command_id, "b");
  EXPECT_EQ(queue.active()->id, "a");
  EXPECT_TRUE(queue.abort("", "stopped", &updates));
  EXPECT_FALSE(queue.active());
}

}  // namespace
}  // namespace humanoid_wbc
