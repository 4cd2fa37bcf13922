find_package(GTest REQUIRED)
include(GoogleTest)


# artiplan_tests(MODULE [DEPENDS target...]): one gtest binary per module, from tests/<module>/*.cpp.
function(artiplan_tests module)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT test_sources)
    return()
  endif()
  foreach(dep IN LISTS ARG_DEPENDS)
    if(NOT TARGET ${dep})
      return()
    endif()
  endforeach()
  add_executable(artiplan_${module}_tests ${test_sources})
  target_link_libraries(artiplan_${module}_tests PRIVATE ${ARG_DEPENDS} GTest::gtest_main GTest::gmock)
  target_include_directories(artiplan_${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(artiplan_${module}_tests PRIVATE ${ARTIPLAN_WARNINGS} ${ARTIPLAN_TEST_CODE_OPTIONS})
  target_compile_definitions(artiplan_${module}_tests PRIVATE
      ARTIPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ARTIPLAN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      ARTIPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  artiplan_batch_sources(artiplan_${module}_tests)
  gtest_discover_tests(artiplan_${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

artiplan_tests(pddl DEPENDS artiplan::core)
artiplan_tests(task DEPENDS artiplan::core)
artiplan_tests(search DEPENDS artiplan::core)
artiplan_tests(plan DEPENDS artiplan::core)
artiplan_tests(planner DEPENDS artiplan::core)
artiplan_tests(articulated DEPENDS artiplan::articulated)
if(ARTIPLAN_WITH_PERCEPTION)
  artiplan_tests(perception DEPENDS artiplan::perception)
endif()
if(ARTIPLAN_WITH_ROBOT)
  artiplan_tests(robot DEPENDS artiplan::robot)
endif()
if(ARTIPLAN_HAVE_PIPELINE)
  artiplan_tests(pipeline DEPENDS artiplan::pipeline)
endif()

# Baxter's ROS interface, against a real rosmaster (only when artiplan::ros is built).
if(TARGET artiplan_ros)
  add_subdirectory(ros)
endif()

# The CLI is tested through its own scripted cases (exit codes, outputs).
if(ARTIPLAN_BUILD_TOOLS)
  add_subdirectory(cli)
endif()

# Installs the project into a scratch prefix and builds an outside consumer with find_package(artiplan).
if(NOT ARTIPLAN_SANITIZE)
  add_test(NAME install_and_find_package
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -DCONFIG=$<CONFIG>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
  set_tests_properties(install_and_find_package PROPERTIES LABELS install TIMEOUT 600)
endif()
