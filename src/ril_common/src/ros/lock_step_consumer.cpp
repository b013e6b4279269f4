#include "ril_common/ros/lock_step_consumer.h"

#include <algorithm>
#include <vector>

#include <ril_msgs/FrameAck.h>
#include <ros/master.h>
#include <ros/network.h>
#include <xmlrpcpp/XmlRpcClient.h>

namespace ril_common {

FrameAcknowledger::FrameAcknowledger(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& default_topic)
    : pub_(nh.advertise<ril_msgs::FrameAck>(pnh.param<std::string>("ack_topic", default_topic), 10, true)),
      consumer_(pnh.param<std::string>("consumer", ros::this_node::getName())) {}

void FrameAcknowledger::acknowledge(const ros::Time& stamp) {
  if (!pub_) return;
  ril_msgs::FrameAck ack;
  ack.stamp = stamp;
  ack.consumer = consumer_;
  pub_.publish(ack);
}

bool waitForTransform(const tf2_ros::Buffer& buffer, const std::string& parent, const std::string& child,
                      const ros::Time& stamp, double wall_timeout, std::string* error) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(wall_timeout);
  while (!buffer.canTransform(parent, child, stamp, error)) {
    if (ros::WallTime::now() > until || !ros::ok()) return false;
    ros::WallDuration(0.001).sleep();
  }
  return true;
}

namespace {

// The publishers of `topic` in the master's system state (ros::master::execute's payload:
// [publishers, subscribers, services], each [[name, [node, ...]], ...]).
bool publishersOf(const std::string& topic, std::vector<std::string>* nodes) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, false)) return false;
  XmlRpc::XmlRpcValue& pubs = payload[0];
  for (int i = 0; i < pubs.size(); ++i)
    if (static_cast<std::string>(pubs[i][0]) == topic)
      for (int j = 0; j < pubs[i][1].size(); ++j) nodes->push_back(static_cast<std::string>(pubs[i][1][j]));
  return true;
}

bool answers(const std::string& node) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return false;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue call, answer;
  call[0] = ros::this_node::getName();
  const bool ok = client.execute("getPid", call, answer);  // a killed node refuses at once
  client.close();
  return ok && !client.isFault();
}

}  // namespace

int livePublishers(const std::string& topic) {
  std::vector<std::string> nodes;
  if (!publishersOf(topic, &nodes)) return -1;
  return static_cast<int>(std::count_if(nodes.begin(), nodes.end(), answers));
}

bool PublisherWatch::gone(const std::string& topic, bool suspect) {
  constexpr int kUnansweredCalls = 3;
  const ros::WallTime now = ros::WallTime::now();
  if (!suspect) unanswered_ = 0;
  if (!suspect || (now - last_call_).toSec() < 1.0) return false;
  last_call_ = now;
  unanswered_ = livePublishers(topic) == 0 ? unanswered_ + 1 : 0;
  if (unanswered_ < kUnansweredCalls) return false;
  unanswered_ = 0;
  return true;
}

}  // namespace ril_common
