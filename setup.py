# Generated install metadata for catkin_python_setup(); do not run directly.
# Every package of src/ (an install space holds only the ones listed: test/system/test_install_space.py).
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=['hrc_tree', 'hrc_tree.ros', 'hrc_tree.ros.standins', 'hrc_tree.sim'],
    package_dir={'': 'src'},
))
