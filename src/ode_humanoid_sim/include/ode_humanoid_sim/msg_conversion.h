// The simulator's poses as ROS messages (no state); the shared types' conversions are in
// ril_common/ros/msg_conversion.h.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>

#include <Eigen/Geometry>
#include <string>

#include "ode_humanoid_sim/imu.h"
#include "ode_humanoid_sim/renderer.h"

namespace ode_humanoid_sim {

// With the rotation's quaternion normalised.
geometry_msgs::Pose poseMsg(const Eigen::Isometry3d& t);
geometry_msgs::TransformStamped transformMsg(const Eigen::Isometry3d& t, const std::string& parent,
                                             const std::string& child, const ros::Time& stamp);

// A rectified camera of a stereo pair, `baseline` m to the right of the left one (0: the left
// one itself; camera_info: P[3] = -fx * baseline), no distortion.
sensor_msgs::CameraInfo cameraInfoMsg(const PinholeCamera& camera, double baseline, const std::string& frame);
// A raw IMU's message: no orientation (orientation_covariance[0] = -1), the rates' and
// accelerations' covariance the white noise of one sample (`gyro_sigma`, `accel_sigma`).
sensor_msgs::Imu imuMsg(const ImuReading& reading, double gyro_sigma, double accel_sigma, const std::string& frame,
                        const ros::Time& stamp);
// An rgb8 image of the camera's size, black, for the renderer to draw into.
sensor_msgs::Image imageMsg(const PinholeCamera& camera, const std::string& frame);

}  // namespace ode_humanoid_sim
