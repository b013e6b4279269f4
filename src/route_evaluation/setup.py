# The package's Python module (route_evaluation: city_world, report), for catkin_python_setup.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["route_evaluation"], package_dir={"": "src"}))
