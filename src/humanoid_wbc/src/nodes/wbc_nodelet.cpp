// humanoid_wbc/Wbc: the whole-body controller as a nodelet. Loaded into the simulator's manager
// (robot.launch's default) its joint states and commands pass by pointer and the lockstep's round
// trip costs no socket; the topics and ~parameters are the `wbc` executable's.
#include "wbc_node.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace humanoid_wbc {
class WbcNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    node_ = std::make_unique<WbcNode>(getNodeHandle(), getPrivateNodeHandle());
    if (node_->ok()) return;
    // The node logged why; the robot stand-in is useless without its controller, as the executable
    // exits, the manager (the launch's required process) ends.
    node_.reset();
    ros::requestShutdown();
  }

  std::unique_ptr<WbcNode> node_;
};
}  // namespace humanoid_wbc

PLUGINLIB_EXPORT_CLASS(humanoid_wbc::WbcNodelet, nodelet::Nodelet)
