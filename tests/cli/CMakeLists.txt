# End-to-end tests of the plan-solve command: exit codes, outputs and files.
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(cli_test_sources)
  add_executable(artiplan_cli_tests ${cli_test_sources})
  target_link_libraries(artiplan_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_options(artiplan_cli_tests PRIVATE ${ARTIPLAN_WARNINGS} ${ARTIPLAN_TEST_CODE_OPTIONS})
  target_compile_definitions(artiplan_cli_tests PRIVATE PLAN_SOLVE="$<TARGET_FILE:plan-solve>"
      ARTIPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ARTIPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
      $<$<BOOL:${ARTIPLAN_WITH_PERCEPTION}>:ARTIPLAN_HAVE_PERCEPTION=1>
      $<$<BOOL:${ARTIPLAN_WITH_ROBOT}>:ARTIPLAN_HAVE_ROBOT=1>
      $<$<BOOL:${ARTIPLAN_HAVE_PIPELINE}>:ARTIPLAN_HAVE_PIPELINE=1>)
  target_include_directories(artiplan_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARTIPLAN_WITH_ROBOT)  # the independent trajectory witness of tests/robot
    target_link_libraries(artiplan_cli_tests PRIVATE Eigen3::Eigen)
  endif()
  add_dependencies(artiplan_cli_tests plan-solve)
  artiplan_batch_sources(artiplan_cli_tests)
  gtest_discover_tests(artiplan_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
endif()
