cmake_minimum_required(VERSION 3.10)
project(hip_grid)

# Every target of this package (the tests; the header compiles in its users): warnings are errors.
add_compile_options(-Wall -Wextra -Werror)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)

# Header-only: dependents get include/ (and Eigen's) through find_package(catkin COMPONENTS hip_grid).
catkin_package(
  INCLUDE_DIRS include
  DEPENDS EIGEN3
)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_grid test/test_grid.cpp)
  target_include_directories(test_grid PRIVATE include ${EIGEN3_INCLUDE_DIRS})
  target_link_libraries(test_grid GTest::gtest_main)
  catkin_add_gtest(test_stamp test/test_stamp.cpp)
  target_include_directories(test_stamp PRIVATE include ${EIGEN3_INCLUDE_DIRS})
  target_link_libraries(test_stamp GTest::gtest_main)
  catkin_add_gtest(test_param_table test/test_param_table.cpp)
  target_include_directories(test_param_table PRIVATE include)
  target_link_libraries(test_param_table GTest::gtest_main)
  catkin_add_gtest(test_rate_counter test/test_rate_counter.cpp)
  target_include_directories(test_rate_counter PRIVATE include)
  target_link_libraries(test_rate_counter GTest::gtest_main)
endif()
