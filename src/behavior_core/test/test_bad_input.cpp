// Bad input gets a clear error naming the problem and where it is, and loses nothing.
#include <gtest/gtest.h>

#include <behavior_core/behavior_files.h>
#include <behavior_core/behavior_tree.h>

#include "temp_behaviors_root.h"
#include "test_node_types.h"

using namespace behavior_core;

namespace {

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override { test_support::registerTestTypes(registry); }

  std::vector<std::string> problemsOf(const std::string& text) {
    root.write("Bad.json", text);
    BehaviorFiles files(root.path(), registry);
    LoadResult loaded = files.load(root.path() / "Bad.json");
    EXPECT_FALSE(loaded.ok());
    EXPECT_EQ(loaded.root, nullptr);
    std::vector<std::string> lines;
    for (const auto& problem : loaded.problems) lines.push_back(problem.format());
    return lines;
  }
  std::string file() const { return (root.path() / "Bad.json").string(); }

  StaticNodeTypeRegistry registry;
  test_support::TempBehaviorsRoot root;
};

const char* kReachFields = R"("x": 0.1, "yawDeg": 0.0, "trajectoryDuration": 1.0, "side": "left")";

}  // namespace

TEST_F(BadInput, MalformedJsonReportsLineAndColumn) {
  auto problems = problemsOf("{\n  \"type\": \"Sequence\",\n  \"name\": \"A\"\n  \"children\": []\n}\n");
  ASSERT_EQ(problems.size(), 1u);
  // The column is where the parser stopped: the end of the unexpected token.
  EXPECT_EQ(problems[0], file() + ":4:12: syntax error while parsing object - unexpected string literal; expected '}'");
  EXPECT_NE(problems[0].find("syntax error"), std::string::npos) << problems[0];
}

TEST_F(BadInput, TruncatedJsonIsASyntaxError) {
  auto problems = problemsOf("{\"type\": \"Sequence\", \"name\": \"A\", \"chil");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind(file() + ":1:", 0), 0u) << problems[0];
}

TEST_F(BadInput, UnknownTypeListsTheKnownTypes) {
  auto problems =
      problemsOf(R"({"type": "Sequence", "name": "Top", "children": [{"type": "Teleport", "name": "Beam"}]})");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            file() + ": Top/Beam: unknown node type 'Teleport' (known types: Fallback, Jump, Reach, Sequence)");
}

TEST_F(BadInput, MissingAndIllTypedFieldsAreEachNamed) {
  auto problems = problemsOf(R"({"type": "Sequence", "name": "Top", "children": [
      {"type": "Reach", "name": "R", "x": "near", "yawDeg": 0.0, "side": "up"}]})");
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0], file() + ": Top/R: field 'x': expected a number, got string \"near\"");
  EXPECT_EQ(problems[1], file() + ": Top/R: missing field 'trajectoryDuration'");
  EXPECT_EQ(problems[2], file() + ": Top/R: field 'side': 'up' is not one of: left, right");
}

TEST_F(BadInput, MissingTypeAndNonObjectNodes) {
  auto problems = problemsOf(R"({"type": "Sequence", "name": "Top", "children": [{"name": "NoType"}, 42]})");
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], file() + ": Top/NoType: missing field 'type'");
  EXPECT_EQ(problems[1], file() + ": Top/#1: a node must be a JSON object, got number");
}

TEST_F(BadInput, LeavesCannotHaveChildren) {
  auto problems = problemsOf(std::string(R"({"type": "Reach", "name": "R", )") + kReachFields + R"(, "children": []})");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], file() + ": R: a Reach node is a leaf and cannot have children");
}

TEST_F(BadInput, ExecuteAfterMustNameAnEarlierLeaf) {
  auto problems = problemsOf(std::string(R"({"type": "Sequence", "name": "Top", "children": [
      {"type": "Reach", "name": "First", "executeAfter": "Later", )") +
                             kReachFields + R"(},
      {"type": "Reach", "name": "Later", )" +
                             kReachFields + "}]}");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], file() + ": Top/First: executeAfter 'Later' names no earlier leaf");
}

TEST_F(BadInput, NodeReferencesMustNameANode) {
  auto problems = problemsOf(R"({"type": "Sequence", "name": "Top", "children": [
      {"type": "Jump", "name": "Retry", "target": "Nowhere"}]})");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], file() + ": Top/Retry: field 'target': no node named 'Nowhere'");
}

TEST_F(BadInput, DuplicateNamesAreAnErrorOnlyWhereReferenced) {
  std::string twins = std::string(R"({"type": "Reach", "name": "Twin", )") + kReachFields + "}";
  auto problems = problemsOf(R"({"type": "Sequence", "name": "Top", "children": [)" + twins + ", " + twins +
                             R"(, {"type": "Jump", "name": "Again", "target": "Twin"}]})");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], file() + ": Top/Again: field 'target': 'Twin' is ambiguous: 2 nodes have that name");

  root.write("Ok.json", R"({"type": "Sequence", "name": "Top", "children": [)" + twins + ", " + twins + "]}");
  BehaviorFiles files(root.path(), registry);
  EXPECT_TRUE(files.loadRelative("Ok.json").ok());
}

TEST_F(BadInput, LoadOutsideTheRootIsRefused) {
  BehaviorFiles files(root.path(), registry);
  LoadResult loaded = files.load("/etc/hostname");
  ASSERT_EQ(loaded.problems.size(), 1u);
  EXPECT_NE(loaded.problems[0].message.find("is outside the behaviors root"), std::string::npos);
  EXPECT_FALSE(files.loadRelative("/etc/hostname").ok());
  EXPECT_FALSE(files.loadRelative("../x.json").ok());
}

TEST_F(BadInput, AFailedLoadLeavesTheLoadedTreeAndFilesUntouched) {
  const std::string good =
      std::string(R"({"type": "Sequence", "name": "Good", "children": [{"type": "Reach", "name": "R", )") +
      kReachFields + "}]}";
  root.write("Good.json", good);
  root.write("Broken.json", R"({"type": "Sequence", "name": "Broken", "children": [{"type": "Nope"}]})");
  BehaviorFiles files(root.path(), registry);
  LoadResult first = files.loadRelative("Good.json");
  ASSERT_TRUE(first.ok());
  BehaviorTree tree(first.root);
  NodeId leaf_id = tree.leaves()[0]->id();

  LoadResult second = files.loadRelative("Broken.json");
  ASSERT_FALSE(second.ok());
  if (second.ok()) tree.reset(second.root);  // what a caller does only on success
  EXPECT_EQ(tree.root()->definition().name, "Good");
  EXPECT_EQ(tree.leaves()[0]->id(), leaf_id);
  EXPECT_EQ(root.read("Good.json"), good);
  EXPECT_EQ(root.read("Broken.json"), R"({"type": "Sequence", "name": "Broken", "children": [{"type": "Nope"}]})");
}

TEST_F(BadInput, FileReferenceWithExtraKeysOrBadPath) {
  auto problems = problemsOf(
      R"({"type": "Sequence", "name": "Top", "children": [{"file": "x.json", "name": "X"}, {"file": 3}, {"file": "/abs.json"}]})");
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0], file() + ": Top/X: a file reference holds only \"file\"");
  EXPECT_EQ(problems[1], file() + ": Top/#1: \"file\" must be a path relative to the behaviors root");
  EXPECT_EQ(problems[2], file() + ": Top/#2: file reference '/abs.json' must be a path relative to the behaviors root");
}

TEST_F(BadInput, NumbersTooLargeForADoubleAreRefused) {
  // Found by the fuzzer: nlohmann reports this as out_of_range, not as a parse error.
  auto problems = problemsOf(" 198.83e3398.83");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("number overflow"), std::string::npos) << problems[0];
}
