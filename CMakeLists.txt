cmake_minimum_required(VERSION 3.16)
project(regolith CXX)

# C++17: ROS 1 message headers do not compile under C++20 (see shared/PLATFORM.md).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(REGOLITH_NATIVE "Tune for the build machine (AVX2/AVX-512, FMA)" ON)
set(REGOLITH_OPT_FLAGS -O3)
if(REGOLITH_NATIVE)
  list(APPEND REGOLITH_OPT_FLAGS -march=native)
endif()
# Python3 must be Debian's: catkin and the urdf config use it (PLATFORM.md pitfalls 1-2).
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "")
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "")

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)

# ROS is optional for the core: without catkin the core library, tools and unit tests still build.
find_package(catkin QUIET COMPONENTS roscpp std_msgs geometry_msgs sensor_msgs visualization_msgs nav_msgs
             message_generation tf2 tf2_ros urdf)
set(REGOLITH_WITH_ROS ${catkin_FOUND})

if(REGOLITH_WITH_ROS)
  file(GLOB REGOLITH_MSGS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/msg ${CMAKE_CURRENT_SOURCE_DIR}/msg/*.msg)
  file(GLOB REGOLITH_SRVS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/srv ${CMAKE_CURRENT_SOURCE_DIR}/srv/*.srv)
  if(REGOLITH_MSGS)
    add_message_files(FILES ${REGOLITH_MSGS})
  endif()
  if(REGOLITH_SRVS)
    add_service_files(FILES ${REGOLITH_SRVS})
  endif()
  if(REGOLITH_MSGS OR REGOLITH_SRVS)
    generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs)
  endif()
  catkin_package(
    INCLUDE_DIRS src/core
    LIBRARIES regolith_core
    CATKIN_DEPENDS roscpp std_msgs geometry_msgs sensor_msgs visualization_msgs nav_msgs message_runtime tf2 tf2_ros urdf)
  set(REGOLITH_BIN_DIR ${CATKIN_DEVEL_PREFIX}/lib/regolith)
else()
  set(REGOLITH_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
  enable_testing()
endif()

# ---------------------------------------------------------------- core (ROS-free)
file(GLOB_RECURSE REGOLITH_CORE_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp)
# The Bullet wheel coupler lives in coupling/bullet_* and is built into its own library.
list(FILTER REGOLITH_CORE_SRC EXCLUDE REGEX ".*/coupling/bullet_.*")
add_library(regolith_core ${REGOLITH_CORE_SRC})
target_include_directories(regolith_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/core)
target_link_libraries(regolith_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp)
target_compile_options(regolith_core PRIVATE ${REGOLITH_OPT_FLAGS} -Wall -Wextra -Wno-maybe-uninitialized)
target_compile_definitions(regolith_core PUBLIC REGOLITH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# Whatever includes the core's Eigen headers must use the same instruction set: with AVX/AVX-512
# Eigen allocates dynamic matrices with its own aligned malloc, and a consumer built without
# -march=native frees them with std::free (heap corruption: "double free or corruption").
if(REGOLITH_NATIVE)
  target_compile_options(regolith_core INTERFACE -march=native)
endif()
set_target_properties(regolith_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ---------------------------------------------------------------- Bullet wheel coupling (ROS-free)
# src/core/coupling/bullet_*.cpp: the rover's rigid bodies in Bullet, built from a URDF (urdfdom).
find_package(Bullet REQUIRED)       # CMake's module; Bullet's CONFIG mode is broken on Debian
find_package(urdfdom REQUIRED)
file(GLOB REGOLITH_BULLET_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/coupling/bullet_*.cpp)
if(REGOLITH_BULLET_SRC)
  add_library(regolith_bullet ${REGOLITH_BULLET_SRC})
  target_include_directories(regolith_bullet PUBLIC ${BULLET_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
  # Bullet in double precision, like the DEM side: Debian ships the *-float64 libraries beside the
  # float ones; every user of the headers then needs BT_USE_DOUBLE_PRECISION (PUBLIC below).
  set(REGOLITH_BULLET_F64)
  foreach(bt_lib BulletDynamics BulletCollision LinearMath)
    find_library(REGOLITH_${bt_lib}_F64 NAMES ${bt_lib}-float64)
    if(REGOLITH_${bt_lib}_F64)
      list(APPEND REGOLITH_BULLET_F64 ${REGOLITH_${bt_lib}_F64})
    endif()
  endforeach()
  list(LENGTH REGOLITH_BULLET_F64 REGOLITH_BULLET_F64_N)
  if(REGOLITH_BULLET_F64_N EQUAL 3)
    target_compile_definitions(regolith_bullet PUBLIC BT_USE_DOUBLE_PRECISION)
    target_link_libraries(regolith_bullet PUBLIC regolith_core ${REGOLITH_BULLET_F64} ${urdfdom_LIBRARIES})
  else()
    message(STATUS "Bullet float64 libraries not found: regolith_bullet uses single precision")
    target_link_libraries(regolith_bullet PUBLIC regolith_core ${BULLET_LIBRARIES} ${urdfdom_LIBRARIES})
  endif()
  target_compile_options(regolith_bullet PRIVATE ${REGOLITH_OPT_FLAGS} -Wall -Wextra)
  set_target_properties(regolith_bullet PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# ---------------------------------------------------------------- ROS-free tools
file(GLOB REGOLITH_TOOLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/tools/*.cpp)
foreach(tool_src ${REGOLITH_TOOLS})
  get_filename_component(tool ${tool_src} NAME_WE)
  add_executable(${tool} ${tool_src})
  target_link_libraries(${tool} regolith_core)
  if(TARGET regolith_bullet AND tool MATCHES "^regolith_(wheel|rover)")
    target_link_libraries(${tool} regolith_bullet)   # tools that drive the Bullet coupling
  endif()
  target_compile_options(${tool} PRIVATE ${REGOLITH_OPT_FLAGS})
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${REGOLITH_BIN_DIR})
endforeach()

# ---------------------------------------------------------------- ROS nodes
if(REGOLITH_WITH_ROS)
  include_directories(${catkin_INCLUDE_DIRS})
  file(GLOB REGOLITH_ROS_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/*.cpp)
  if(REGOLITH_ROS_SRC)
    add_library(regolith_ros ${REGOLITH_ROS_SRC})
    target_link_libraries(regolith_ros PUBLIC regolith_core ${catkin_LIBRARIES})
    if(TARGET regolith_bullet)
      target_link_libraries(regolith_ros PUBLIC regolith_bullet)
    endif()
    add_dependencies(regolith_ros ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
  endif()
  file(GLOB REGOLITH_NODES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/nodes/*.cpp)
  foreach(node_src ${REGOLITH_NODES})
    get_filename_component(node ${node_src} NAME_WE)
    add_executable(${node} ${node_src})
    target_link_libraries(${node} regolith_ros)
    add_dependencies(${node} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
    set_target_properties(${node} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${REGOLITH_BIN_DIR})
  endforeach()
endif()

# ---------------------------------------------------------------- tests
# Every test/unit/test_*.cpp and test/physics/test_*.cpp is one gtest executable (no ROS master).
find_package(GTest REQUIRED)
file(GLOB REGOLITH_GTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/test_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/test/physics/test_*.cpp)
add_custom_target(regolith_tests)
# The concealed-data proofs of the mismatch analysis take minutes of CPU per case: these (gtest
# filters) carry the label "long" (scripts/test.sh leaves them out; run them with `ctest -L long`);
# the rest of each binary runs with the suite.
set(REGOLITH_LONG_PART_test_discrepancy_concealed "*NullSet*:*Adhesion*:*Pair*:*Cementation*")
set(REGOLITH_LONG_PART_test_discrepancy_aor "*Adhesion*")
foreach(test_src ${REGOLITH_GTESTS})
  get_filename_component(test_name ${test_src} NAME_WE)
  add_executable(${test_name} ${test_src})
  target_link_libraries(${test_name} regolith_core GTest::gtest GTest::gtest_main)
  if(test_name MATCHES "^test_(bullet_|wheel_campaign)")   # tests of the Bullet coupling
    target_link_libraries(${test_name} regolith_bullet)
  endif()
  target_compile_options(${test_name} PRIVATE ${REGOLITH_OPT_FLAGS})
  if(DEFINED REGOLITH_LONG_PART_${test_name})
    # the part of the binary that takes minutes of CPU per case carries the label "long"
    set(long_part "${REGOLITH_LONG_PART_${test_name}}")
    add_test(NAME ${test_name} COMMAND ${test_name} --gtest_filter=-${long_part}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    add_test(NAME ${test_name}_long COMMAND ${test_name} --gtest_filter=${long_part}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(${test_name}_long PROPERTIES LABELS long
                         ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
  else()
    add_test(NAME ${test_name} COMMAND ${test_name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  set_tests_properties(${test_name} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
  add_dependencies(regolith_tests ${test_name})
endforeach()
if(REGOLITH_WITH_ROS)
  find_package(rostest QUIET)
  file(GLOB REGOLITH_ROSTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.test)
  if(REGOLITH_ROSTESTS AND NOT rostest_FOUND)
    # The ROS tests are part of the suite: without rostest they would vanish from ctest unseen.
    message(FATAL_ERROR "rostest not found, so test/ros/*.test cannot run; install librostest-dev "
                        "python3-rostest (scripts/install_deps.sh)")
  endif()
  if(rostest_FOUND)
    foreach(rt ${REGOLITH_ROSTESTS})
      get_filename_component(rt_name ${rt} NAME_WE)
      # No --text: with it rostest exits 0 whatever its tests report (its own warning says so).
      add_test(NAME rostest_${rt_name}
               COMMAND ${CMAKE_COMMAND} -E env ROS_HOME=${CMAKE_BINARY_DIR}/ros_home
                       ${CMAKE_BINARY_DIR}/devel/env.sh rostest ${rt})
      # A test script that dies before its first case makes rostest report SUCCESS with no tests.
      set_tests_properties(rostest_${rt_name} PROPERTIES FAIL_REGULAR_EXPRESSION "TESTS: 0[^0-9]")
    endforeach()
  endif()
endif()

# ---- campaigns on Slurm (test/slurm, doc/campaigns.md): the script starts a single-node Slurm of
# its own (munged, slurmctld, slurmd) and runs a small triaxial campaign and a two-slip wheel sweep on it and locally. A
# missing Slurm fails the test (packages slurm-wlm munge, scripts/install_deps.sh).
add_test(NAME slurm_campaign COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/slurm/run_slurm_test.sh ${REGOLITH_BIN_DIR}
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(slurm_campaign PROPERTIES TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
add_dependencies(regolith_tests regolith_triaxial regolith_wheel)

# ---- the mismatch analysis on the campaign runner (test/campaign): in threads, as local
# regolith_triaxial processes and resumed from the campaign folder, the same result.
add_test(NAME explain_campaign COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/campaign/explain_campaign.sh ${REGOLITH_BIN_DIR}
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(explain_campaign PROPERTIES TIMEOUT 900 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
add_dependencies(regolith_tests regolith_explain)
