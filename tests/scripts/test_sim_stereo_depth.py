#!/usr/bin/python3
"""rostest: depth from the published stereo images and camera_info matches geometry.

The robot stands in front of a random-dot wall (tests/data/worlds/depth_wall.world, face at
x = 5.95 m) at four distances; OpenCV's semi-global matcher on the two published images, with
the focal length and baseline from camera_info, must give the distance to within 3 %, the
true distance coming from tf (world -> stereo_left_optical_frame).
"""
import threading
import unittest

import cv2
import numpy as np
import rospy
import rostest
import tf2_ros
from message_filters import ApproximateTimeSynchronizer, Subscriber
from ril_msgs.srv import PlaceRobot
from sensor_msgs.msg import CameraInfo, Image

WALL_FACE_X = 5.95  # m, make_depth_wall.py: WALL_X - THICKNESS / 2
WAIT = 30.0


def to_gray(msg):
    rgb = np.frombuffer(msg.data, dtype=np.uint8).reshape(msg.height, msg.width, 3)
    return cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)


class StereoDepthTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_stereo_depth_test")
        cls.cond = threading.Condition()
        cls.latest = None
        subs = [Subscriber("/stereo/left/image_raw", Image), Subscriber("/stereo/right/image_raw", Image),
                Subscriber("/stereo/left/camera_info", CameraInfo),
                Subscriber("/stereo/right/camera_info", CameraInfo)]
        cls.sync = ApproximateTimeSynchronizer(subs, 10, 0.001)
        cls.sync.registerCallback(cls.on_frame)
        cls.tf = tf2_ros.Buffer(rospy.Duration(30.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        rospy.wait_for_service("/sim/place_robot", WAIT)
        cls.place = rospy.ServiceProxy("/sim/place_robot", PlaceRobot)

    @classmethod
    def on_frame(cls, left, right, left_info, right_info):
        with cls.cond:
            cls.latest = (left, right, left_info, right_info)
            cls.cond.notify_all()

    def frame_after(self, stamp):
        with self.cond:
            self.cond.wait_for(lambda: self.latest and self.latest[0].header.stamp > stamp, WAIT)
            return self.latest

    def measure(self, distance):
        """Places the robot so its cameras are about `distance` from the wall; returns
        (true distance from tf, distance from stereo)."""
        self.place(x=WALL_FACE_X - distance - 0.055, y=0.0, yaw=0.0)  # cameras 5.5 cm ahead
        placed = rospy.Time.now()
        left, right, left_info, right_info = self.frame_after(placed + rospy.Duration(0.5))
        # Placing the robot restarts sim time: the listener empties its buffer when it sees the
        # clock go back, which may come after the frame's own transforms. The next frame's are
        # then in.
        for _ in range(3):
            try:
                camera = self.tf.lookup_transform("world", "stereo_left_optical_frame", left.header.stamp,
                                                  rospy.Duration(WAIT))
                break
            except tf2_ros.ExtrapolationException:
                left, right, left_info, right_info = self.frame_after(left.header.stamp)
        else:
            self.fail("no transform of the camera at the frames after placing the robot")
        true_distance = WALL_FACE_X - camera.transform.translation.x
        fx = right_info.P[0]
        baseline = -right_info.P[3] / fx
        self.assertEqual(left_info.K[0], fx)
        matcher = cv2.StereoSGBM_create(minDisparity=0, numDisparities=64, blockSize=5, P1=8, P2=32,
                                        uniquenessRatio=5, disp12MaxDiff=1)
        disparity = matcher.compute(to_gray(left), to_gray(right)).astype(np.float32) / 16.0
        h, w = disparity.shape
        centre = disparity[h // 2 - 30:h // 2 - 10, w // 2 - 20:w // 2 + 20]  # on the wall
        valid = centre[centre > 0]
        self.assertGreater(valid.size, 0.8 * centre.size, "too few disparities at %.1f m" % distance)
        return true_distance, fx * baseline / float(np.median(valid))

    def test_link_frames_are_on_tf(self):
        """robot_state_publisher's frames join the simulator's world -> odom -> base_link."""
        self.place(x=1.0, y=-1.0, yaw=0.0)
        left = self.frame_after(rospy.Time.now() + rospy.Duration(0.5))[0]
        for sole in ("l_sole", "r_sole"):
            t = self.tf.lookup_transform("world", sole, left.header.stamp, rospy.Duration(WAIT))
            self.assertAlmostEqual(t.transform.translation.z, 0.0, delta=0.005)  # on the ground
            self.assertAlmostEqual(t.transform.translation.x, 1.0, delta=0.03)
        for frame in ("torso", "gaze", "stereo_right_optical_frame"):
            self.tf.lookup_transform("base_link", frame, left.header.stamp, rospy.Duration(WAIT))

    def test_depth_within_three_percent_at_half_one_two_and_four_metres(self):
        for distance in (0.5, 1.0, 2.0, 4.0):
            true_distance, measured = self.measure(distance)
            rospy.loginfo("stereo depth: true %.4f m, measured %.4f m (%+.2f %%)", true_distance,
                          measured, 100.0 * (measured - true_distance) / true_distance)
            self.assertAlmostEqual(true_distance, distance, delta=0.05)
            self.assertLess(abs(measured - true_distance) / true_distance, 0.03,
                            "at %.2f m stereo says %.3f m" % (true_distance, measured))


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "sim_stereo_depth", StereoDepthTest)
