#include "ode_humanoid_sim/msg_conversion.h"

namespace ode_humanoid_sim {

// (tf2_eigen's own conversion of an Isometry3d gives unnormalised quaternions here.)
geometry_msgs::Pose poseMsg(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(t.linear()).normalized();
  geometry_msgs::Pose msg;
  msg.position.x = t.translation().x();
  msg.position.y = t.translation().y();
  msg.position.z = t.translation().z();
  msg.orientation.x = q.x();
  msg.orientation.y = q.y();
  msg.orientation.z = q.z();
  msg.orientation.w = q.w();
  return msg;
}

geometry_msgs::TransformStamped transformMsg(const Eigen::Isometry3d& t, const std::string& parent,
                                             const std::string& child, const ros::Time& stamp) {
  const geometry_msgs::Pose pose = poseMsg(t);
  geometry_msgs::TransformStamped msg;
  msg.transform.translation.x = pose.position.x;
  msg.transform.translation.y = pose.position.y;
  msg.transform.translation.z = pose.position.z;
  msg.transform.rotation = pose.orientation;
  msg.header.frame_id = parent;
  msg.header.stamp = stamp;
  msg.child_frame_id = child;
  return msg;
}

sensor_msgs::CameraInfo cameraInfoMsg(const PinholeCamera& camera, double baseline, const std::string& frame) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = frame;
  info.width = camera.width;
  info.height = camera.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};
  if (baseline != 0) info.P[3] = -camera.fx * baseline;  // (the left camera's stays +0)
  return info;
}

sensor_msgs::Image imageMsg(const PinholeCamera& camera, const std::string& frame) {
  sensor_msgs::Image image;
  image.header.frame_id = frame;
  image.width = camera.width;
  image.height = camera.height;
  image.encoding = "rgb8";
  image.step = 3 * camera.width;
  image.data.resize(3 * camera.width * camera.height);
  return image;
}

sensor_msgs::Imu imuMsg(const ImuReading& reading, double gyro_sigma, double accel_sigma, const std::string& frame,
                        const ros::Time& stamp) {
  sensor_msgs::Imu msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.orientation_covariance[0] = -1;
  msg.angular_velocity.x = reading.angular_velocity.x();
  msg.angular_velocity.y = reading.angular_velocity.y();
  msg.angular_velocity.z = reading.angular_velocity.z();
  msg.linear_acceleration.x = reading.linear_acceleration.x();
  msg.linear_acceleration.y = reading.linear_acceleration.y();
  msg.linear_acceleration.z = reading.linear_acceleration.z();
  for (int i = 0; i < 3; ++i) {
    msg.angular_velocity_covariance[4 * i] = gyro_sigma * gyro_sigma;
    msg.linear_acceleration_covariance[4 * i] = accel_sigma * accel_sigma;
  }
  return msg;
}

}  // namespace ode_humanoid_sim
