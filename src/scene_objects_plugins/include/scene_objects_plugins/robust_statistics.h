#pragma once
// Order statistics the scene objects take of noisy depth points (stereo noise, stray points of
// other surfaces): robust where a mean is not. Each takes its values by copy and reorders that.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace scene_objects_plugins {

// The value below which `fraction` (0..1) of the values lie (the lower one between two); values
// must not be empty.
inline double percentile(std::vector<double> values, double fraction) {
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(fraction * double(values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

// The middle value (the upper middle of an even count); values must not be empty.
inline double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace scene_objects_plugins
