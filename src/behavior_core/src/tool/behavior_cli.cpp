// behavior_cli: an operator replica on the command line. Every command that the robot refuses exits
// non-zero with the robot's reason.
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <ros/ros.h>

#include <nlohmann/json.hpp>

#include "behavior_core/authoring_report.h"
#include "behavior_core/definition_fields.h"
#include "behavior_core/plugin_node_type_registry.h"
#include "behavior_core/ros/operator_replica.h"
#include "behavior_core/tree_outline.h"
#include "replay_command.h"

using namespace behavior_core;
using nlohmann::ordered_json;

namespace {

constexpr double kSyncTimeout = 5.0;
constexpr double kApplyTimeout = 3.0;

int usage() {
  std::cerr << "usage: behavior_cli [--executor NAME] [--operator ID] COMMAND\n"
               "  status | tree | get NODE | watch [SECONDS]\n"
               "  auto on|off | step | next INDEX | reset-failures | concurrency on|off\n"
               "  preview on|off   (actions move the kinematic preview's ghost; the robot holds still)\n"
               "  set NODE FIELD VALUE | add PARENT INDEX JSON|FILE | remove NODE | move NODE PARENT INDEX\n"
               "  mirror NODE   (left <-> right, the robot's ~mirror_node)\n"
               "  undo | redo   (your own last edit, shared by all your CLIs and panels)\n"
               "  load FILE | save [NODE] | list | validate JSON|FILE\n"
               "  authority [status | request | release | take-over REASON...]\n"
               "  authoring-report [--since T]   (T: seconds since the epoch, or 90s, 30m, 2h, 1d ago)\n"
               "  replay BAG [--rate R] [--start T] [--paused] [--ns NS] | replay-control [--ns NS] ACTION\n"
               "NODE is a node id or name; VALUE is JSON (bare text is taken as a string).\n"
               "Edits need the robot's authority lease; the CLI asks for it when it is free. ID defaults to\n"
               "$BEHAVIOR_OPERATOR, else user@host.\n";
  return 2;
}

int fail(const std::string& message) {
  std::cerr << "error: " << message << "\n";
  return 1;
}

bool parseOnOff(const std::string& text, std::string& json) {
  if (text == "on")
    json = "true";
  else if (text == "off")
    json = "false";
  else
    return false;
  return true;
}

ordered_json statusJson(sync::ReplicaTree& replica) {
  const auto& tree = replica.tree();
  ordered_json status;
  status["behavior"] = replica.behaviorFile();
  status["automaticExecution"] = tree.controls().automaticExecution;
  status["nextIndex"] = tree.controls().nextExecutionIndex;
  status["concurrencyEnabled"] = tree.controls().concurrencyEnabled;
  status["previewMode"] = tree.controls().previewMode;
  status["leaves"] = ordered_json::array();
  for (const NodeState* leaf : tree.leaves()) {
    ordered_json entry;
    entry["index"] = leaf->leaf.index;
    entry["id"] = leaf->id();
    entry["name"] = leaf->definition().name;
    entry["type"] = leaf->definition().typeName();
    entry["isNext"] = leaf->leaf.isNextForExecution;
    entry["canExecute"] = leaf->leaf.canExecute;
    if (!leaf->leaf.canExecute) entry["cannotExecuteReason"] = leaf->leaf.cannotExecuteReason;
    entry["isExecuting"] = leaf->leaf.isExecuting;
    entry["hasFailed"] = leaf->leaf.hasFailed;
    status["leaves"].push_back(std::move(entry));
  }
  return status;
}

ordered_json definitionJson(const NodeState& node) {
  ordered_json json;
  json["id"] = node.id();
  json["type"] = node.definition().typeName();
  writeFields(node.definition(), json);
  if (!node.definition().filePath().empty()) json["file"] = node.definition().filePath();
  if (!node.isLeaf()) {
    json["children"] = ordered_json::array();
    for (const auto& child : node.children()) json["children"].push_back(child->definition().name);
  }
  return json;
}

ordered_json authorityJson(const OperatorReplica& replica) {
  const auto& state = replica.authorityState();
  ordered_json json;
  json["holder"] = state.holder;
  json["you"] = replica.operatorId();
  json["youHoldIt"] = !state.holder.empty() && state.holder == replica.operatorId();
  json["heldFor"] = state.held_for;
  json["expiresIn"] = state.expires_in;
  json["leaseDuration"] = state.lease_duration;
  json["allowlist"] = state.allowlist;
  json["lastEvent"] = state.last_event;
  return json;
}

// behavior_cli authority [status | request | release | take-over REASON...]
int authority(OperatorReplica& replica, const std::vector<std::string>& args) {
  const std::string action = args.size() > 1 ? args[1] : "status";
  std::string reason, message;
  for (std::size_t i = 2; i < args.size(); ++i) reason += (reason.empty() ? "" : " ") + args[i];
  bool ok = false;
  if (action == "status" && args.size() <= 2)
    ok = replica.queryAuthority(message);
  else if (action == "request" && args.size() == 2)
    ok = replica.requestAuthority(message);
  else if (action == "release" && args.size() == 2)
    ok = replica.releaseAuthority(message);
  else if (action == "take-over")
    ok = replica.takeOverAuthority(reason, message);
  else
    return usage();
  if (!ok) return fail(message);
  if (action == "status")
    std::cout << authorityJson(replica).dump(2) << "\n";
  else
    std::cout << message << "\n";
  return 0;
}

// "1797000000" (s since the epoch), or "90s", "30m", "2h", "1d": that long before now. False if neither.
bool parseSince(const std::string& text, double& since) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !(value >= 0.0)) return false;
  const std::string unit(end);
  const std::map<std::string, double> seconds{{"", 0.0}, {"s", 1.0}, {"m", 60.0}, {"h", 3600.0}, {"d", 86400.0}};
  auto found = seconds.find(unit);
  if (found == seconds.end()) return false;
  since = found->second == 0.0 ? value : ros::WallTime::now().toSec() - value * found->second;
  return true;
}

// behavior_cli authoring-report [--since T]: from the robot's edit log, wherever the robot is.
int authoringReport(OperatorReplica& replica, const std::vector<std::string>& args) {
  double since = 0.0;
  if (args.size() == 3 && args[1] == "--since") {
    if (!parseSince(args[2], since)) return fail("--since expects seconds since the epoch or 90s, 30m, 2h, 1d");
  } else if (args.size() != 1) {
    return usage();
  }
  std::vector<std::string> lines;
  std::string message;
  if (!replica.editLog(since, lines, message)) return fail(message);
  if (!message.empty()) std::cerr << message << "\n";
  std::vector<EditLogEntry> entries;
  for (const auto& line : lines) {
    EditLogEntry entry;
    if (parseJsonLine(line, entry).empty()) entries.push_back(std::move(entry));
  }
  std::cout << formatAuthoringReport(makeAuthoringReport(entries));
  return 0;
}

// One line per change of a leaf's status or of the root fields.
int watch(OperatorReplica& replica, double seconds) {
  std::map<NodeId, std::string> last;
  std::string last_root;
  replica.setSnapshotCallback([&] {
    auto& tree = replica.replica().tree();
    ordered_json root{{"automaticExecution", tree.controls().automaticExecution},
                      {"nextIndex", tree.controls().nextExecutionIndex}};
    if (root.dump() != last_root) {
      std::cout << ordered_json{{"t", ros::Time::now().toSec()}, {"root", root}}.dump() << std::endl;
      last_root = root.dump();
    }
    for (const NodeState* leaf : tree.leaves()) {
      ordered_json state{{"isNext", leaf->leaf.isNextForExecution},
                         {"isExecuting", leaf->leaf.isExecuting},
                         {"hasFailed", leaf->leaf.hasFailed},
                         {"canExecute", leaf->leaf.canExecute}};
      std::string text = state.dump();
      if (last[leaf->id()] == text) continue;
      last[leaf->id()] = text;
      std::cout << ordered_json{{"t", ros::Time::now().toSec()},
                                {"leaf", leaf->leaf.index},
                                {"name", leaf->definition().name},
                                {"state", state}}
                       .dump()
                << std::endl;
    }
  });
  ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds > 0 ? seconds : 1e9);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "behavior_cli", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string executor = "/behavior_executor";
  std::string operator_id;
  while (args.size() >= 2 && (args[0] == "--executor" || args[0] == "--operator")) {
    (args[0] == "--executor" ? executor : operator_id) = args[1];
    args.erase(args.begin(), args.begin() + 2);
  }
  if (args.empty()) return usage();
  const std::string command = args[0];
  if (command == "replay" || command == "replay-control") return replayCommand(args);
  auto arg = [&](std::size_t i) -> const std::string& {
    static const std::string none;
    return i < args.size() ? args[i] : none;
  };

  ros::NodeHandle node_handle;
  PluginNodeTypeRegistry registry;
  OperatorReplica replica(node_handle, executor, registry, operator_id);
  auto& tree = replica.replica().tree();

  // Commands that need no replica.
  std::string message;
  if (command == "load" && args.size() == 2) {
    bool ok = replica.load(arg(1), message);
    std::cout << message << "\n";
    return ok ? 0 : 1;
  }
  if (command == "authority") return authority(replica, args);
  if ((command == "undo" || command == "redo") && args.size() == 1) {
    auto reply = replica.undo(command == "redo");
    if (!reply.success) return fail(reply.message);
    std::cout << reply.message << "\n";
    return 0;
  }
  if (command == "authoring-report") return authoringReport(replica, args);
  if (command == "list") {
    std::vector<std::string> files;
    if (!replica.listBehaviors(files, message)) return fail(message);
    for (const auto& file : files) std::cout << file << "\n";
    return 0;
  }
  if (command == "validate" && args.size() == 2) {
    std::vector<std::string> problems;
    bool is_json = !arg(1).empty() && arg(1)[0] == '{';
    bool ok = replica.validate(is_json ? arg(1) : "", is_json ? "" : arg(1), problems, message);
    for (const auto& problem : problems) std::cout << problem << "\n";
    if (!message.empty()) std::cerr << message << "\n";
    return ok ? 0 : 1;
  }

  if (!replica.waitForSync(kSyncTimeout))
    return fail("no complete tree from " + executor + " within " + std::to_string(kSyncTimeout) +
                " s (is it running?)");
  auto node = [&](const std::string& text) -> NodeState* { return replica.replica().findNode(text); };
  auto applied = [&](const std::string& local_error) {
    if (!local_error.empty()) return fail(local_error);
    auto reasons = replica.waitForApplied(kApplyTimeout);
    for (const auto& reason : reasons) std::cerr << "refused: " << reason << "\n";
    return reasons.empty() ? 0 : 1;
  };

  if (command == "status") {
    ordered_json status = statusJson(replica.replica());
    if (replica.queryAuthority(message)) status["authority"] = authorityJson(replica);
    std::cout << status.dump(2) << "\n";
    return 0;
  }
  if (command == "tree") {
    std::cout << formatOutline(tree);
    return 0;
  }
  if (command == "watch") return watch(replica, args.size() > 1 ? std::atof(arg(1).c_str()) : 0.0);
  if (command == "get" && args.size() == 2) {
    NodeState* found = node(arg(1));
    if (!found) return fail("no node with id or name '" + arg(1) + "'");
    std::cout << definitionJson(*found).dump(2) << "\n";
    return 0;
  }
  std::string flag;
  if (command == "auto" && parseOnOff(arg(1), flag))
    return applied(replica.setRootField(sync::RootField::AutomaticExecution, flag));
  if (command == "preview" && parseOnOff(arg(1), flag))
    return applied(replica.setRootField(sync::RootField::PreviewMode, flag));
  if (command == "concurrency" && parseOnOff(arg(1), flag))
    return applied(replica.setRootField(sync::RootField::ConcurrencyEnabled, flag));
  if (command == "step") return applied(replica.setRootField(sync::RootField::ManualStepRequested, "true"));
  if (command == "reset-failures") return applied(replica.setRootField(sync::RootField::ResetFailures, "true"));
  if (command == "next" && args.size() == 2) {
    const std::string& index = arg(1);
    if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos)
      return fail("next expects a leaf index");
    if (std::stoul(index) > tree.leaves().size())
      return fail("index " + index + " is out of range 0.." + std::to_string(tree.leaves().size()));
    return applied(replica.setRootField(sync::RootField::NextExecutionIndex, index));
  }
  if (command == "set" && args.size() == 4) {
    NodeState* found = node(arg(1));
    if (!found) return fail("no node with id or name '" + arg(1) + "'");
    std::string value = arg(3);
    if (ordered_json::parse(value, nullptr, false).is_discarded()) value = ordered_json(value).dump();
    return applied(replica.setField(found->id(), arg(2), value));
  }
  if (command == "add" && args.size() == 4) {
    NodeState* parent = node(arg(1));
    if (!parent) return fail("no node with id or name '" + arg(1) + "'");
    bool is_json = !arg(3).empty() && arg(3)[0] == '{';
    NodeId added = 0;
    bool ok = replica.add(parent->id(), std::atoi(arg(2).c_str()), is_json ? arg(3) : "", is_json ? "" : arg(3),
                          message, &added);
    if (!ok) return fail(message);
    std::cout << message << "\n";
    return 0;
  }
  if (command == "remove" && args.size() == 2) {
    NodeState* found = node(arg(1));
    if (!found) return fail("no node with id or name '" + arg(1) + "'");
    if (!replica.remove(found->id(), message)) return fail(message);
    std::cout << message << "\n";
    return 0;
  }
  if (command == "mirror" && args.size() == 2) {
    NodeState* found = node(arg(1));
    if (!found) return fail("no node with id or name '" + arg(1) + "'");
    if (!replica.mirror(found->id(), message)) return fail(message);
    std::cout << message << "\n";
    return 0;
  }
  if (command == "move" && args.size() == 4) {
    NodeState* found = node(arg(1));
    NodeState* parent = node(arg(2));
    if (!found) return fail("no node with id or name '" + arg(1) + "'");
    if (!parent) return fail("no node with id or name '" + arg(2) + "'");
    if (!replica.move(found->id(), parent->id(), std::atoi(arg(3).c_str()), message)) return fail(message);
    std::cout << message << "\n";
    return 0;
  }
  if (command == "save" && args.size() <= 2) {
    NodeId id = 0;
    if (args.size() == 2) {
      NodeState* found = node(arg(1));
      if (!found) return fail("no node with id or name '" + arg(1) + "'");
      id = found->id();
    }
    if (!replica.save(id, message)) return fail(message);
    std::cout << message << "\n";
    return 0;
  }
  return usage();
}
