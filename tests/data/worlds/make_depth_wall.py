#!/usr/bin/python3
"""Writes depth_wall.world and dots.png: a random-dot wall on flat ground for the stereo depth
test (tests/scripts/test_sim_stereo_depth.py). Run it again to regenerate them."""
import pathlib

import cv2
import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
WALL_X = 6.0          # m, centre of the wall
THICKNESS = 0.1       # m, so the face the cameras see is at x = 5.95

rng = np.random.default_rng(12345)
dots = (rng.random((64, 64)) * 255).astype(np.uint8)
cv2.imwrite(str(HERE / "dots.png"), cv2.cvtColor(dots, cv2.COLOR_GRAY2BGR))
(HERE / "depth_wall.world").write_text(f"""<?xml version="1.0"?>
<sdf version="1.7" xmlns:ril="https://example.org/ril">
  <world name="depth_wall">
    <ril:city pitch="2.0" street_width="0.8"/>
    <model name="wall">
      <static>true</static>
      <pose>{WALL_X} 0 1 0 0 0</pose>
      <link name="link">
        <collision name="collision"><geometry><box><size>{THICKNESS} 6 2</size></box></geometry></collision>
        <visual name="visual">
          <geometry><box><size>{THICKNESS} 6 2</size></box></geometry>
          <material><diffuse>1 1 1 1</diffuse><pbr><metal><albedo_map>dots.png</albedo_map></metal></pbr></material>
          <ril:texture tile="1.0"/>
        </visual>
      </link>
    </model>
  </world>
</sdf>
""")
