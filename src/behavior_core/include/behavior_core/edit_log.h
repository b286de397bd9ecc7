#pragma once
// The robot's record of what operators did: every accepted edit (who, when, which node, which
// field or which structural change, the value before and after) and every automatic run's outcome,
// one JSON object per line in a file that only grows. Authoring time is measured from it
// (authoring_report.h), not from stopwatches.

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace behavior_core {

struct EditLogEntry {
  double time = 0.0;  // s since the epoch (wall clock)
  std::string operator_id;
  // field | control (a root field) | add | remove | move | mirror | load | save | run (an automatic run
  // ended) | undo | redo (an operator's own earlier edit, edit_history.h; undoes names its kind)
  std::string kind;
  std::uint32_t node_id = 0;
  std::string node;      // the node's name; "" for root controls and whole files
  std::string field;     // field and control edits
  std::string before;    // JSON value before a field or control edit; for others what was there
  std::string after;     // JSON value after; for structural edits the robot's message
  std::string behavior;  // the behavior file loaded when it happened
  std::string outcome;   // runs: succeeded | failed
  std::string undoes;    // undo and redo: the kind of the edit undone or redone
};

std::string toJsonLine(const EditLogEntry& entry);
// "" and the entry filled, or why the line is not an entry.
std::string parseJsonLine(const std::string& line, EditLogEntry& entry);

// Appends entries to the file, each flushed at once: a killed executor loses no accepted edit.
class EditLogFile {
 public:
  // "" path: nothing is recorded. Parent directories are created.
  explicit EditLogFile(const std::string& path);
  bool ok() const { return path_.empty() || out_.good(); }
  const std::string& path() const { return path_; }
  void append(const EditLogEntry& entry);

 private:
  std::string path_;
  std::ofstream out_;
};

// Every entry at or after since; malformed lines are skipped, each named "file:line: why" in problems.
std::vector<EditLogEntry> readEditLog(const std::string& path, double since, std::vector<std::string>& problems);

}  // namespace behavior_core
