# The package's Python module (route_follower: ros_graph), for catkin_python_setup.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["route_follower"], package_dir={"": "src"}))
