"""Garbage for any ROS message type, made from a sample of the topic (or a plausible stand-in):
each kind a way a real publisher goes wrong (tests/scripts/test_topic_garbage.py)."""
import copy
import math

import genpy
import rospy
from sensor_msgs.msg import CameraInfo, Image

# kind -> what it is; the order they are sent in.
KINDS = {
    "nan": "every float NaN (poses, intrinsics, grid origins)",
    "inf": "every float +inf",
    "empty": "a default message: empty images and arrays, zero quaternions, no frame",
    "truncated": "every array and byte string cut to half (an image's data shorter than its rows)",
    "sizes": "every integer doubled (an image's or a camera_info's width and height contradicting the data and the other topics)",
    "frame": "the frames renamed to ones tf does not know",
    "backwards": "stamps 200 s ahead, then 100 s, then the sample's own: time going back twice (a bag looped)",
    "burst": "the sample 100 times within 0.1 s (10x the normal rate and more)",
}
BURST = 100


def stand_in(cls):
    """A plausible message of `cls` when the topic gave no sample: a small image, a camera's
    intrinsics, else the default message."""
    msg = cls()
    if isinstance(msg, Image):
        msg.width, msg.height, msg.encoding, msg.step = 64, 48, "rgb8", 64 * 3
        msg.data = bytes(64 * 48 * 3)
    elif isinstance(msg, CameraInfo):
        msg.width, msg.height = 640, 480
        msg.K = [400.0, 0, 320, 0, 400.0, 240, 0, 0, 1]
        msg.P = [400.0, 0, 320, 0, 0, 400.0, 240, 0, 0, 0, 1, 0]
    if hasattr(msg, "header"):
        msg.header.frame_id = "odom"
    return msg


def _map(msg, leaf):
    """`msg` with leaf(name, type, value) applied to every primitive field and array,
    recursively (an array of messages after its items)."""
    for name, kind in zip(msg.__slots__, msg._slot_types):
        value = getattr(msg, name)
        if isinstance(value, genpy.Message):
            _map(value, leaf)
            continue
        if isinstance(value, (list, tuple)) and value and isinstance(value[0], genpy.Message):
            for item in value:
                _map(item, leaf)
        setattr(msg, name, leaf(name, kind, value))
    return msg


def _floats(x):
    def leaf(_name, kind, value):
        if kind.split("[")[0] in ("float32", "float64"):
            return [x] * len(value) if "[" in kind else x
        return value
    return leaf


def _truncated(_name, kind, value):
    if kind.endswith("[]") or (kind == "string" and value):  # fixed-size arrays (float64[36]): rospy would not send them
        return value[:len(value) // 2]
    return value


def _sizes(_name, kind, value):
    if kind in ("int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64") and value:
        limit = 2 ** (int("".join(c for c in kind if c.isdigit())) - (0 if kind.startswith("u") else 1)) - 1
        return min(value * 2, limit)
    return value


def _renamed(name, _kind, value):
    return "garbage_frame" if name in ("frame_id", "child_frame_id") else value


def _shifted(seconds):
    """Every stamp (and rosgraph_msgs/Clock's clock) moved by `seconds`."""
    def leaf(_name, kind, value):
        return rospy.Time.from_sec(value.to_sec() + seconds) if kind == "time" else value
    return leaf


def garbage(kind, sample):
    """The messages to publish for `kind`, made from `sample` (left unchanged)."""
    make = lambda: copy.deepcopy(sample)  # noqa: E731
    if kind == "nan":
        return [_map(make(), _floats(math.nan))] * 5
    if kind == "inf":
        return [_map(make(), _floats(math.inf))] * 5
    if kind == "empty":
        return [type(sample)()] * 5
    if kind == "truncated":
        return [_map(make(), _truncated)] * 5
    if kind == "sizes":
        return [_map(make(), _sizes)] * 5
    if kind == "frame":
        return [_map(make(), _renamed)] * 5
    if kind == "backwards":
        return [_map(make(), _shifted(200.0))] * 3 + [_map(make(), _shifted(100.0))] * 3 + [sample] * 3
    if kind == "burst":
        return [sample] * BURST
    raise ValueError("unknown kind of garbage %r" % kind)
