# The Python package romeo (src/romeo), installed by catkin_python_setup() next to the generated romeo.msg
# and romeo.srv: `from romeo.lockstep import Participant` (docs/fleets.md, "Guidance in the loop"),
# romeo.scenario (docs/scenarios.md).
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["romeo", "romeo.scenario"], package_dir={"": "src"}))
