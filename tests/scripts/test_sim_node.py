#!/usr/bin/python3
"""rostest: sim_node headless, in lock-step with this test as the only frame consumer."""
import hashlib
import threading
import unittest

import rospy
import rostest
from ril_msgs.msg import FrameAck
from ril_msgs.srv import PlaceRobot
from rosgraph_msgs.msg import Clock
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import CameraInfo, Image, Imu, JointState
from std_srvs.srv import Empty

WAIT = 30.0  # s, wall time allowed for one frame


class Frames:
    """Stereo frames and joint states as the simulator publishes them."""

    def __init__(self):
        self.cond = threading.Condition()
        self.images = {}   # (side, stamp ns) -> sha1 of the pixels
        self.infos = {}    # side -> last CameraInfo
        self.joints = {}   # stamp ns -> positions
        self.velocities = {}  # stamp ns -> velocities
        self.imu = []      # Imu messages
        self.clock = None
        self.truth = None
        for side in ("left", "right"):
            rospy.Subscriber("/stereo/%s/image_raw" % side, Image, self._image, side)
            rospy.Subscriber("/stereo/%s/camera_info" % side, CameraInfo, self._info, side)
        rospy.Subscriber("/joint_states", JointState, self._joints)
        rospy.Subscriber("/imu", Imu, self._imu, queue_size=1000)
        rospy.Subscriber("/clock", Clock, self._clock)
        rospy.Subscriber("/ground_truth/pose", PoseStamped, self._truth)

    def _image(self, msg, side):
        with self.cond:
            self.images[(side, msg.header.stamp.to_nsec())] = (
                hashlib.sha1(msg.data).hexdigest(), msg.width, msg.height, msg.encoding,
                len(set(msg.data[::7])))
            self.cond.notify_all()

    def _info(self, msg, side):
        with self.cond:
            self.infos[side] = msg

    def _joints(self, msg):
        with self.cond:
            self.joints[msg.header.stamp.to_nsec()] = dict(zip(msg.name, msg.position))
            self.velocities[msg.header.stamp.to_nsec()] = dict(zip(msg.name, msg.velocity))

    def _imu(self, msg):
        with self.cond:
            self.imu.append(msg)

    def _clock(self, msg):
        with self.cond:
            self.clock = msg.clock.to_nsec()

    def _truth(self, msg):
        with self.cond:
            self.truth = msg

    def frame(self, stamp_ns):
        """Both images of the frame at stamp_ns, once they are here."""
        with self.cond:
            self.cond.wait_for(lambda: ("left", stamp_ns) in self.images and
                               ("right", stamp_ns) in self.images, WAIT)
            return self.images.get(("left", stamp_ns)), self.images.get(("right", stamp_ns))


class SimNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_node_test")
        cls.frames = Frames()
        cls.ack = rospy.Publisher("/sim_test/frame_ack", FrameAck, queue_size=10)
        rospy.wait_for_service("/sim/reset", WAIT)
        cls.reset = rospy.ServiceProxy("/sim/reset", Empty)
        cls.place = rospy.ServiceProxy("/sim/place_robot", PlaceRobot)
        cls.targets = rospy.Publisher("/joint_targets", JointState, queue_size=10)
        rospy.sleep(1.0)  # let the publishers connect

    def acknowledge(self, stamp_ns):
        self.ack.publish(FrameAck(stamp=rospy.Time(0, stamp_ns), consumer="sim_node_test"))

    def fresh(self):
        """Resets the simulation (time 0, same seed) and forgets what came before."""
        self.reset()
        # The simulation now holds at its frame 0; let what was in flight from before arrive,
        # then keep only that frame.
        rospy.sleep(0.5)
        with self.frames.cond:
            self.frames.images = {k: v for k, v in self.frames.images.items() if k[1] == 0}
            self.frames.joints.clear()
            self.frames.velocities.clear()
            self.frames.imu.clear()

    def run_frames(self, count, start=0):
        """Acknowledges `count` frames 0.1 s apart from `start` ns; returns their hashes."""
        out = []
        for k in range(count):
            stamp = start + k * 100000000
            left, right = self.frames.frame(stamp)
            self.assertIsNotNone(left, "no left image at %d ns" % stamp)
            self.assertIsNotNone(right, "no right image at %d ns" % stamp)
            out.append((stamp, left[0], right[0]))
            self.acknowledge(stamp)
        return out

    def test_1_images_at_the_configured_rate_with_matching_camera_info(self):
        self.fresh()
        frames = self.run_frames(4)
        stamps = [s for s, _, _ in frames]
        self.assertEqual([b - a for a, b in zip(stamps, stamps[1:])], [100000000] * 3)
        left = self.frames.images[("left", stamps[0])]
        self.assertEqual(left[1:4], (320, 240, "rgb8"))
        self.assertGreater(left[4], 50, "the left image shows no city")
        info_l, info_r = self.frames.infos["left"], self.frames.infos["right"]
        self.assertEqual((info_l.width, info_l.height), (320, 240))
        self.assertEqual(info_l.header.frame_id, "stereo_left_optical_frame")
        fx = info_l.K[0]
        self.assertAlmostEqual(info_r.P[3] / -fx, 0.07, places=6)  # the URDF's baseline
        self.assertEqual(info_l.P[3], 0.0)

    def test_2_lock_step_holds_until_acknowledged(self):
        self.fresh()
        first = self.run_frames(1)[0][0]
        held = first + 100000000
        self.frames.frame(held)  # the next frame is out; now do not acknowledge it
        rospy.sleep(1.5)
        with self.frames.cond:
            clock = self.frames.clock
            later = [s for (_, s) in self.frames.images if s > held]
        self.assertEqual(clock, held, "time went on without an acknowledgement")
        self.assertEqual(later, [])
        self.acknowledge(held)
        self.assertIsNotNone(self.frames.frame(held + 100000000)[0])

    def test_3_same_seed_gives_identical_images_and_joints(self):
        def one_run():
            self.fresh()
            frames = self.run_frames(5)
            with self.frames.cond:
                joints = {s: j for s, j in self.frames.joints.items() if s <= frames[-1][0]}
            return frames, joints
        frames_a, joints_a = one_run()
        frames_b, joints_b = one_run()
        self.assertEqual(frames_a, frames_b)
        common = sorted(set(joints_a) & set(joints_b))
        self.assertGreater(len(common), 10)
        for stamp in common:
            self.assertEqual(joints_a[stamp], joints_b[stamp], stamp)

    def test_4_place_and_move_a_joint(self):
        self.fresh()
        reply = self.place(x=1.0, y=2.0, yaw=0.5)
        self.assertTrue(reply.success)
        self.targets.publish(JointState(name=["head_yaw", "no_such_joint"], position=[0.4, 1.0]))
        frames = self.run_frames(6)
        pose = self.frames.truth.pose.position
        self.assertAlmostEqual(pose.x, 1.0, delta=0.02)
        self.assertAlmostEqual(pose.y, 2.0, delta=0.02)
        with self.frames.cond:
            last = self.frames.joints[max(self.frames.joints)]
        self.assertAlmostEqual(last["head_yaw"], 0.4, delta=0.02)
        bad = self.place(x=float("nan"), y=0.0, yaw=0.0)
        self.assertFalse(bad.success)
        self.assertIn("finite", bad.message)
        self.assertEqual(len(frames), 6)

    def test_6_joint_velocities_are_the_encoders_readings_differenced(self):
        self.fresh()
        self.targets.publish(JointState(name=["head_yaw"], position=[0.4]))
        self.run_frames(6)
        with self.frames.cond:
            stamps = sorted(s for s in self.frames.joints if s > 0)
            q = [self.frames.joints[s]["head_yaw"] for s in stamps]
            v = [self.frames.velocities[s]["head_yaw"] for s in stamps]
        self.assertGreater(len(stamps), 20)
        # Each message's velocity: the reading's change since the previous message over the time
        # between them (what a servo driver without a velocity register gives).
        for k in range(1, len(stamps)):
            dt = (stamps[k] - stamps[k - 1]) * 1e-9
            self.assertAlmostEqual(v[k] * dt, q[k] - q[k - 1], delta=1e-9, msg="at %d ns" % stamps[k])
        self.assertGreater(max(v), 0.2)  # the head turned, at rad/s
        self.assertAlmostEqual(q[-1], 0.4, delta=0.02)

    def test_5_raw_imu_on_the_torso_at_200_hz_reads_gravity(self):
        self.fresh()
        frames = self.run_frames(11)  # 1 s of sim time
        last = frames[-1][0]
        rospy.sleep(0.5)
        with self.frames.cond:
            imu = [m for m in self.frames.imu if 0 < m.header.stamp.to_nsec() <= last]
        stamps = [m.header.stamp.to_nsec() for m in imu]
        self.assertEqual(stamps, list(range(5000000, last + 1, 5000000)))  # every 5 ms of sim time
        self.assertEqual({m.header.frame_id for m in imu}, {"torso"})
        self.assertEqual(imu[0].orientation_covariance[0], -1.0)  # no orientation: a raw IMU
        self.assertGreater(imu[0].angular_velocity_covariance[0], 0.0)
        standing = [m for m in imu if m.header.stamp.to_nsec() >= 300000000]
        mean = lambda values: sum(values) / len(values)
        self.assertAlmostEqual(mean([m.linear_acceleration.z for m in standing]), 9.81, delta=0.15)
        self.assertAlmostEqual(mean([m.angular_velocity.z for m in standing]), 0.0, delta=0.02)


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "sim_node", SimNodeTest)
