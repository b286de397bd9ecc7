#pragma once
// A service call off the GUI thread, for the panels (scene edits, replay control): the future's
// reply is collected on the GUI thread. Services answer with `bool success` and `string message`.

#include <future>
#include <string>

#include <ros/service.h>

namespace rviz_behavior_panel {

struct ServiceReply {
  bool success = false;
  std::string message;
};

// unreachable: what to say, after "no answer from NAME", when nobody answers.
template <class Service>
std::future<ServiceReply> callServiceAsync(const std::string& name, const typename Service::Request& request,
                                           const std::string& unreachable) {
  return std::async(std::launch::async, [name, request, unreachable] {
    Service call;
    call.request = request;
    ServiceReply reply;
    if (!ros::service::call(name, call)) {
      reply.message = "no answer from " + name + " " + unreachable;
    } else {
      reply.success = call.response.success;
      reply.message = call.response.message;
    }
    return reply;
  });
}

}  // namespace rviz_behavior_panel
