#pragma once
// The one rule for what a leaf's executeAfter names, used by the tree executor, the validation of
// files and edits, and the panel's authoring view:
//   "Beginning"          -> nothing: the leaf waits for no leaf (index -1);
//   "Previous" or empty  -> the leaf before it in depth-first order (-1 for the first leaf);
//   a name               -> the nearest earlier leaf with that name; when no earlier leaf has it,
//                           the previous leaf, with the problem stated.

#include <functional>
#include <string>

namespace behavior_core {

struct ExecuteAfterTarget {
  int index = -1;       // the leaf waited for, in depth-first leaf order; -1: none
  bool named = false;   // executeAfter names a leaf (not Previous or Beginning)
  std::string problem;  // non-empty when the named leaf is not an earlier leaf
};

// leaf_name(j) gives the name of leaf j, for j < leaf_index.
ExecuteAfterTarget resolveExecuteAfter(const std::string& execute_after, int leaf_index,
                                       const std::function<const std::string&(int)>& leaf_name);

}  // namespace behavior_core
