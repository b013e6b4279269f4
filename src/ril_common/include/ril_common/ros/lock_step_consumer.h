// The frame consumer's side of sim_node's lock-step (its ~lock_step_topics, see the package
// README): the acknowledgement of each frame, and a tf wait in wall time, since sim time stands
// still until every consumer has acknowledged the frame.
#pragma once

#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include <string>

namespace ril_common {

class FrameAcknowledger {
 public:
  FrameAcknowledger() = default;  // acknowledges nothing (not lock-stepped)
  // ril_msgs/FrameAck on ~ack_topic (default `default_topic`), latched so that a simulator
  // connecting after an acknowledgement still gets it; FrameAck.consumer is ~consumer (default
  // the node's name).
  FrameAcknowledger(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& default_topic);
  void acknowledge(const ros::Time& stamp);

 private:
  ros::Publisher pub_;
  std::string consumer_;
};

// Waits up to `wall_timeout` s of wall time until `buffer` can transform `child` into `parent`
// at `stamp` (ros::Time(0): the latest). False, with tf's reason in `error`, if it cannot.
bool waitForTransform(const tf2_ros::Buffer& buffer, const std::string& parent, const std::string& child,
                      const ros::Time& stamp, double wall_timeout, std::string* error = nullptr);

// How many of the nodes the master lists as publishing `topic` (resolved) answer a call
// (XML-RPC getPid): a node killed without unregistering stays listed, and roscpp keeps
// retrying its link, so neither the master nor Subscriber::getNumPublishers tell it has gone.
// -1 if the master does not answer.
int livePublishers(const std::string& topic);

// Whether the publishers of a topic have gone: asked (livePublishers) at most once a second
// while the caller suspects it, gone after 3 unanswered calls in a row (a loaded node may miss
// one).
class PublisherWatch {
 public:
  // `suspect`: the caller has heard nothing for a while; false resets the count.
  bool gone(const std::string& topic, bool suspect);

 private:
  ros::WallTime last_call_;
  int unanswered_ = 0;
};

}  // namespace ril_common
