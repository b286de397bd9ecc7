// Test-only relay between an executor and operators that drops a share of the messages in both
// directions: snapshots and refusals toward operators, edits toward the robot.
#include <random>

#include <ros/ros.h>

#include <behavior_msgs/EditRefusal.h>
#include <behavior_msgs/OperatorEdits.h>
#include <behavior_msgs/TreeSnapshot.h>

namespace {

template <class Message>
class DroppingRelay {
 public:
  DroppingRelay(ros::NodeHandle& handle, const std::string& from, const std::string& to, double drop,
                std::mt19937& random)
      : drop_(drop), random_(random) {
    publisher_ = handle.advertise<Message>(to, 20);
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
  ROS_INFO("relaying %s <-> %s, dropping %.0f%% each way", robot.c_str(), operators.c_str(), 100.0 * drop);
  ros::spin();
}
