// The edit log (edit_log.h): entries survive a round trip through the file, appends keep what was
// there, and malformed lines are named by file and line and skipped.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "behavior_core/edit_log.h"

using behavior_core::EditLogEntry;
using behavior_core::EditLogFile;
using behavior_core::readEditLog;

namespace {
std::string tempLog(const char* name) {
  auto path = std::filesystem::temp_directory_path() / ("edit_log_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove(path);
  return path.string();
}
}  // namespace

TEST(EditLog, EntriesRoundTripThroughTheFileAndAppendsKeepTheOldOnes) {
  const std::string path = tempLog("round_trip.jsonl");
  EditLogEntry edit;
  edit.time = 1000.5;
  edit.operator_id = "alice";
  edit.kind = "field";
  edit.node_id = 7;
  edit.node = "Grasp lever";
  edit.field = "yawDeg";
  edit.before = "-90.0";
  edit.after = "-115.0";
  edit.behavior = "door/RightPullDoor.json";
  {
    EditLogFile log(path);
    ASSERT_TRUE(log.ok());
    log.append(edit);
  }
  EditLogEntry run;
  run.time = 1010.0;
  run.kind = "run";
  run.outcome = "succeeded";
  run.behavior = "door/RightPullDoor.json";
  EditLogFile(path).append(run);

  std::vector<std::string> problems;
  auto entries = readEditLog(path, 0.0, problems);
  EXPECT_TRUE(problems.empty());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].operator_id, "alice");
  EXPECT_EQ(entries[0].node_id, 7u);
  EXPECT_EQ(entries[0].node, "Grasp lever");
  EXPECT_EQ(entries[0].before, "-90.0");
  EXPECT_EQ(entries[0].after, "-115.0");
  EXPECT_DOUBLE_EQ(entries[0].time, 1000.5);
  EXPECT_EQ(entries[1].outcome, "succeeded");
  EXPECT_EQ(readEditLog(path, 1005.0, problems).size(), 1u);  // since
}

TEST(EditLog, MalformedLinesAreNamedAndSkipped) {
  const std::string path = tempLog("malformed.jsonl");
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << R"({"time": 1, "kind": "add", "operator": "bob"})"
                      << "\n"
                      << "{not json\n"
                      << "\n"
                      << R"([1, 2])"
                      << "\n"
                      << R"({"kind": "add"})"
                      << "\n"
                      << R"({"time": 2, "kind": "remove", "nodeId": -3})"
                      << "\n";
  std::vector<std::string> problems;
  auto entries = readEditLog(path, 0.0, problems);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].node_id, 0u);  // a negative id is no id
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0], path + ":2: not JSON");
  EXPECT_EQ(problems[1], path + ":4: not a JSON object");
  EXPECT_EQ(problems[2], path + ":5: no number 'time'");
}

TEST(EditLog, AMissingFileIsAProblemNotACrash) {
  std::vector<std::string> problems;
  EXPECT_TRUE(readEditLog("/nonexistent/edit_log.jsonl", 0.0, problems).empty());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("cannot read"), std::string::npos);
}

TEST(EditLog, NoPathRecordsNothing) {
  EditLogFile log("");
  EXPECT_TRUE(log.ok());
  log.append(EditLogEntry{});
}
