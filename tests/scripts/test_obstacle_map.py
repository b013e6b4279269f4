#!/usr/bin/python3
"""rostest: obstacle_map_node builds the OctoMap of the barrier O1 from sim_node's stereo pair.

The robot stands on street y=1 of the miniature city 1.5 m before O1's west face, looking at
it; the simulator runs lock-stepped with the node. The judge reads the barrier's true box from
the world file (SDF) and, from the .bt the node saves (read by octomap-tools' bt2vrml, which
lists the occupied voxels), checks that the occupied voxels around the barrier are its box
within 2 voxels and cover its west face; from the published obstacle grid, that the street in
front of it is free and the barrier's footprint occupied.
"""
import math
import os
import re
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import xml.etree.ElementTree as ET

import rospy
import rostest
import tf2_ros
from nav_msgs.msg import OccupancyGrid
from ril_msgs.msg import FrameAck, Octomap
from ril_msgs.srv import SaveOctomap
from rosgraph_msgs.msg import Clock
from std_srvs.srv import Empty, SetBool

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from topic_store import keep  # noqa: E402

WAIT = 60.0  # s, wall time
SIM_TIME = 3.0  # s of sim time to observe (30 frames)


def pose_of(element):
    p = element.find("pose")
    return [float(v) for v in p.text.split()] if p is not None else [0.0] * 6


def true_box(world_file, model_name="obstacle_O1"):
    """Axis-aligned bounds (min, max) in world of the model's collision boxes (yaw-only poses)."""
    root = ET.parse(world_file).getroot()
    model = [m for m in root.iter("model") if m.get("name") == model_name][0]
    mx, my, mz, _, _, myaw = pose_of(model)
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    for col in model.iter("collision"):
        cx, cy, cz, _, _, cyaw = pose_of(col)
        sx, sy, sz = [float(v) for v in col.find("geometry/box/size").text.split()]
        for dx in (-sx / 2, sx / 2):
            for dy in (-sy / 2, sy / 2):
                for dz in (-sz / 2, sz / 2):
                    lx = cx + dx * math.cos(cyaw) - dy * math.sin(cyaw)
                    ly = cy + dx * math.sin(cyaw) + dy * math.cos(cyaw)
                    w = (mx + lx * math.cos(myaw) - ly * math.sin(myaw),
                         my + lx * math.sin(myaw) + ly * math.cos(myaw), mz + cz + dz)
                    lo = [min(a, b) for a, b in zip(lo, w)]
                    hi = [max(a, b) for a, b in zip(hi, w)]
    return lo, hi


def occupied_voxels(bt_file):
    """Centres and sizes of the occupied voxels, as octomap-tools' bt2vrml writes them."""
    out = subprocess.run(["bt2vrml", bt_file], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stdout + out.stderr
    with open(bt_file + ".wrl") as f:
        text = f.read()
    pattern = r"translation ([-\d.e]+) ([-\d.e]+) ([-\d.e]+)\s+children \[ Shape \{ geometry Box \{ size ([\d.e]+)"
    return [tuple(float(v) for v in m.groups()) for m in re.finditer(pattern, text)]


def rotate(q, v):
    """v rotated by the unit quaternion q (x, y, z, w)."""
    u = (q.x, q.y, q.z)
    c1 = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    t = tuple(2 * c for c in c1)
    c2 = (u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0])
    return tuple(v[k] + q.w * t[k] + c2[k] for k in range(3))


def inside(p, lo, hi, margin=0.0):
    return all(l - margin <= v <= h + margin for v, l, h in zip(p, lo, hi))


class ObstacleMapTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("obstacle_map_test")
        cls.cond = threading.Condition()
        cls.clock = 0.0
        cls.acks = []
        cls.grid = None
        cls.octomap = None
        rospy.Subscriber("/clock", Clock, keep(cls, "clock", convert=lambda m: m.clock.to_sec()))
        rospy.Subscriber("/obstacle_map/frame_ack", FrameAck, keep(cls, "acks", append=True))
        rospy.Subscriber("/obstacle_grid", OccupancyGrid, keep(cls, "grid"))
        rospy.Subscriber("/octomap_binary", Octomap, keep(cls, "octomap"))
        cls.tf = tf2_ros.Buffer(rospy.Duration(60.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        rospy.wait_for_service("/obstacle_map/save_octomap", WAIT)
        rospy.wait_for_service("/sim/reset", WAIT)
        time.sleep(1.0)  # wall time (sim time holds): let the subscriptions connect
        # The simulator held its first frame before the node subscribed: start again from time 0.
        rospy.ServiceProxy("/sim/reset", Empty)()
        with cls.cond:
            ok = cls.cond.wait_for(lambda: cls.clock >= SIM_TIME, WAIT)
        assert ok, "sim time did not reach %.1f s: frames not acknowledged" % SIM_TIME
        rospy.ServiceProxy("/sim/pause", SetBool)(True)
        # The map as it is after the last frame, in odom; the barrier from the world file.
        with cls.cond:
            cls.cond.wait_for(lambda: cls.grid is not None and cls.octomap is not None, WAIT)
        cls.dir = tempfile.mkdtemp(prefix="obstacle_map_test_")
        cls.bt = os.path.join(cls.dir, "city.bt")
        cls.saved = rospy.ServiceProxy("/obstacle_map/save_octomap", SaveOctomap)(path=cls.bt)
        lo, hi = true_box(rospy.get_param("~world"))
        t = cls.tf.lookup_transform("odom", "world", rospy.Time(0), rospy.Duration(WAIT)).transform
        q, d = t.rotation, t.translation
        rospy.loginfo("world in odom: (%.4f, %.4f, %.4f), yaw %.5f rad", d.x, d.y, d.z,
                      2 * math.atan2(q.z, q.w))
        corners = [rotate(q, (x, y, z)) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
        corners = [(c[0] + d.x, c[1] + d.y, c[2] + d.z) for c in corners]
        cls.lo = [min(c[k] for c in corners) for k in range(3)]
        cls.hi = [max(c[k] for c in corners) for k in range(3)]
        rospy.loginfo("O1 in odom: %s .. %s", cls.lo, cls.hi)

    def test_1_every_frame_is_acknowledged_in_lock_step(self):
        with self.cond:
            stamps = sorted({a.stamp.to_nsec() for a in self.acks if a.stamp.to_nsec() > 0})
        self.assertGreaterEqual(len(stamps), int(SIM_TIME * 10) - 2)
        self.assertEqual({b - a for a, b in zip(stamps, stamps[1:])}, {100000000})

    def test_2_binary_octomap_message(self):
        m = self.octomap
        self.assertEqual(m.header.frame_id, "odom")
        self.assertTrue(m.binary)
        self.assertEqual(m.id, "OcTree")
        self.assertAlmostEqual(m.resolution, 0.02)
        self.assertGreater(len(m.data), 1000)

    def test_3_saved_bt_is_read_by_octomap_tools_and_holds_the_barrier(self):
        self.assertTrue(self.saved.success, self.saved.message)
        voxels = occupied_voxels(self.bt)
        res = self.octomap.resolution
        lo, hi = self.lo, self.hi
        # Occupied voxels on the street around the barrier (from 1 m before it to its far side).
        near_lo = (lo[0] - 1.0, lo[1] - 0.2, 0.0)
        near_hi = (hi[0], hi[1], 1.0)
        near = [v for v in voxels if inside(v[:3], near_lo, near_hi)]
        self.assertGreater(len(near), 100, "few occupied voxels near the barrier")
        off = [v for v in near if not inside(v[:3], lo, hi, 2 * res + v[3] / 2)]
        rospy.loginfo("%d occupied voxels near O1, %d more than 2 voxels off its box", len(near), len(off))
        self.assertLessEqual(len(off), len(near) * 5 // 100, off[:20])
        # Its west face covered: along its width, an occupied voxel within 2 voxels of the face.
        ys = [lo[1] + res * (k + 0.5) for k in range(int((hi[1] - lo[1]) / res))]
        covered = [y for y in ys if any(abs(v[1] - y) <= v[3] / 2 and abs(v[0] - lo[0]) <= 2 * res + v[3] / 2 and
                                        0.05 < v[2] < hi[2] for v in near)]
        self.assertGreaterEqual(len(covered), 0.9 * len(ys), "west face: %d of %d" % (len(covered), len(ys)))

    @staticmethod
    def cell_of(g):
        """The grid's value at a point (odom), -1 off the grid."""
        r, ox, oy = g.info.resolution, g.info.origin.position.x, g.info.origin.position.y

        def cell(x, y):
            ix, iy = int(math.floor((x - ox) / r)), int(math.floor((y - oy) / r))
            if 0 <= ix < g.info.width and 0 <= iy < g.info.height:
                return g.data[iy * g.info.width + ix]
            return -1
        return cell

    def face_rows_occupied(self, g):
        """Rows along O1's west face (of its width) with an occupied cell within 2 cells of it."""
        cell, r, lo, hi = self.cell_of(g), g.info.resolution, self.lo, self.hi
        ys = [lo[1] + r * (k + 0.5) for k in range(int((hi[1] - lo[1]) / r))]
        return sum(any(cell(lo[0] + k * r, y) == 100 for k in range(-2, 3)) for y in ys), len(ys)

    def test_4_obstacle_grid_street_in_front_free_barrier_occupied(self):
        g = self.grid
        self.assertEqual(g.header.frame_id, "odom")
        r = g.info.resolution
        cell = self.cell_of(g)
        lo, hi = self.lo, self.hi
        ys = [lo[1] + r * (k + 0.5) for k in range(int((hi[1] - lo[1]) / r))]
        # The street from 0.9 m to 3 cells before the face: free (the ground seen there).
        xs = [lo[0] - 0.9 + r * k for k in range(int((0.9 - 3 * r) / r))]
        free = sum(cell(x, y) == 0 for x in xs for y in ys)
        occupied = sum(cell(x, y) == 100 for x in xs for y in ys)
        rospy.loginfo("in front of O1: %d of %d cells free, %d occupied", free, len(xs) * len(ys), occupied)
        self.assertGreaterEqual(free, 0.9 * len(xs) * len(ys))
        self.assertLessEqual(occupied, 0.01 * len(xs) * len(ys))
        # The face row: occupied within 2 cells of the face for 90 % of the width.
        face, rows = self.face_rows_occupied(g)
        self.assertGreaterEqual(face, 0.9 * rows)

    def test_5_the_saved_map_is_a_prior_another_node_starts_with(self):
        """~prior_map: a second obstacle_map_node, its cameras and topics elsewhere, loads the .bt
        of test 3 and publishes, before any frame, a grid that holds the barrier."""
        grids = []
        cond = threading.Condition()

        def on_grid(msg):
            with cond:
                grids.append(msg)
                cond.notify_all()
        sub = rospy.Subscriber("/prior_check/obstacle_grid", OccupancyGrid, on_grid)
        node = subprocess.Popen(
            ["rosrun", "obstacle_map", "obstacle_map_node", "__name:=prior_check", "_prior_map:=" + self.bt,
             "_ack_topic:=/prior_check/frame_ack", "__ns:=/prior_check"])
        try:
            with cond:
                self.assertTrue(cond.wait_for(lambda: grids, WAIT), "no grid from the node with the prior map")
                g = grids[0]
        finally:
            node.terminate()
            node.wait(30)
            sub.unregister()
        self.assertAlmostEqual(g.info.resolution, self.octomap.resolution)
        face, rows = self.face_rows_occupied(g)
        self.assertGreaterEqual(face, 0.9 * rows)


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "obstacle_map_node", ObstacleMapTest)
