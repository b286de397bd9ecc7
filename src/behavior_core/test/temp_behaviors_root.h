#pragma once
// A fresh behaviors root directory per test, removed afterwards.

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace behavior_core::test_support {

class TempBehaviorsRoot {
 public:
  TempBehaviorsRoot() {
    std::random_device seed;
    path_ = std::filesystem::temp_directory_path() / ("behaviors_test_" + std::to_string(seed()));
    std::filesystem::create_directories(path_);
  }
  ~TempBehaviorsRoot() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

  std::filesystem::path write(const std::string& relative, const std::string& text) const {
    auto target = path_ / relative;
    std::filesystem::create_directories(target.parent_path());
    std::ofstream(target, std::ios::binary) << text;
    return target;
  }
  std::string read(const std::string& relative) const {
    std::ifstream in(path_ / relative, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  std::filesystem::path path_;
};

}  // namespace behavior_core::test_support
