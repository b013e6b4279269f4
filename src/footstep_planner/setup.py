# The package's Python module (footstep_planner: city_world, report), for catkin_python_setup.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["footstep_planner"], package_dir={"": "src"}))
