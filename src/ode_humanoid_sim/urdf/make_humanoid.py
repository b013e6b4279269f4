#!/usr/bin/python3
"""Writes humanoid.urdf: a NAO-sized humanoid (0.57 m, 5 kg) with primitive collision shapes.

The URDF is generated so that every inertia follows from its link's mass and shape. Run it
again after changing a dimension here:  ./make_humanoid.py > humanoid.urdf
Zero joint angles are the straight standing posture; x forward, y left, z up (REP-103).
"""
import math

HIP_Y = 0.05          # m, hip joint to the body's mid plane
THIGH = 0.100         # m, hip to knee
SHIN = 0.103          # m, knee to ankle
ANKLE_TO_SOLE = 0.046  # m, ankle axis to the sole
SHOULDER = (0.0, 0.105, 0.185)  # m, from base_link
UPPER_ARM, LOWER_ARM = 0.105, 0.110
BASELINE = 0.07       # m, stereo camera baseline

out = []


def inertia_box(m, x, y, z):
    return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)


def inertia_cylinder(m, r, h):  # axis along z
    side = m * (3 * r * r + h * h) / 12
    return (side, side, m * r * r / 2)


def inertia_sphere(m, r):
    i = 2 * m * r * r / 5
    return (i, i, i)


def f(v):
    return " ".join("%.10g" % x for x in v)


def link(name, mass=None, com=(0, 0, 0), inertia=None, shape=None, shape_at=(0, 0, 0)):
    out.append('  <link name="%s">' % name)
    if mass is not None:
        ixx, iyy, izz = inertia
        out.append('    <inertial>\n      <origin xyz="%s" rpy="0 0 0"/>\n      <mass value="%g"/>\n'
                   '      <inertia ixx="%.6g" ixy="0" ixz="0" iyy="%.6g" iyz="0" izz="%.6g"/>\n'
                   '    </inertial>' % (f(com), mass, ixx, iyy, izz))
    if shape is not None:
        for tag in ("visual", "collision"):
            out.append('    <%s>\n      <origin xyz="%s" rpy="0 0 0"/>\n      <geometry>%s</geometry>\n'
                       '    </%s>' % (tag, f(shape_at), shape, tag))
    out.append('  </link>')


def joint(name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None, limits=None):
    out.append('  <joint name="%s" type="%s">' % (name, kind))
    out.append('    <parent link="%s"/>\n    <child link="%s"/>' % (parent, child))
    out.append('    <origin xyz="%s" rpy="%s"/>' % (f(xyz), f(rpy)))
    if axis:
        out.append('    <axis xyz="%s"/>' % f(axis))
    if limits:
        lower, upper, effort, velocity = limits
        out.append('    <limit lower="%g" upper="%g" effort="%g" velocity="%g"/>'
                   % (lower, upper, effort, velocity))
        out.append('    <dynamics damping="0.1" friction="0.0"/>')
    out.append('  </joint>')


def box(x, y, z):
    return '<box size="%s"/>' % f((x, y, z))


def cylinder(r, h):
    return '<cylinder radius="%g" length="%g"/>' % (r, h)


def sphere(r):
    return '<sphere radius="%g"/>' % r


def mirror(lower, upper, side):
    """Limits of a roll or yaw joint, given for the left side."""
    return (lower, upper) if side > 0 else (-upper, -lower)


def leg(prefix, side):
    y = side * HIP_Y
    yaw_lo, yaw_hi = mirror(-0.75, 0.75, side)
    roll_lo, roll_hi = mirror(-0.38, 0.79, side)
    ankle_lo, ankle_hi = mirror(-0.39, 0.77, side)
    joint(prefix + "hip_yaw", "revolute", "base_link", prefix + "hip_yaw_link", (0, y, 0),
          axis=(0, 0, 1), limits=(yaw_lo, yaw_hi, 6, 6))
    link(prefix + "hip_yaw_link", 0.07, inertia=inertia_sphere(0.07, 0.025))
    joint(prefix + "hip_roll", "revolute", prefix + "hip_yaw_link", prefix + "hip_roll_link",
          axis=(1, 0, 0), limits=(roll_lo, roll_hi, 10, 6))
    link(prefix + "hip_roll_link", 0.14, inertia=inertia_sphere(0.14, 0.03))
    joint(prefix + "hip_pitch", "revolute", prefix + "hip_roll_link", prefix + "thigh",
          axis=(0, 1, 0), limits=(-1.77, 0.48, 10, 6))
    link(prefix + "thigh", 0.40, (0, 0, -THIGH / 2), inertia_cylinder(0.40, 0.03, THIGH),
         cylinder(0.03, THIGH * 0.7), (0, 0, -THIGH / 2))
    joint(prefix + "knee", "revolute", prefix + "thigh", prefix + "shin", (0, 0, -THIGH),
          axis=(0, 1, 0), limits=(-0.09, 2.11, 10, 6))
    link(prefix + "shin", 0.30, (0, 0, -SHIN / 2), inertia_cylinder(0.30, 0.028, SHIN),
         cylinder(0.028, SHIN * 0.7), (0, 0, -SHIN / 2))
    joint(prefix + "ankle_pitch", "revolute", prefix + "shin", prefix + "ankle_link", (0, 0, -SHIN),
          axis=(0, 1, 0), limits=(-1.19, 0.92, 10, 6))
    link(prefix + "ankle_link", 0.13, inertia=inertia_sphere(0.13, 0.025))
    joint(prefix + "ankle_roll", "revolute", prefix + "ankle_link", prefix + "foot",
          axis=(1, 0, 0), limits=(ankle_lo, ankle_hi, 10, 6))
    foot = (0.16, 0.09, 0.03)
    foot_at = (0.02, 0, -ANKLE_TO_SOLE + foot[2] / 2)
    link(prefix + "foot", 0.17, foot_at, inertia_box(0.17, *foot), box(*foot), foot_at)
    joint(prefix + "sole_joint", "fixed", prefix + "foot", prefix + "sole", (0, 0, -ANKLE_TO_SOLE))
    link(prefix + "sole")


def arm(prefix, side):
    roll_lo, roll_hi = mirror(-0.31, 1.33, side)
    x, y, z = SHOULDER
    joint(prefix + "shoulder_pitch", "revolute", "base_link", prefix + "shoulder_link",
          (x, side * y, z), axis=(0, 1, 0), limits=(-2.08, 2.08, 4, 8))
    link(prefix + "shoulder_link", 0.07, inertia=inertia_sphere(0.07, 0.02))
    joint(prefix + "shoulder_roll", "revolute", prefix + "shoulder_link", prefix + "upper_arm",
          axis=(1, 0, 0), limits=(roll_lo, roll_hi, 4, 8))
    link(prefix + "upper_arm", 0.16, (0, 0, -UPPER_ARM / 2),
         inertia_cylinder(0.16, 0.025, UPPER_ARM), cylinder(0.025, UPPER_ARM * 0.8),
         (0, 0, -UPPER_ARM / 2))
    joint(prefix + "elbow", "revolute", prefix + "upper_arm", prefix + "lower_arm",
          (0, 0, -UPPER_ARM), axis=(0, 1, 0), limits=(-1.54, 0.0, 4, 8))
    link(prefix + "lower_arm", 0.25, (0, 0, -LOWER_ARM / 2),
         inertia_cylinder(0.25, 0.022, LOWER_ARM), cylinder(0.022, LOWER_ARM * 0.8),
         (0, 0, -LOWER_ARM / 2))


def main():
    out.append('<?xml version="1.0"?>')
    out.append('<!-- Generated by make_humanoid.py; edit that, not this. -->')
    out.append('<robot name="ril_humanoid">')
    trunk = (0.09, 0.14, 0.16)
    link("base_link", 1.2, (0, 0, 0.09), inertia_box(1.2, *trunk), box(*trunk), (0, 0, 0.10))
    joint("torso_joint", "fixed", "base_link", "torso", (0, 0, 0.085))
    link("torso")
    joint("head_yaw", "revolute", "base_link", "neck", (0, 0, 0.20), axis=(0, 0, 1),
          limits=(-2.08, 2.08, 2, 8))
    link("neck", 0.07, (0, 0, 0.01), inertia_cylinder(0.07, 0.015, 0.03))
    joint("head_pitch", "revolute", "neck", "head", (0, 0, 0.02), axis=(0, 1, 0),
          limits=(-0.67, 0.51, 2, 8))
    link("head", 0.52, (0, 0, 0.06), inertia_sphere(0.52, 0.06), sphere(0.06), (0, 0, 0.06))
    joint("gaze_joint", "fixed", "head", "gaze", (0.05, 0, 0.065))
    link("gaze")
    for side, name in ((1, "left"), (-1, "right")):
        joint("stereo_%s_joint" % name, "fixed", "head", "stereo_%s_link" % name,
              (0.055, side * BASELINE / 2, 0.065))
        link("stereo_%s_link" % name)
        # REP-103 optical frame: z forward, x right, y down.
        joint("stereo_%s_optical_joint" % name, "fixed", "stereo_%s_link" % name,
              "stereo_%s_optical_frame" % name, rpy=(-math.pi / 2, 0, -math.pi / 2))
        link("stereo_%s_optical_frame" % name)
    leg("l_", 1)
    leg("r_", -1)
    arm("l_", 1)
    arm("r_", -1)
    out.append('</robot>')
    print("\n".join(out))


if __name__ == "__main__":
    main()
