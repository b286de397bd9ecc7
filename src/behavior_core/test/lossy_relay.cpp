// Test-only relay between an executor and operators that drops a share of the messages in both
// directions: snapshots, refusals and the authority state toward operators, edits toward the robot.
// The services operators call on the way (the authority lease, adding a node) are forwarded whole:
// they ride TCP, which resends what a lossy link drops.
#include <random>

#include <ros/ros.h>

#include <behavior_msgs/AddNode.h>
#include <behavior_msgs/AuthorityState.h>
#include <behavior_msgs/EditRefusal.h>
#include <behavior_msgs/OperatorAuthority.h>
#include <behavior_msgs/OperatorEdits.h>
#include <behavior_msgs/TreeSnapshot.h>

namespace {

template <class Message>
class DroppingRelay {
 public:
  DroppingRelay(ros::NodeHandle& handle, const std::string& from, const std::string& to, double drop,
                std::mt19937& random, bool latch = false)
      : drop_(drop), random_(random) {
    publisher_ = handle.advertise<Message>(to, 20, latch);
    subscriber_ = handle.subscribe(from, 20, &DroppingRelay::forward, this, ros::TransportHints().tcpNoDelay());
  }

 private:
  void forward(const typename Message::ConstPtr& message) {
    if (std::bernoulli_distribution(drop_)(random_)) return;
    publisher_.publish(message);
  }
  double drop_;
  std::mt19937& random_;
  ros::Publisher publisher_;
  ros::Subscriber subscriber_;
};

template <class Service>
class ServiceForwarder {
 public:
  ServiceForwarder(ros::NodeHandle& handle, const std::string& from, const std::string& to) : to_(to) {
    server_ = handle.advertiseService(from, &ServiceForwarder::forward, this);
  }

 private:
  bool forward(typename Service::Request& request, typename Service::Response& response) {
    return ros::service::call(to_, request, response);
  }
  std::string to_;
  ros::ServiceServer server_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "lossy_relay");
  ros::NodeHandle handle, private_handle("~");
  std::string robot = private_handle.param<std::string>("robot", "/lossy_executor");
  std::string operators = private_handle.param<std::string>("operators", "/lossy");
  double drop = private_handle.param("drop", 0.3);
  std::mt19937 random(private_handle.param("seed", 7));
  DroppingRelay<behavior_msgs::TreeSnapshot> snapshots(handle, robot + "/tree_state", operators + "/tree_state", drop,
                                                       random);
  DroppingRelay<behavior_msgs::EditRefusal> refusals(handle, robot + "/edit_refusals", operators + "/edit_refusals",
                                                     drop, random);
  DroppingRelay<behavior_msgs::OperatorEdits> edits(handle, operators + "/operator_edits", robot + "/operator_edits",
                                                    drop, random);
  DroppingRelay<behavior_msgs::AuthorityState> authority_state(handle, robot + "/authority_state",
                                                               operators + "/authority_state", drop, random, true);
  ServiceForwarder<behavior_msgs::OperatorAuthority> authority(handle, operators + "/authority", robot + "/authority");
  ServiceForwarder<behavior_msgs::AddNode> add_node(handle, operators + "/add_node", robot + "/add_node");
  ROS_INFO("relaying %s <-> %s, dropping %.0f%% each way", robot.c_str(), operators.c_str(), 100.0 * drop);
  ros::spin();
}
