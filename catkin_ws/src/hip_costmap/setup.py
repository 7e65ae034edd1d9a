# Used by catkin_python_setup(); do not run directly.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(
    **generate_distutils_setup(
        packages=["hip_costmap"],
        package_dir={"": "src"},
        package_data={"hip_costmap": ["_core.pyi", "py.typed"]},  # the compiled module's stubs
    )
)
