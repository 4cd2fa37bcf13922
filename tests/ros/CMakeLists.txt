# The ROS tests: against a rosmaster the test binary starts on a free loopback port (support/ros_environment.cpp),
# with the node run as a child process. The support code includes ROS headers and is built as C++17.
file(GLOB _support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(artiplan_ros_test_support STATIC ${_support})
set_target_properties(artiplan_ros_test_support PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(artiplan_ros_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(artiplan_ros_test_support PUBLIC artiplan_ros1 GTest::gtest)
target_compile_options(artiplan_ros_test_support PRIVATE ${ARTIPLAN_WARNINGS} ${ARTIPLAN_TEST_CODE_OPTIONS})

file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(artiplan_ros_tests ${_tests})
target_link_libraries(artiplan_ros_tests PRIVATE artiplan::ros artiplan_ros_test_support nlohmann_json::nlohmann_json)
target_include_directories(artiplan_ros_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(artiplan_ros_tests PRIVATE ${ARTIPLAN_WARNINGS} ${ARTIPLAN_TEST_CODE_OPTIONS})
target_compile_definitions(artiplan_ros_tests PRIVATE ARTIPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ARTIPLAN_NODE_PATH="$<TARGET_FILE:artiplan_node>")
add_dependencies(artiplan_ros_tests artiplan_node)
gtest_discover_tests(artiplan_ros_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ros TIMEOUT 120)
