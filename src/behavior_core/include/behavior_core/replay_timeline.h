#pragma once
// The timeline of a recorded run played back (behavior_cli replay): the replay time, play/pause,
// rate, seeks and steps between the recorded tree-state changes. Times are seconds from the start
// of the recording. No ROS: the player feeds it wall time and republishes what lies behind.

#include <cstddef>
#include <string>
#include <vector>

namespace behavior_core {

class ReplayTimeline {
 public:
  // duration: the recording's length (s, >= 0); change_times: when the recorded tree state
  // changed (any order; those outside [0, duration] are dropped).
  ReplayTimeline(double duration, std::vector<double> change_times);

  double time() const { return time_; }
  double duration() const { return duration_; }
  bool playing() const { return playing_; }
  double rate() const { return rate_; }
  bool atEnd() const { return time_ >= duration_; }
  const std::vector<double>& changeTimes() const { return changes_; }
  // Changes at or before the current time.
  std::size_t changesSoFar() const;

  // Each returns "" when done, else why not (and changes nothing).
  std::string play();  // at the end: starts over from 0
  void pause() { playing_ = false; }
  std::string setRate(double rate);
  std::string seek(double time);
  // Pause and move to the next (previous) tree-state change after (before) the current time.
  std::string stepForward();
  std::string stepBack();

  // While playing, moves on by wall_seconds * rate; stops (pauses) at the end. Returns the new time.
  double advance(double wall_seconds);

 private:
  double duration_;
  std::vector<double> changes_;
  double time_ = 0.0;
  double rate_ = 1.0;
  bool playing_ = false;
};

}  // namespace behavior_core
