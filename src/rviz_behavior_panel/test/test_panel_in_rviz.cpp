// The panel inside a real rviz under Xvfb, against a real executor: a test drives it through its test
// hooks (which click its own buttons and enter values into its generated editors) and checks each
// change on the robot side through an independent OperatorReplica.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <behavior_core/definition_fields.h>
#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>

#include <behavior_core/testing/child_process.h>
#include "panel_driver.h"
#include "rviz_behavior_panel/subtree_json.h"

using namespace behavior_core;
using behavior_core::testing::ChildProcess;
using nlohmann::json;
namespace fs = std::filesystem;
using panel_testing::PanelDriver;
using panel_testing::spinUntil;

namespace {

const char* kExecutor = "/panel_test_executor";

const char* kBehavior = R"({"type": "Sequence", "name": "Root", "children": [
  {"type": "Wait", "name": "One", "duration": 0.3},
  {"type": "Wait", "name": "Two", "duration": 0.3},
  {"type": "Checkpoint", "name": "Anchor"},
  {"type": "Sequence", "name": "Group", "children": [
    {"type": "Wait", "name": "Inner", "duration": 0.3}]},
  {"type": "Wait", "name": "Tail", "executeAfter": "Anchor", "duration": 0.3}]})";

const char* kExtra =
    R"({"type": "Sequence", "name": "Extra", "children": [{"type": "Checkpoint", "name": "Extra done"}]})";

std::string rvizConfig() {
  std::string panels;
  // Two panels in one rviz: each its own marker and gizmo topics.
  for (const char* name : {"Behavior A", "Behavior B"})
    panels += std::string("  - Class: rviz_behavior_panel/BehaviorTree\n    Name: ") + name +
              "\n    Executor: " + kExecutor + "\n    Marker Topic: /panel_test/" + (name[9] == 'A' ? "a" : "b") +
              "/markers\n    Gizmo Topic: /panel_test/" + (name[9] == 'A' ? "a" : "b") + "/gizmo\n";
  return "Panels:\n" + panels +
         "Visualization Manager:\n  Class: \"\"\n  Displays:\n    - Class: rviz/Grid\n      Name: Grid\n      Enabled: "
         "true\n"
         "  Global Options:\n    Fixed Frame: world\n"
         "Window Geometry:\n  Height: 1000\n  Width: 1600\n";
}

double numberField(const NodeState* node, const std::string& field) {
  json fields = json::parse(fieldsToJson(node->definition()));
  return fields.value(field, -1.0);
}

class PanelInRviz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle private_handle("~");
    artifacts_ = private_handle.param<std::string>("artifacts", "/tmp/rviz_behavior_panel_screenshots");
    fs::create_directories(artifacts_);
    behaviors_ = fs::temp_directory_path() / ("panel_rostest_" + std::to_string(::getpid()));
    fs::create_directories(behaviors_);
    std::ofstream(behaviors_ / "Test.json") << kBehavior;
    std::ofstream(behaviors_ / "Extra.json") << kExtra;
    std::ofstream(behaviors_ / "panel_test.rviz") << rvizConfig();

    // A display nobody else holds.
    for (int number = 90; number < 200; ++number) {
      if (fs::exists("/tmp/.X" + std::to_string(number) + "-lock")) continue;
      display_ = ":" + std::to_string(number);
      xvfb_ = std::make_unique<ChildProcess>(
          std::vector<std::string>{"Xvfb", display_, "-screen", "0", "1600x1000x24", "-nolisten", "tcp"});
      if (spinUntil([&] { return fs::exists("/tmp/.X11-unix/X" + std::to_string(number)); }, 10.0)) break;
      xvfb_.reset();
    }
    executor_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        "rosrun", "behavior_core", "behavior_executor", std::string("__name:=") + (kExecutor + 1),
        "_behaviors_dir:=" + behaviors_.string(), "_behavior:=Test.json"});
    rviz_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"rviz", "-d", (behaviors_ / "panel_test.rviz").string(), "__name:=panel_test_rviz"},
        std::vector<std::string>{"DISPLAY=" + display_, "LIBGL_ALWAYS_SOFTWARE=1", "BEHAVIOR_PANEL_TEST_HOOKS=1"});
    handle_ = std::make_unique<ros::NodeHandle>();
    registry_ = std::make_unique<PluginNodeTypeRegistry>();
    robot_ = std::make_unique<OperatorReplica>(*handle_, kExecutor, *registry_);
    a_ = std::make_unique<PanelDriver>("behavior_a");
    b_ = std::make_unique<PanelDriver>("behavior_b");
  }
  static void TearDownTestSuite() {
    a_.reset();
    b_.reset();
    robot_.reset();
    rviz_.reset();
    executor_.reset();
    xvfb_.reset();
    registry_.reset();
    fs::remove_all(behaviors_);
  }

  static BehaviorTree& tree() { return robot_->replica().tree(); }
  static const NodeState* node(const std::string& name) { return tree().findByName(name); }
  static void screenshot(const std::string& name) {
    std::string path = (fs::path(artifacts_) / name).string();
    ChildProcess shot({"import", "-display", display_, "-window", "root", path});
    EXPECT_EQ(shot.wait(20.0), 0) << "screenshot " << path;
  }
  // Both panels hold the robot's tree.
  static bool panelsReady() {
    if (!a_->connected() || !b_->connected()) return false;
    json a = a_->state(), b = b_->state();
    return a.is_object() && b.is_object() && a.value("synchronized", false) && b.value("synchronized", false);
  }
  // Later tests need what the first one brought up; without it they fail at once, not one timeout each.
  static bool ready() { return up_ && spinUntil(panelsReady, 10.0); }

  static inline bool up_ = false;
  static inline std::string artifacts_;
  static inline fs::path behaviors_;
  static inline std::string display_;
  static inline std::unique_ptr<ChildProcess> xvfb_, executor_, rviz_;
  static inline std::unique_ptr<ros::NodeHandle> handle_;
  static inline std::unique_ptr<PluginNodeTypeRegistry> registry_;
  static inline std::unique_ptr<OperatorReplica> robot_;
  static inline std::unique_ptr<PanelDriver> a_, b_;
};

TEST_F(PanelInRviz, ShowsTheLiveTreeWithFileRootsAndLeafIndices) {
  ASSERT_FALSE(display_.empty()) << "no Xvfb display could be started";
  ASSERT_TRUE(robot_->waitForSync(20.0));
  ASSERT_TRUE(spinUntil(panelsReady, 60.0)) << "rviz with the two panels did not come up";
  up_ = true;
  json state = a_->waitFor([](const json& s) { return s["rows"].size() == 7; }, 10.0);
  ASSERT_EQ(state["rows"].size(), tree().nodes().size());
  EXPECT_EQ(state["rows"][0]["label"], "Test.json");
  EXPECT_EQ(state["rows"][1]["label"], "One");
  EXPECT_EQ(state["rows"][1]["index"], "0");
  EXPECT_EQ(state["rows"][1]["status"], "next");
  EXPECT_EQ(state["rows"][5]["label"], "Inner");
  EXPECT_EQ(state["rows"][5]["index"], "3");
}

TEST_F(PanelInRviz, AddEditReorderAndAutomaticExecutionReachTheRobot) {
  ASSERT_TRUE(ready()) << "rviz, the panels or the executor are not up (see the first test)";
  // Add a node of a registered type after "One".
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "One"}})["error"], "");
  json state = a_->send({{"op", "add"}, {"type", "Wait"}});
  ASSERT_EQ(state["error"], "") << state.dump();
  ASSERT_TRUE(spinUntil([] { return node("Wait 1") != nullptr; }, 5.0)) << a_->state()["message"];
  EXPECT_EQ(node("Wait 1")->leaf.index, 1);

  // Edit a field in the inspector: a CRDT write the robot applies.
  state = a_->waitFor([](const json& s) { return s["rows"].size() == 8; }, 5.0);
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "Wait 1"}})["error"], "");
  ASSERT_EQ(a_->send({{"op", "edit"}, {"field", "duration"}, {"value", "0.7"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return numberField(node("Wait 1"), "duration") == 0.7; }, 5.0));
  state = a_->waitFor(
      [](const json& s) { return s["message"].get<std::string>().find("applied") != std::string::npos; }, 5.0);
  EXPECT_NE(state["message"].get<std::string>().find("applied by the robot: duration = 0.7"), std::string::npos)
      << state["message"];

  // Reorder: up makes it the first leaf.
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "move_up"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return node("Wait 1") && node("Wait 1")->leaf.index == 0; }, 5.0))
      << a_->state()["message"];

  // Double-clicking a leaf makes it next.
  ASSERT_EQ(a_->send({{"op", "double_click"}, {"node", "Tail"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return tree().controls().nextExecutionIndex == node("Tail")->leaf.index; }, 5.0));
  ASSERT_EQ(a_->send({{"op", "double_click"}, {"node", "Wait 1"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return tree().controls().nextExecutionIndex == 0; }, 5.0));

  // Concurrency off and on again.
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "concurrency"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return !tree().controls().concurrencyEnabled; }, 5.0));
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "concurrency"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return tree().controls().concurrencyEnabled; }, 5.0));
  // Preview on and off again (the executor halts nothing here: nothing runs).
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "preview"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return tree().controls().previewMode; }, 5.0));
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "preview"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return !tree().controls().previewMode; }, 5.0));
  // A single step starts the next leaf and nothing after it.
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "step"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return node("Wait 1")->leaf.isExecuting; }, 5.0));
  ASSERT_TRUE(spinUntil([] { return !node("Wait 1")->leaf.isExecuting; }, 5.0));
  EXPECT_EQ(tree().controls().nextExecutionIndex, 1);
  EXPECT_FALSE(node("One")->leaf.isExecuting);
  // Reset failures is a root write the robot applies (and clears).
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "reset_failures"}})["error"], "");
  state = a_->waitFor([](const json& s) { return s["message"] == "applied by the robot: reset failures"; }, 5.0);
  EXPECT_EQ(state["message"], "applied by the robot: reset failures");
  ASSERT_EQ(a_->send({{"op", "double_click"}, {"node", "Wait 1"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return tree().controls().nextExecutionIndex == 0; }, 5.0));

  // Automatic execution on, then stop.
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "auto"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return tree().controls().automaticExecution; }, 5.0));
  ASSERT_TRUE(spinUntil([] { return node("Wait 1")->leaf.isExecuting; }, 5.0));
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "stop"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return !tree().controls().automaticExecution; }, 5.0));
  a_->waitFor([](const json& s) { return !s.value("automatic", true); }, 5.0);
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "Wait 1"}})["error"], "");
  screenshot("panel_after_edits.png");
}

TEST_F(PanelInRviz, RefusedEditsShowTheRobotsReason) {
  ASSERT_TRUE(ready()) << "rviz, the panels or the executor are not up (see the first test)";
  // "Tail" waits for "Anchor": renaming Anchor would leave a dangling reference, so the robot refuses.
  ASSERT_EQ(b_->send({{"op", "select"}, {"node", "Anchor"}})["error"], "");
  ASSERT_EQ(b_->send({{"op", "edit"}, {"field", "name"}, {"value", "\"Renamed\""}})["error"], "");
  json state = b_->waitFor([](const json& s) { return s.value("refused", false); }, 5.0);
  ASSERT_TRUE(state.value("refused", false)) << state["message"];
  EXPECT_NE(state["message"].get<std::string>().find("dangling reference"), std::string::npos) << state["message"];
  EXPECT_NE(node("Anchor"), nullptr);
  screenshot("panel_refused_edit.png");

  // A structural edit refused by the executor's service: a leaf cannot take children.
  ASSERT_EQ(b_->send({{"op", "select"}, {"node", "Two"}})["error"], "");
  state = b_->send({{"op", "click"}, {"button", "indent"}});
  EXPECT_TRUE(state.value("refused", false)) << state["message"];
  EXPECT_NE(state["message"].get<std::string>().find("cannot have children"), std::string::npos) << state["message"];
}

// Both panels' replicas and the robot hold the same tree.
void expectConverged(PanelDriver& a, PanelDriver& b, BehaviorTree& tree) {
  std::string robot;
  bool converged = spinUntil(
      [&] {
        robot = rviz_behavior_panel::subtreeJson(*tree.rootDefinition());
        return a.state()["tree_json"] == robot && b.state()["tree_json"] == robot;
      },
      10.0);
  EXPECT_TRUE(converged) << "robot: " << robot << "\nA: " << a.state()["tree_json"]
                         << "\nB: " << b.state()["tree_json"];
}

TEST_F(PanelInRviz, TwoPanelsEditingConcurrentlyConverge) {
  ASSERT_TRUE(ready()) << "rviz, the panels or the executor are not up (see the first test)";
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "Two"}})["error"], "");
  ASSERT_EQ(b_->send({{"op", "select"}, {"node", "Two"}})["error"], "");
  // Both panels edit the same node without waiting for each other.
  a_->send({{"op", "edit"}, {"field", "duration"}, {"value", "1.25"}});
  b_->send({{"op", "edit"}, {"field", "notes"}, {"value", "\"from B\""}});
  a_->send({{"op", "edit"}, {"field", "executeAfter"}, {"value", "\"Beginning\""}});
  ASSERT_TRUE(spinUntil(
      [] {
        const auto& two = node("Two")->definition();
        return two.notes == "from B" && two.executeAfter == "Beginning" && numberField(node("Two"), "duration") == 1.25;
      },
      5.0));
  expectConverged(*a_, *b_, tree());
}

// The loser of a race must end with the winner's value (the replica refetches a node whose payload
// arrived while its own write was pending).
TEST_F(PanelInRviz, TwoPanelsRacingOnOneFieldConverge) {
  ASSERT_TRUE(ready()) << "rviz, the panels or the executor are not up (see the first test)";
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "One"}})["error"], "");
  ASSERT_EQ(b_->send({{"op", "select"}, {"node", "One"}})["error"], "");
  a_->send({{"op", "edit"}, {"field", "duration"}, {"value", "0.4"}});
  b_->send({{"op", "edit"}, {"field", "duration"}, {"value", "0.6"}});
  ASSERT_TRUE(spinUntil(
      [] {
        double duration = numberField(node("One"), "duration");
        return duration == 0.4 || duration == 0.6;
      },
      5.0));
  expectConverged(*a_, *b_, tree());
  // The same bug keeps a refused rename ("Anchor" -> "Renamed", above) in the refused panel.
  json state = b_->waitFor(
      [](const json& s) {
        for (const auto& row : s["rows"])
          if (row["label"] == "Renamed") return false;
        return true;
      },
      5.0);
  for (const auto& row : state["rows"]) EXPECT_NE(row["label"], "Renamed");
}

TEST_F(PanelInRviz, InsertingAFileShowsItByPath) {
  ASSERT_TRUE(ready()) << "rviz, the panels or the executor are not up (see the first test)";
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "Group"}})["error"], "");
  json state = a_->send({{"op", "insert_file"}, {"file", "Extra.json"}});
  ASSERT_FALSE(state.value("refused", true)) << state["message"];
  ASSERT_TRUE(spinUntil([] { return node("Extra done") != nullptr; }, 5.0));
  state = a_->waitFor(
      [](const json& s) {
        for (const auto& row : s["rows"])
          if (row["label"] == "Extra.json") return true;
        return false;
      },
      5.0);
  bool shown = false;
  for (const auto& row : state["rows"]) shown = shown || row["label"] == "Extra.json";
  EXPECT_TRUE(shown) << state["rows"].dump();
  EXPECT_EQ(state["rows"][0]["label"], "Test.json *");  // unsaved changes are marked

  // Dragging a row onto another control node moves it there, on the robot.
  ASSERT_EQ(a_->send({{"op", "drop"}, {"node", "Two"}, {"onto", "Group"}, {"row", 0}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return node("Two")->parent() == node("Group"); }, 5.0)) << a_->state()["message"];
  EXPECT_EQ(node("Group")->children().front().get(), node("Two"));

  // Copy and paste a subtree: the copy gets fresh names.
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "Group"}})["error"], "");
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "copy"}})["error"], "");
  state = a_->send({{"op", "click"}, {"button", "paste"}});
  ASSERT_FALSE(state.value("refused", true)) << state["message"];
  ASSERT_TRUE(spinUntil([] { return node("Group copy") && node("Inner copy"); }, 5.0)) << a_->state()["message"];
  // The robot has the copy; the panel shows it once the next snapshot reaches rviz.
  ASSERT_TRUE(spinUntil([&] { return a_->send({{"op", "select"}, {"node", "Group copy"}})["error"] == ""; }, 5.0));
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "delete"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return node("Group copy") == nullptr; }, 5.0)) << a_->state()["message"];

  // Save writes the edited tree; the mark goes away.
  state = a_->send({{"op", "click"}, {"button", "save"}});
  ASSERT_FALSE(state.value("refused", true)) << state["message"];
  std::ifstream saved(behaviors_ / "Test.json");
  std::string text((std::istreambuf_iterator<char>(saved)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"file\": \"Extra.json\""), std::string::npos) << text;
  EXPECT_NE(text.find("Wait 1"), std::string::npos) << text;
  state = a_->waitFor([](const json& s) { return s["rows"][0]["label"] == "Test.json"; }, 5.0);
  EXPECT_EQ(state["rows"][0]["label"], "Test.json");

  // Loading the saved file again gives the same tree.
  std::size_t nodes = tree().nodes().size();
  state = a_->send({{"op", "load"}, {"file", "Test.json"}});
  ASSERT_FALSE(state.value("refused", true)) << state["message"];
  ASSERT_TRUE(spinUntil(
      [&] { return robot_->replica().synchronized() && node("Wait 1") && tree().nodes().size() == nodes; }, 10.0));
  state = a_->waitFor([&](const json& s) { return s.value("synchronized", false) && s["rows"].size() == nodes; }, 10.0);
  EXPECT_EQ(state["rows"].size(), nodes);
  // The other panel sees the load too: nothing is unsaved.
  state = b_->waitFor([](const json& s) { return s["rows"].size() > 0 && s["rows"][0]["label"] == "Test.json"; }, 5.0);
  EXPECT_EQ(state["rows"][0]["label"], "Test.json");
}

TEST_F(PanelInRviz, ThePanelShowsWhoHoldsTheLeaseIsRefusedWithoutItAndTakesItBack) {
  ASSERT_TRUE(ready()) << "rviz, the panels or the executor are not up (see the first test)";
  OperatorReplica night(*handle_, kExecutor, *registry_, "night-shift");
  ASSERT_TRUE(night.waitForSync(5.0));
  std::string message;
  ASSERT_TRUE(night.takeOverAuthority("night shift starts", message)) << message;
  json state = a_->waitFor(
      [](const json& s) { return s.value("authority_text", "").find("Authority: 'night-shift'") != std::string::npos; },
      5.0);
  ASSERT_NE(state.value("authority_text", "").find("Authority: 'night-shift' (you watch)"), std::string::npos) << state;
  EXPECT_FALSE(state.value("holds_authority", true));
  spinUntil([] { return false; }, 0.5);  // rviz under Xvfb repaints a moment after the label changed
  screenshot("panel_authority_held_elsewhere.png");

  // The panel's edit is refused with the holder's name, and the robot keeps its value.
  const double before = numberField(node("Two"), "duration");
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "Two"}})["error"], "");
  ASSERT_EQ(a_->send({{"op", "edit"}, {"field", "duration"}, {"value", std::to_string(before + 3.0)}})["error"], "");
  state = a_->waitFor([](const json& s) { return s.value("refused", false); }, 5.0);
  ASSERT_TRUE(state.value("refused", false)) << state["message"];
  EXPECT_NE(state["message"].get<std::string>().find("held by 'night-shift'"), std::string::npos) << state["message"];
  spinUntil([] { return false; }, 0.3);
  EXPECT_EQ(numberField(node("Two"), "duration"), before);

  // The operator takes it back with a reason; the night shift hears it, and the panel edits again.
  state = a_->send({{"op", "take_over"}, {"reason", "day shift"}});
  ASSERT_FALSE(state.value("refused", true)) << state["message"];
  state = a_->waitFor([](const json& s) { return s.value("holds_authority", false); }, 5.0);
  EXPECT_NE(state.value("authority_text", "").find("Authority: you"), std::string::npos) << state;
  ASSERT_TRUE(spinUntil([&] { return night.authorityState().holder != "night-shift"; }, 3.0));
  EXPECT_NE(night.authorityState().last_event.find("day shift"), std::string::npos);
  ASSERT_EQ(a_->send({{"op", "edit"}, {"field", "duration"}, {"value", std::to_string(before + 1.0)}})["error"], "");
  EXPECT_TRUE(spinUntil([&] { return numberField(node("Two"), "duration") == before + 1.0; }, 5.0));
}

bool startsWith(const json& state, const std::string& prefix) {
  return state.is_object() && state["message"].get<std::string>().rfind(prefix, 0) == 0;
}

// Ctrl+Z / Ctrl+Shift+Z and the Undo / Redo buttons undo and redo this operator's own edits on the
// robot; both panels of this rviz are one operator, so they share the history.
TEST_F(PanelInRviz, UndoAndRedoTheOperatorsOwnEdits) {
  ASSERT_TRUE(ready()) << "rviz, the panels or the executor are not up (see the first test)";
  const double before = numberField(node("Tail"), "duration");
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "Tail"}})["error"], "");
  ASSERT_EQ(a_->send({{"op", "edit"}, {"field", "duration"}, {"value", "0.9"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return numberField(node("Tail"), "duration") == 0.9; }, 5.0));
  a_->waitFor([](const json& s) { return startsWith(s, "applied by the robot"); }, 5.0);

  ASSERT_EQ(a_->send({{"op", "action"}, {"name", "undo_action"}})["error"], "");
  ASSERT_TRUE(spinUntil([&] { return numberField(node("Tail"), "duration") == before; }, 5.0));
  json state = a_->waitFor([](const json& s) { return startsWith(s, "undid"); }, 5.0);
  EXPECT_NE(state["message"].get<std::string>().find("undid the write of 'duration'"), std::string::npos) << state;
  EXPECT_FALSE(state.value("refused", true));

  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "redo"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return numberField(node("Tail"), "duration") == 0.9; }, 5.0));
  a_->waitFor([](const json& s) { return startsWith(s, "redid"); }, 5.0);
  // The other panel, the same operator, undoes it again.
  ASSERT_EQ(b_->send({{"op", "action"}, {"name", "undo_action"}})["error"], "");
  ASSERT_TRUE(spinUntil([&] { return numberField(node("Tail"), "duration") == before; }, 5.0));

  // A structural edit: added, then undone with the button.
  const std::size_t nodes = tree().nodes().size();
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "Tail"}})["error"], "");
  ASSERT_EQ(a_->send({{"op", "add"}, {"type", "Checkpoint"}})["error"], "");
  ASSERT_TRUE(spinUntil([&] { return tree().nodes().size() == nodes + 1; }, 5.0)) << a_->state()["message"];
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "undo"}})["error"], "");
  ASSERT_TRUE(spinUntil([&] { return tree().nodes().size() == nodes; }, 5.0)) << a_->state()["message"];
  state = a_->waitFor([](const json& s) { return startsWith(s, "undid the add of"); }, 5.0);
  EXPECT_TRUE(startsWith(state, "undid the add of")) << state["message"];

  // A new edit ends what could be redone: Ctrl+Shift+Z is refused, and the panel says why.
  ASSERT_EQ(a_->send({{"op", "select"}, {"node", "Tail"}})["error"], "");
  ASSERT_EQ(a_->send({{"op", "edit"}, {"field", "duration"}, {"value", "0.8"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return numberField(node("Tail"), "duration") == 0.8; }, 5.0));
  a_->waitFor([](const json& s) { return startsWith(s, "applied by the robot"); }, 5.0);
  ASSERT_EQ(a_->send({{"op", "action"}, {"name", "redo_action"}})["error"], "");
  state = a_->waitFor([](const json& s) { return s.value("refused", false); }, 5.0);
  EXPECT_NE(state["message"].get<std::string>().find("nothing to redo"), std::string::npos) << state;
  EXPECT_EQ(numberField(node("Tail"), "duration"), 0.8);
  expectConverged(*a_, *b_, tree());
}

TEST_F(PanelInRviz, KillingRvizLeavesTheRobotExecuting) {
  ASSERT_TRUE(ready()) << "rviz, the panels or the executor are not up (see the first test)";
  ASSERT_EQ(a_->send({{"op", "double_click"}, {"node", "Wait 1"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return tree().controls().nextExecutionIndex == 0; }, 5.0));
  ASSERT_EQ(a_->send({{"op", "click"}, {"button", "auto"}})["error"], "");
  ASSERT_TRUE(spinUntil([] { return tree().controls().automaticExecution; }, 5.0));
  ASSERT_TRUE(spinUntil([] { return node("Wait 1")->leaf.isExecuting; }, 5.0));
  json state = a_->waitFor(
      [](const json& s) {
        for (const auto& row : s["rows"])
          if (row["status"].get<std::string>().rfind("executing", 0) == 0) return true;
        return false;
      },
      5.0);
  bool shown = false;
  for (const auto& row : state["rows"]) shown = shown || row["status"].get<std::string>().rfind("executing", 0) == 0;
  EXPECT_TRUE(shown) << "the panel shows no executing leaf: " << state["rows"].dump();
  screenshot("panel_executing.png");
  rviz_->stop(SIGKILL);
  const int leaves = static_cast<int>(tree().leaves().size());
  ASSERT_TRUE(spinUntil([&] { return tree().controls().nextExecutionIndex == leaves; }, 20.0))
      << "next index " << tree().controls().nextExecutionIndex << " of " << leaves;
  for (const NodeState* leaf : tree().leaves()) EXPECT_FALSE(leaf->leaf.hasFailed) << leaf->definition().name;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_panel_in_rviz");
  return RUN_ALL_TESTS();
}
