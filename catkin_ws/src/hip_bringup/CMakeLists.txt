cmake_minimum_required(VERSION 3.10)
project(hip_bringup)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch config worlds rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/demo.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(roslaunch REQUIRED)
  # Every launch file parses and names packages and files that exist.
  roslaunch_add_file_check(launch)
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/husky_sim_node.test)
  add_rostest(test/rostest/husky_sim_lockstep.test)
  add_rostest(test/rostest/hip_costmap_node.test)
  add_rostest(test/rostest/hip_stack.test)
  add_rostest(test/rostest/robot_launch.test)
  add_rostest(test/rostest/oracle_wall.test)
  add_rostest(test/rostest/straight_wall.test)
  add_rostest(test/rostest/bc_stack.test)
  add_rostest(test/rostest/hung_learner.test)
endif()
