cmake_minimum_required(VERSION 3.10)
project(hip_costmap)

# Every target of this package (core, node, bindings, tests): warnings are errors.
add_compile_options(-Wall -Wextra -Werror)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(_ros_deps roscpp sensor_msgs nav_msgs visualization_msgs geometry_msgs std_msgs std_srvs tf2_ros hip_msgs
  hip_grid)
find_package(catkin REQUIRED COMPONENTS ${_ros_deps})
catkin_python_setup()
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_conversions
  CATKIN_DEPENDS ${_ros_deps}
  DEPENDS EIGEN3 OCTOMAP
)

# ROS-free core: occupancy, traversability grid, inflation, normalisation.
add_library(${PROJECT_NAME}_core
  src/cell_features.cpp
  src/cost_grid.cpp
  src/grass_classifier.cpp
  src/inflation.cpp
  src/costmap_params.cpp
  src/min_filter.cpp
  src/obstacle_layer.cpp
  src/traversability_map.cpp
  src/voxel_store.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include ${hip_grid_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS}
  ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core PUBLIC ${OCTOMAP_LIBRARIES})

# Message <-> core conversions (message types only: testable without a master).
add_library(${PROJECT_NAME}_conversions src/conversions.cpp)
target_include_directories(${PROJECT_NAME}_conversions PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_conversions PUBLIC ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_conversions ${catkin_EXPORTED_TARGETS})

# The ROS node: wiring and timing over the core.
add_executable(hip_costmap_node nodes/hip_costmap_node.cpp)
target_include_directories(hip_costmap_node PRIVATE ${catkin_INCLUDE_DIRS})
# /diagnostics: the node alone.
find_package(diagnostic_updater REQUIRED)
target_include_directories(hip_costmap_node PRIVATE ${diagnostic_updater_INCLUDE_DIRS})
target_link_libraries(hip_costmap_node ${PROJECT_NAME}_conversions ${catkin_LIBRARIES}
  ${diagnostic_updater_LIBRARIES})
add_dependencies(hip_costmap_node ${catkin_EXPORTED_TARGETS})
install(TARGETS hip_costmap_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Python module hip_costmap._core inside the hip_costmap Python package.
set(PYBIND11_PYTHON_VERSION 3)
find_package(pybind11 REQUIRED)
# (target names are global in a catkin workspace: ${PROJECT_NAME}_py, file _core)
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
  foreach(name cell_features grass_classifier inflation cost_grid traversability_map voxel_store
               warning_throttle)
    catkin_add_gtest(test_${name} test/test_${name}.cpp)
    target_link_libraries(test_${name} ${PROJECT_NAME}_core GTest::gtest_main)
  endforeach()
  catkin_add_gtest(test_conversions test/test_conversions.cpp)
  target_link_libraries(test_conversions ${PROJECT_NAME}_conversions GTest::gtest_main)
endif()
