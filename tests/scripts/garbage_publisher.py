#!/usr/bin/python3
"""A second publisher of garbage on side topics while a route is walked (tests/garbage_mid_route.test,
issue 19): made by tests/scripts/garbage.py from each topic's first message (a plausible
stand-in where nothing publishes it), one kind after another on every topic, each kind's
messages 20 ms apart, a kind every ~period s of wall time, until shut down. Only kinds that make
a message invalid, so that a node that refuses them as it should goes on as if nothing came.

Private parameters: ~topics ([[topic, kind, ...], ...], kinds of garbage.py), ~period (s of wall
time between kinds, default 1.0), ~sample_timeout (s of wall time to wait for a topic's first
message before a stand-in, default 20)."""
import itertools
import os
import sys
import time

import rosgraph
import roslib.message
import rospy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from garbage import garbage, stand_in  # noqa: E402


def topic_type(master, topic, timeout):
    """The topic's type as the master has it (from its subscribers too), once someone registered it."""
    until = time.monotonic() + timeout
    while time.monotonic() < until and not rospy.is_shutdown():
        known = dict(master.getTopicTypes())
        if topic in known:
            return known[topic]
        time.sleep(0.5)
    return None


def first_messages(classes, timeout):
    """{topic: its first message, or a stand-in if none came within timeout}, all topics at once."""
    samples = {}
    subs = [rospy.Subscriber(t, c, lambda m, t=t: samples.setdefault(t, m), queue_size=1) for t, c in classes.items()]
    until = time.monotonic() + timeout
    while len(samples) < len(classes) and time.monotonic() < until and not rospy.is_shutdown():
        time.sleep(0.1)
    for sub in subs:
        sub.unregister()
    return {t: samples.get(t) or stand_in(c) for t, c in classes.items()}


def main():
    rospy.init_node("garbage_publisher")
    topics = rospy.get_param("~topics")
    period = rospy.get_param("~period", 1.0)
    timeout = rospy.get_param("~sample_timeout", 20.0)
    master = rosgraph.Master(rospy.get_name())
    classes, kinds = {}, {}
    for topic, *kinds_of_topic in topics:
        type_name = topic_type(master, topic, timeout)
        classes[topic] = roslib.message.get_message_class(type_name) if type_name else None
        if classes[topic] is None:
            rospy.logfatal("garbage_publisher: %s has no known type (nothing subscribes or publishes it)", topic)
            sys.exit(1)
        kinds[topic] = kinds_of_topic
    samples = first_messages(classes, timeout)
    plans = [(rospy.Publisher(t, classes[t], queue_size=100), samples[t], kinds[t]) for t in sorted(classes)]
    sent = 0
    for round_ in itertools.count():
        for pub, sample, topic_kinds in plans:
            for msg in garbage(topic_kinds[round_ % len(topic_kinds)], sample):
                if rospy.is_shutdown():
                    return
                pub.publish(msg)
                sent += 1
                time.sleep(0.02)
        rospy.loginfo_throttle(10.0, "garbage_publisher: %d messages on %d topics so far" % (sent, len(plans)))
        time.sleep(period)


if __name__ == "__main__":
    main()
