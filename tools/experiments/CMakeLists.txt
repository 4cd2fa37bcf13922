# artiplan-experiments: the paper's experiments (Capitanelli et al. 2017, Sec. 5), reproduced and extended.
if(NOT TARGET artiplan::articulated)
  return()
endif()
file(GLOB experiments_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(artiplan-experiments ${experiments_sources})
target_link_libraries(artiplan-experiments PRIVATE artiplan::articulated artiplan::core CLI11::CLI11)
target_compile_options(artiplan-experiments PRIVATE ${ARTIPLAN_WARNINGS})
target_compile_definitions(artiplan-experiments PRIVATE ARTIPLAN_SOURCE_DOMAINS="${PROJECT_SOURCE_DIR}/domains")
