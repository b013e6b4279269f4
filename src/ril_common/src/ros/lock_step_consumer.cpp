#include "ril_common/ros/lock_step_consumer.h"

#include <ril_msgs/FrameAck.h>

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

}  // namespace ril_common
