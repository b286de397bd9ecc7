#pragma once

#include <string>
#include <vector>

namespace behavior_core {

// One thing wrong with an input, located as precisely as the input allows.
struct Problem {
  std::string file;  // path as the user named it (relative to the behaviors root for references)
  int line = 0;      // JSON syntax errors: 1-based line and column
  int column = 0;
  std::string node_path;  // semantic errors: names from the file's root node, e.g. "Door/Open/Turn lever"
  std::string message;

  // "FILE:LINE:COL: message", "FILE: <node path>: message" or "FILE: message".
  std::string format() const;
};

std::string formatProblems(const std::vector<Problem>& problems);

}  // namespace behavior_core
