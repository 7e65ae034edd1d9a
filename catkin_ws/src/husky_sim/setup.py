# Used by catkin_python_setup(); do not run directly.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(
    **generate_distutils_setup(
        packages=["husky_sim"],
        package_dir={"": "src"},
        package_data={"husky_sim": ["_core.pyi", "py.typed"]},  # the compiled module's stubs
    )
)
