# The Python side of behavior_core (catkin_python_setup): what Python tools read from a running
# executor's /tree_state.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["behavior_core"], package_dir={"": "src"}))
