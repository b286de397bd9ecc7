#include "behavior_core/replay_timeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace behavior_core {

namespace {

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f s", value);
  return text;
}

}  // namespace

ReplayTimeline::ReplayTimeline(double duration, std::vector<double> change_times)
    : duration_(std::isfinite(duration) && duration > 0.0 ? duration : 0.0), changes_(std::move(change_times)) {
  changes_.erase(std::remove_if(changes_.begin(), changes_.end(),
                                [this](double t) { return !std::isfinite(t) || t < 0.0 || t > duration_; }),
                 changes_.end());
  std::sort(changes_.begin(), changes_.end());
  changes_.erase(std::unique(changes_.begin(), changes_.end()), changes_.end());
}

std::size_t ReplayTimeline::changesSoFar() const {
  return static_cast<std::size_t>(std::upper_bound(changes_.begin(), changes_.end(), time_) - changes_.begin());
}

std::string ReplayTimeline::play() {
  if (atEnd()) time_ = 0.0;
  playing_ = true;
  return "";
}

std::string ReplayTimeline::setRate(double rate) {
  if (!std::isfinite(rate) || rate <= 0.0 || rate > 100.0)
    return "rate " + std::to_string(rate) + " is outside (0, 100]";
  rate_ = rate;
  return "";
}

std::string ReplayTimeline::seek(double time) {
  if (!std::isfinite(time) || time < 0.0 || time > duration_)
    return "seek to " + seconds(time) + " is outside the recording (0 to " + seconds(duration_) + ")";
  playing_ = false;
  time_ = time;
  return "";
}

std::string ReplayTimeline::stepForward() {
  auto next = std::upper_bound(changes_.begin(), changes_.end(), time_);
  if (next == changes_.end()) return "no tree-state change after " + seconds(time_);
  playing_ = false;
  time_ = *next;
  return "";
}

std::string ReplayTimeline::stepBack() {
  auto here = std::lower_bound(changes_.begin(), changes_.end(), time_);
  if (here == changes_.begin()) return "no tree-state change before " + seconds(time_);
  playing_ = false;
  time_ = *std::prev(here);
  return "";
}

double ReplayTimeline::advance(double wall_seconds) {
  if (!playing_ || !(wall_seconds > 0.0)) return time_;
  time_ = std::min(duration_, time_ + wall_seconds * rate_);
  if (atEnd()) playing_ = false;
  return time_;
}

}  // namespace behavior_core
