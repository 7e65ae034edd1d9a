cmake_minimum_required(VERSION 3.10)
project(hip_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs nav_msgs)

add_message_files(
  FILES
  CollisionEvent.msg
  CostGrid.msg
  EpisodeStatus.msg
  PlanCosts.msg
)
add_service_files(
  FILES
  ResetEpisode.srv
  PredictControl.srv
  ScoreTrajectories.srv
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs nav_msgs)
