// A frame consumer's tf across time going back (a bag looped, the simulator reset). tf2's
// listener clears its buffer at the first /tf after the clock went back, but a transform from
// before the jump that comes after that (on another connection than /clock) stays, ahead of the
// new time, and the buffer then refuses every new one as older than it keeps: no camera pose
// for the whole of the next pass. The guard clears the buffer again once the frames of the new
// time come, and puts back the static transforms (/tf_static is latched: sent once).
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>

#include <map>
#include <string>

namespace ril_common {

class TfJumpGuard {
 public:
  TfJumpGuard(ros::NodeHandle& nh, tf2_ros::Buffer* buffer);
  // At each frame: true if the clock has gone back since the last call (the buffer cleared,
  // the static transforms put back).
  bool clockWentBack();
  // After the clock went back: whether a frame is one of the time before, still queued (stamped
  // more than a second ahead of the clock), to be skipped instead of waited for; the first frame
  // that is not ends the jump. False when the clock never went back (a consumer started while
  // the simulation holds has no clock yet).
  bool fromBeforeTheJump(const ros::Time& stamp);

 private:
  void onStatic(const tf2_msgs::TFMessage::ConstPtr& msg);

  tf2_ros::Buffer* buffer_;
  ros::Subscriber static_sub_;
  std::map<std::string, geometry_msgs::TransformStamped> statics_;  // by child frame
  ros::Time last_;
  bool jumped_ = false;
};

}  // namespace ril_common
