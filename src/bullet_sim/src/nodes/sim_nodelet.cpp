// bullet_sim/Sim: the simulator as a nodelet, so that a controller loaded into the same manager
// exchanges joint states and commands with it by pointer (robot.launch's default). The physics
// loop runs on its own thread; the parameters and topics are the `sim` executable's.
#include "sim_node.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>
#include <thread>

namespace bullet_sim {
class SimNodelet : public nodelet::Nodelet {
 public:
  ~SimNodelet() override {
    if (node_) node_->stop();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    try {
      node_ = std::make_unique<SimNode>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      // The robot stand-in cannot run without its world: end the manager, as the executable exits.
      NODELET_FATAL("sim: %s", e.what());
      ros::requestShutdown();
      return;
    }
    thread_ = std::thread([this] {
      // A run that reached ~duration ends the manager (the launch's required process), as the
      // `sim` executable ends by returning.
      if (node_->run()) ros::requestShutdown();
    });
  }

  std::unique_ptr<SimNode> node_;
  std::thread thread_;
};
}  // namespace bullet_sim

PLUGINLIB_EXPORT_CLASS(bullet_sim::SimNodelet, nodelet::Nodelet)
