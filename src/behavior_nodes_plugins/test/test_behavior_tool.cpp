// behavior_tool as authors and CI run it: validate, print and dry-run the example behavior.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

const std::string kWorkspace = WORKSPACE_DIR;

struct ToolRun {
  int exit_code;
  std::string output;
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
};

ToolRun tool(const std::string& arguments) {
  std::string command = "cd " + kWorkspace + " && rosrun behavior_core behavior_tool " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

const std::string kExample = "config/behaviors/examples/DoorLike.json";

}  // namespace

TEST(BehaviorTool, ValidatesTheExample) {
  ToolRun run = tool("validate " + kExample);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output, "");
}

TEST(BehaviorTool, ValidateReportsEveryProblemWithItsLocation) {
  auto dir = std::filesystem::temp_directory_path() / "behavior_tool_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "Bad.json") << R"({"type": "Sequence", "name": "Top", "children": [
  {"type": "Wait", "name": "W", "duration": "long"},
  {"type": "Goto", "name": "G", "target": "Nowhere"},
  {"type": "Warp", "name": "X"}]})";
  std::ofstream(dir / "Syntax.json") << "{\n  \"type\": \"Wait\",,\n}";
  ToolRun run = tool("--root " + dir.string() + " validate " + (dir / "Bad.json").string() + " " +
                     (dir / "Syntax.json").string());
  EXPECT_EQ(run.exit_code, 1);
  auto lines = run.lines();
  ASSERT_EQ(lines.size(), 3u) << run.output;
  EXPECT_EQ(lines[0],
            (dir / "Bad.json").string() + ": Top/W: field 'duration': expected a number, got string \"long\"");
  EXPECT_EQ(lines[1].rfind((dir / "Bad.json").string() + ": Top/X: unknown node type 'Warp' (known types: ", 0), 0u)
      << lines[1];
  for (const char* type : {"ArmAction", "Checkpoint", "Fallback", "Goto", "Sequence", "Wait", "WalkAction"})
    EXPECT_NE(lines[1].find(type), std::string::npos) << type << " missing from " << lines[1];
  EXPECT_EQ(lines[2].rfind((dir / "Syntax.json").string() + ":2:", 0), 0u) << lines[2];
  std::filesystem::remove_all(dir);
}

TEST(BehaviorTool, PrintsAnOutlineWithLeafIndices) {
  ToolRun run = tool("print " + kExample);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("Sequence \"Lever opening\"  (examples/door/LeverOpening.json)"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("      [4] Wait \"Lever turned\"  after Previous\n"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("  [11] Wait \"Release panel\"  after Door open\n"), std::string::npos) << run.output;
}

TEST(BehaviorTool, DryRunRetriesAnInjectedFailureAndFinishes) {
  ToolRun run = tool("dry-run " + kExample + " --fail 'Lever turned:1'");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  auto lines = run.lines();
  ASSERT_FALSE(lines.empty());
  std::vector<nlohmann::json> events;
  for (const auto& line : lines) events.push_back(nlohmann::json::parse(line));
  EXPECT_EQ(events.back()["event"], "done");
  int failures = 0, gotos = 0, lever_starts = 0;
  double last_t = 0.0;
  for (const auto& event : events) {
    EXPECT_GE(event["t"].get<double>(), last_t);
    last_t = event["t"].get<double>();
    failures += event["event"] == "failure";
    gotos += event["event"] == "goto";
    lever_starts += event["event"] == "start" && event["name"] == "Lever turned";
  }
  EXPECT_EQ(failures, 1);
  EXPECT_EQ(gotos, 1);
  EXPECT_EQ(lever_starts, 2);
  // 12.3 s of nominal durations plus the failed turn (1.2), open hand, back off, reach and close (3.6).
  EXPECT_DOUBLE_EQ(events.back()["t"].get<double>(), 17.1);
}

TEST(BehaviorTool, DryRunHaltsWhenFailuresOutlastTheRetry) {
  ToolRun run = tool("dry-run " + kExample + " --fail 'Pull panel open'");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  auto last = nlohmann::json::parse(run.lines().back());
  EXPECT_EQ(last["event"], "halted");
  EXPECT_EQ(last["name"], "Pull panel open");
  EXPECT_EQ(last["leaf"], 8);
}

TEST(BehaviorTool, DryRunWithoutConcurrencyIsSlower) {
  auto endTime = [](const ToolRun& run) { return nlohmann::json::parse(run.lines().back())["t"].get<double>(); };
  ToolRun concurrent = tool("dry-run " + kExample);
  ToolRun sequential = tool("dry-run " + kExample + " --no-concurrency");
  ASSERT_EQ(concurrent.exit_code, 0);
  ASSERT_EQ(sequential.exit_code, 0);
  // Without overlap the look (0.5 s) and the release (0.8 s) add their durations.
  EXPECT_DOUBLE_EQ(endTime(concurrent), 12.3);
  EXPECT_DOUBLE_EQ(endTime(sequential), 13.6);
}

TEST(BehaviorTool, DryRunStopsAtMaxTime) {
  ToolRun run = tool("dry-run " + kExample + " --max-time 2");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_EQ(nlohmann::json::parse(run.lines().back())["event"], "timeout");
}

TEST(BehaviorTool, BadArgumentsExplainThemselves) {
  EXPECT_EQ(tool("dry-run " + kExample + " --fail 'X:-1'").exit_code, 2);
  EXPECT_EQ(tool("frobnicate " + kExample).exit_code, 2);
  ToolRun outside = tool("--root config/behaviors/examples/door validate " + kExample);
  EXPECT_EQ(outside.exit_code, 1);
  EXPECT_NE(outside.output.find("outside the behaviors root"), std::string::npos) << outside.output;
}
