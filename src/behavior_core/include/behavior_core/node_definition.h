#pragma once
// The persistent part of a node: authored content saved as JSON. Shared by robot and operator.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "behavior_core/field.h"

namespace behavior_core {

// What the tree executor does with a node. The core knows roles, never concrete types.
enum class NodeRole {
  Control,    // has children; organizes leaves
  Action,     // leaf that takes time and commands the robot (simulated in dry runs)
  Condition,  // leaf that succeeds or fails at once
  Flow,       // leaf that only steers execution (goto, checkpoint); runs for real in dry runs
};

enum class ControlSemantics {
  Sequence,  // children in order
  TryCatch,  // first concurrent group is the try; the rest is a catch skipped when the try succeeds
};

const char* toString(NodeRole role);

// Special executeAfter values; any other value names an earlier leaf.
constexpr const char* kExecuteAfterPrevious = "Previous";
constexpr const char* kExecuteAfterBeginning = "Beginning";

class NodeDefinition {
 public:
  using Ptr = std::shared_ptr<NodeDefinition>;

  virtual ~NodeDefinition() = default;
  NodeDefinition(const NodeDefinition&) = delete;
  NodeDefinition& operator=(const NodeDefinition&) = delete;

  virtual NodeRole role() const = 0;
  virtual ControlSemantics controlSemantics() const { return ControlSemantics::Sequence; }
  bool isLeaf() const { return role() != NodeRole::Control; }

  // The duration a dry run gives this leaf: its `duration` or `trajectoryDuration`, else 1 s.
  virtual double nominalDuration() const;

  const std::string& typeName() const { return type_name_; }
  void setTypeName(std::string type_name) { type_name_ = std::move(type_name); }

  std::string name;
  std::string notes;
  // Leaves only: "Previous", "Beginning", or the name of an earlier leaf.
  std::string executeAfter = kExecuteAfterPrevious;

  FieldSet& fields() { return fields_; }
  const FieldSet& fields() const { return fields_; }

  // Control nodes only. A child that is a file root may appear under several parents.
  std::vector<Ptr>& children() { return children_; }
  const std::vector<Ptr>& children() const { return children_; }

  // Non-empty when this definition is the root of a file: its path relative to the behaviors root.
  const std::string& filePath() const { return file_path_; }
  void setFilePath(std::string path) { file_path_ = std::move(path); }

  // Keys a type does not know, in file order, kept as JSON text so newer files survive older tools.
  std::vector<std::pair<std::string, std::string>>& unknownFields() { return unknown_fields_; }
  const std::vector<std::pair<std::string, std::string>>& unknownFields() const { return unknown_fields_; }

 protected:
  NodeDefinition();

 private:
  std::string type_name_;
  FieldSet fields_;
  std::vector<Ptr> children_;
  std::string file_path_;
  std::vector<std::pair<std::string, std::string>> unknown_fields_;
};

// Convenience bases that fix the role; node types derive from one of these.
class ControlDefinition : public NodeDefinition {
 public:
  NodeRole role() const override { return NodeRole::Control; }
};

class LeafDefinition : public NodeDefinition {
 protected:
  LeafDefinition();
};

class ActionDefinition : public LeafDefinition {
 public:
  NodeRole role() const override { return NodeRole::Action; }
};

class ConditionDefinition : public LeafDefinition {
 public:
  NodeRole role() const override { return NodeRole::Condition; }
};

class FlowDefinition : public LeafDefinition {
 public:
  NodeRole role() const override { return NodeRole::Flow; }
};

}  // namespace behavior_core
