cmake_minimum_required(VERSION 3.10)
project(husky_sim)

# Every target of this package (core, node, bindings, tests): warnings are errors.
add_compile_options(-Wall -Wextra -Werror)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(_ros_deps roscpp rosgraph_msgs geometry_msgs nav_msgs sensor_msgs std_msgs std_srvs
  visualization_msgs tf2_ros hip_msgs hip_grid move_base_msgs)
find_package(catkin REQUIRED COMPONENTS ${_ros_deps})
catkin_python_setup()
find_package(Eigen3 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Bullet REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS ${_ros_deps}
  DEPENDS EIGEN3 BULLET
)

# ROS-free core: physics, sensors, collision heuristics. No roscpp here.
add_library(${PROJECT_NAME}_core
  src/collision_heuristics.cpp
  src/physics.cpp
  src/ray_scene.cpp
  src/sensors.cpp
  src/simulator.cpp
  src/terrain.cpp
  src/world.cpp
  src/world_spec.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include ${hip_grid_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS}
  PRIVATE ${BULLET_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core PRIVATE embree ${BULLET_LIBRARIES} ${YAML_CPP_LIBRARIES})

# The ROS node: message conversion and timing over the core.
# Core <-> message conversions (message types only: testable without a master).
add_library(${PROJECT_NAME}_conversions src/conversions.cpp)
target_include_directories(${PROJECT_NAME}_conversions PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_conversions PUBLIC ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_conversions ${catkin_EXPORTED_TARGETS})

add_executable(husky_sim_node nodes/husky_sim_node.cpp)
target_include_directories(husky_sim_node PRIVATE ${catkin_INCLUDE_DIRS})
# /diagnostics: the node alone.
find_package(diagnostic_updater REQUIRED)
target_include_directories(husky_sim_node PRIVATE ${diagnostic_updater_INCLUDE_DIRS})
target_link_libraries(husky_sim_node ${PROJECT_NAME}_conversions ${catkin_LIBRARIES}
  ${diagnostic_updater_LIBRARIES})
add_dependencies(husky_sim_node ${catkin_EXPORTED_TARGETS})
install(TARGETS husky_sim_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Python module husky_sim._core, placed inside the husky_sim Python package of
# the devel and install spaces.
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
  # The shipped worlds live in hip_bringup; tests load them from the source tree.
  set(_worlds "${CMAKE_CURRENT_SOURCE_DIR}/../hip_bringup/worlds")
  foreach(name collision_heuristics world_spec world sensors simulator)
    catkin_add_gtest(test_${name} test/test_${name}.cpp)
    target_link_libraries(test_${name} ${PROJECT_NAME}_core GTest::gtest_main)
    target_compile_definitions(test_${name} PRIVATE HIP_WORLDS_DIR="${_worlds}")
  endforeach()
  catkin_add_gtest(test_husky_sim_conversions test/test_conversions.cpp)
  target_link_libraries(test_husky_sim_conversions ${PROJECT_NAME}_conversions GTest::gtest_main)
  target_compile_definitions(test_husky_sim_conversions PRIVATE HIP_WORLDS_DIR="${_worlds}")
endif()
