# libFuzzer target for the PDDL parser (top-level option ARTIPLAN_FUZZ=ON, compiler clang).
# The parser sources are compiled straight into the fuzzer so that all of them carry the instrumentation.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "ARTIPLAN_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++); no fuzz targets")
  return()
endif()

file(GLOB pddl_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/pddl/*.cpp)
add_executable(fuzz_parser fuzz_parser.cpp ${pddl_sources})
target_include_directories(fuzz_parser PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src/pddl)
target_compile_options(fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer ${ARTIPLAN_WARNINGS})
target_link_options(fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)

# A short run over the seed corpus: catches crashes, leaks and hangs (-timeout) in CI.
# New inputs go to the first corpus directory, a scratch one in the build tree (the seeds stay untouched).
if(ARTIPLAN_BUILD_TESTS)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus)
  add_test(NAME fuzz_parser_smoke
           COMMAND fuzz_parser -max_total_time=10 -timeout=5 -max_len=4096 -rss_limit_mb=1024
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  set_tests_properties(fuzz_parser_smoke PROPERTIES LABELS fuzz TIMEOUT 120)
endif()
