#!/usr/bin/python3
"""Before the route demo starts anything: every node of the launch file can be found.

Usage: demo_preflight.py LAUNCH_FILE [name:=value ...]

Loads the launch file as roslaunch would (with the same arguments) and looks up each node's
package and executable. A missing one is named with what provides it, and the demo stops at
once instead of running without the node: roslaunch itself only logs a node it cannot start
and goes on. Exits 0 when every node is there, 1 otherwise (2 when the file cannot be read).
"""
import sys

import roslaunch.config
import roslaunch.core
import roslaunch.xmlloader
import roslib.packages
import rospkg


def main():
    if len(sys.argv) < 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    launch_file = sys.argv[1]
    sys.argv = ["roslaunch", *sys.argv[2:]]  # the loader reads its name:=value arguments there
    try:
        config = roslaunch.config.load_config_default([launch_file], None, loader=roslaunch.xmlloader.XmlLoader(),
                                                      assign_machines=False)
    except roslaunch.core.RLException as error:
        print("demo: %s: %s" % (launch_file, error), file=sys.stderr)
        return 2
    missing = []
    for node in config.nodes:
        try:
            found = roslib.packages.find_node(node.package, node.type)
        except rospkg.ResourceNotFound:
            missing.append("node %s: no ROS package '%s' (built, or installed from scripts/debian-packages.txt?)"
                           % (node.name, node.package))
            continue
        if not found:
            missing.append("node %s: package '%s' has no executable '%s'" % (node.name, node.package, node.type))
    for line in missing:
        print("demo: cannot start %s" % line, file=sys.stderr)
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
