#pragma once
// For rostests: start and kill real executor processes, write test behaviors, wait on conditions.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <ros/ros.h>

extern char** environ;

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

class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> arguments) {
    std::vector<char*> argv;
    for (auto& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    if (posix_spawnp(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~ChildProcess() { kill(SIGKILL); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool running() const { return pid_ > 0; }
  void kill(int signal) {
    if (pid_ <= 0) return;
    ::kill(pid_, signal);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  // Waits for the process to exit by itself; its exit code, or -1 on timeout.
  int wait(double timeout_s) {
    ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::WallTime::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      ros::WallDuration(0.01).sleep();
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
};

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

// Waits, the TreeSnapshot way, for the executor to publish.
inline std::string waitTopic(const std::string& executor) { return executor + "/tree_state"; }

}  // namespace behavior_core::test_support
