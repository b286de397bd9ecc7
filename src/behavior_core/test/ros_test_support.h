#pragma once
// For rostests: start and kill real executor processes, write test behaviors, wait on conditions.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <ros/ros.h>

#include <behavior_core/testing/child_process.h>

namespace behavior_core::test_support {

// Spins callbacks until done() or timeout; true when done.
inline bool spinUntil(const std::function<bool()>& done, double timeout_s) {
  ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    if (done()) return true;
    ros::WallDuration(0.002).sleep();
  }
  return done();
}

using ChildProcess = behavior_core::testing::ChildProcess;

// A behaviors root in /tmp holding the test behavior.
class TestBehaviors {
 public:
  explicit TestBehaviors(const std::string& behavior_json) {
    path_ = std::filesystem::temp_directory_path() / ("behavior_rostest_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path_);
    std::ofstream(path_ / "Test.json") << behavior_json;
  }
  ~TestBehaviors() { std::filesystem::remove_all(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

inline std::unique_ptr<ChildProcess> startExecutor(const std::string& name, const TestBehaviors& behaviors,
                                                   const std::string& behavior = "Test.json", bool automatic = false) {
  return std::make_unique<ChildProcess>(std::vector<std::string>{
      "rosrun", "behavior_core", "behavior_executor", "__name:=" + name, "_behaviors_dir:=" + behaviors.path(),
      "_behavior:=" + behavior, std::string("_auto:=") + (automatic ? "true" : "false")});
}

// Runs a shell command; its stdout and stderr together go to output. Returns its exit status (-1 if
// it could not run or did not exit).
inline int runCommand(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  char buffer[512];
  while (fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Waits, the TreeSnapshot way, for the executor to publish.
inline std::string waitTopic(const std::string& executor) { return executor + "/tree_state"; }

}  // namespace behavior_core::test_support
