cmake_minimum_required(VERSION 3.10)
project(hip_planner)

# Every target of this package (core, node, bindings, tests): warnings are errors.
add_compile_options(-Wall -Wextra -Werror)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(_ros_deps roscpp actionlib move_base_msgs dynamic_reconfigure geometry_msgs nav_msgs visualization_msgs tf2_ros
  tf2_geometry_msgs hip_msgs
  hip_costmap hip_grid)
find_package(catkin REQUIRED COMPONENTS ${_ros_deps})
catkin_python_setup()
find_package(Eigen3 REQUIRED)
# rqt_reconfigure's runtime parameters: cfg/Planner.cfg -> hip_planner/PlannerConfig.h
generate_dynamic_reconfigure_options(cfg/Planner.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS ${_ros_deps}
  DEPENDS EIGEN3
)

# ROS-free core: trajectory library, cost terms, PID tracking, baselines.
add_library(${PROJECT_NAME}_core
  src/cost_to_go.cpp
  src/directive_cost.cpp
  src/global_lethal_layer.cpp
  src/global_planner.cpp
  src/hybrid_planner.cpp
  src/methods.cpp
  src/navigator.cpp
  src/navigator_params.cpp
  src/node_params.cpp
  src/pid_tracker.cpp
  src/recovery.cpp
  src/trajectory_library.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include ${hip_grid_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# Message <-> core conversions (message types only: testable without a master).
add_library(${PROJECT_NAME}_conversions src/conversions.cpp)
target_include_directories(${PROJECT_NAME}_conversions PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_conversions PUBLIC ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_conversions ${catkin_EXPORTED_TARGETS})

# The ROS node: wiring, service calls and timing over the core.
add_executable(hip_planner_node nodes/hip_planner_node.cpp)
target_include_directories(hip_planner_node PRIVATE ${catkin_INCLUDE_DIRS})
# /diagnostics: the node alone (the core and its Python module do not need it).
find_package(diagnostic_updater REQUIRED)
target_include_directories(hip_planner_node PRIVATE ${diagnostic_updater_INCLUDE_DIRS})
target_link_libraries(hip_planner_node ${PROJECT_NAME}_conversions ${catkin_LIBRARIES}
  ${diagnostic_updater_LIBRARIES})
add_dependencies(hip_planner_node ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_gencfg)
install(TARGETS hip_planner_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Python module hip_planner._core (the Navigator) inside the hip_planner Python package.
set(PYBIND11_PYTHON_VERSION 3)
find_package(pybind11 REQUIRED)
pybind11_add_module(${PROJECT_NAME}_py python/bindings.cpp)
target_link_libraries(${PROJECT_NAME}_py PRIVATE ${PROJECT_NAME}_core)
set_target_properties(${PROJECT_NAME}_py PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})
install(TARGETS ${PROJECT_NAME}_py LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_conversions
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(name cost_to_go directive_cost trajectory_library hybrid_planner pid_tracker global_planner methods
      navigator recovery global_lethal_layer)
    catkin_add_gtest(test_${name} test/test_${name}.cpp)
    target_link_libraries(test_${name} ${PROJECT_NAME}_core GTest::gtest_main)
  endforeach()
  catkin_add_gtest(test_hip_planner_conversions test/test_conversions.cpp)
  target_link_libraries(test_hip_planner_conversions ${PROJECT_NAME}_conversions GTest::gtest_main)
endif()
