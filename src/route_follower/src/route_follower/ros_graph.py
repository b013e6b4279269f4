"""The running ROS graph as the master knows it (the ROS side of the module; rosgraph)."""
import time
import xmlrpc.client
from xmlrpc.client import ServerProxy

import rosgraph
import rospy


def wait_for_subscriber(topic, node, seconds):
    """Waits up to `seconds` of wall time until `node` subscribes to `topic` (both resolved
    names). True when it does; False on timeout or shutdown.

    A client that sends a goal whose result may come at once (a refused route) waits so for
    the node that must hear the result: actionlib's result topic is not latched."""
    master = rosgraph.Master(rospy.get_name())
    until = time.monotonic() + seconds
    while time.monotonic() < until and not rospy.is_shutdown():
        _, subscribers, _ = master.getSystemState()
        if any(t == topic and node in nodes for t, nodes in subscribers) and _connected(master, node, topic):
            return True
        time.sleep(0.1)
    return False


def _connected(master, node, topic):
    """Whether `node` holds a live inbound connection on `topic` (its own bus information):
    registered at the master is not yet connected to the publisher, and a message published
    before the connection is up is lost."""
    try:
        code, _, bus = ServerProxy(master.lookupNode(node)).getBusInfo(rospy.get_name())
    except (OSError, rosgraph.MasterError):
        return False
    return code == 1 and any(len(c) > 5 and c[2] == "i" and c[4] == topic and c[5] for c in bus)


def node_pid(node):
    """The process id of a running node (XML-RPC getPid), or None: not registered, or
    registered by a process that has gone (a node killed with SIGKILL stays registered)."""
    try:
        code, _, pid = ServerProxy(rosgraph.Master(rospy.get_name()).lookupNode(node)).getPid(rospy.get_name())
        return pid if code == 1 else None
    except (OSError, xmlrpc.client.Error, rosgraph.MasterError):
        return None


def wait_for_end(node, seconds):
    """Waits up to `seconds` of wall time until `node` has left the graph (no publication,
    subscription or service registered). True when it has."""
    master = rosgraph.Master(rospy.get_name())
    until = time.monotonic() + seconds
    while time.monotonic() < until:
        if not any(node in nodes for kind in master.getSystemState() for _, nodes in kind):
            return True
        time.sleep(0.1)
    return False
