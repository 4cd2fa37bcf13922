cmake_minimum_required(VERSION 3.25)
project(artiplan VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Embedded classical planner with a PDDL front end, for articulated-object manipulation")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(ARTIPLAN_BUILD_TESTS "Build the unit tests" ON)
option(ARTIPLAN_BUILD_TOOLS "Build plan-solve and the benchmark tools" ON)
option(ARTIPLAN_BUILD_BENCHMARKS "Build the benchmark, experiment and perception-accuracy tools" ON)
option(ARTIPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARTIPLAN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(ARTIPLAN_BATCH_SOURCES "Compile each library's, tool's and test program's files in batches (unity build)" ON)

# Optional robot-side modules: ON by default when their packages are found.
find_package(OpenCV 4 QUIET COMPONENTS core imgproc imgcodecs calib3d)
find_package(apriltag 3.3 QUIET)
find_package(Eigen3 3.4 QUIET NO_MODULE)
find_package(urdfdom QUIET) # urdfdom ships no version file: never pass a version
find_package(nlohmann_json 3 REQUIRED)
find_package(fcl 0.7 QUIET)  # collision checking for artiplan::robot (imported target `fcl`)
find_package(ompl QUIET)     # transit planning for artiplan::robot (variables only, no imported target)
set(_have_perception OFF)
if(OpenCV_FOUND AND apriltag_FOUND AND nlohmann_json_FOUND)
  set(_have_perception ON)
endif()
set(_have_robot OFF)
if(Eigen3_FOUND AND urdfdom_FOUND AND nlohmann_json_FOUND AND fcl_FOUND AND OMPL_FOUND)
  set(_have_robot ON)
endif()
option(ARTIPLAN_WITH_PERCEPTION "Build artiplan::perception (OpenCV + AprilTag)" ${_have_perception})
option(ARTIPLAN_WITH_ROBOT "Build artiplan::robot (Eigen + urdfdom + FCL + OMPL)" ${_have_robot})

set(ARTIPLAN_WARNINGS -Wall -Wextra -Wpedantic)
# For the tests' own code, which runs only briefly: -O1 in Release saves a fifth of its compile time; the libraries
# it calls keep the build type's optimisation. (Not for plan-solve: at -O1 its start-up is 10 % slower.)
set(ARTIPLAN_TEST_CODE_OPTIONS $<$<CONFIG:Release>:-O1>)
# g++ 12 reports -Wrestrict inside libstdc++'s own std::string concatenation at -O2 (GCC bug 105329, fixed in
# 13): a false positive in the standard headers, not in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND ARTIPLAN_WARNINGS -Wno-restrict)
endif()
if(ARTIPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/ArtiplanModule.cmake)

# ---- the planner core: standard library only ---------------------------------------------------
artiplan_module(core DIRS pddl task search plan planner)
# The interleaved portfolio runs its stages on threads (one at a time).
find_package(Threads REQUIRED)
target_link_libraries(artiplan_core PUBLIC Threads::Threads)

# ---- articulated objects: core only ------------------------------------------------------------
artiplan_module(articulated DIRS articulated DEPENDS artiplan::core)
# JSON is read inside the module only (header-only library; nothing of it in our headers).
if(TARGET artiplan_articulated)
  target_link_libraries(artiplan_articulated PRIVATE nlohmann_json::nlohmann_json)
endif()

if(ARTIPLAN_WITH_PERCEPTION)
  artiplan_module(perception DIRS perception
                  DEPENDS artiplan::articulated apriltag::apriltag ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
endif()
if(ARTIPLAN_WITH_ROBOT)
  artiplan_module(robot DIRS robot
                  DEPENDS artiplan::articulated Eigen3::Eigen urdfdom::urdfdom_model nlohmann_json::nlohmann_json)
  # FCL and OMPL stay inside the module: no header of ours includes them. OMPL_LIBRARIES also lists Boost's
  # unversioned .so files, which Debian ships only in the Boost -dev packages; libompl.so needs just its own
  # (versioned) Boost libraries, found through its DT_NEEDED entries.
  if(TARGET artiplan_robot)
    find_library(ARTIPLAN_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
    target_link_libraries(artiplan_robot PRIVATE fcl ${ARTIPLAN_OMPL_LIBRARY})
    target_include_directories(artiplan_robot SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  endif()
endif()
if(ARTIPLAN_WITH_PERCEPTION AND ARTIPLAN_WITH_ROBOT)
  artiplan_module(pipeline DIRS pipeline DEPENDS artiplan::perception artiplan::robot)
  if(TARGET artiplan_pipeline)
    set(ARTIPLAN_HAVE_PIPELINE ON)
  endif()
endif()

# ---- Baxter's ROS 1 interface: optional, ON when Debian's ROS 1 packages are found (src/ros/CMakeLists.txt)
add_subdirectory(src/ros)

if(ARTIPLAN_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(ARTIPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(ARTIPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- installation and the find_package(artiplan) package --------------------------------------
install(DIRECTORY include/artiplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY domains/ DESTINATION ${CMAKE_INSTALL_DATADIR}/artiplan/domains)
foreach(data_dir robots data)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${data_dir})
    install(DIRECTORY ${data_dir}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/artiplan/${data_dir})
  endif()
endforeach()
install(EXPORT artiplanTargets NAMESPACE artiplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/artiplan)
configure_package_config_file(cmake/artiplanConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/artiplanConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/artiplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/artiplanConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/artiplanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/artiplanConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/artiplan)

message(STATUS "artiplan ${PROJECT_VERSION}: perception=${ARTIPLAN_WITH_PERCEPTION} robot=${ARTIPLAN_WITH_ROBOT} "
               "ros=${ARTIPLAN_WITH_ROS} "
               "sanitize=${ARTIPLAN_SANITIZE}")
