cmake_minimum_required(VERSION 3.10)
project(hip_learner_py)

find_package(catkin REQUIRED COMPONENTS rospy hip_msgs std_msgs)

# Installs src/hip_learner as a Python package (see setup.py).
catkin_python_setup()

# The venv made by tools/setup.sh (torch and friends) and the models folder,
# exposed to every ROS process through an environment hook of setup.bash.
get_filename_component(_hip_root "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
set(HIP_VENV "${_hip_root}/.venv" CACHE PATH "Python venv with torch for the HIP learner")
set(HIP_MODELS_DIR "${_hip_root}/models" CACHE PATH "Trained models and trajectory library")
execute_process(
  COMMAND ${PYTHON_EXECUTABLE} -c "import sys; print('%d.%d' % sys.version_info[:2])"
  OUTPUT_VARIABLE HIP_PYTHON_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE)
catkin_add_env_hooks(50.hip_venv SHELLS sh DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/env-hooks)

catkin_package(CATKIN_DEPENDS rospy hip_msgs std_msgs)

# The shipped models and library travel with the install space (a robot computer
# gets install/ alone); the env hook points HIP_MODELS_DIR at this copy there.
install(DIRECTORY ${HIP_MODELS_DIR}/
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/models
  FILES_MATCHING PATTERN "*.pt" PATTERN "*.csv" PATTERN "*.md")

catkin_install_python(PROGRAMS
  nodes/scoring_service_node
  nodes/control_service_node
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/scoring_service.test)
endif()
