# artiplan_batch_sources(TARGET): with ARTIPLAN_BATCH_SOURCES, TARGET's files compile in batches of eight (CMake's
# unity build). Most of a file's compile time goes to the standard library, gtest and the third-party headers; a
# batch parses them once. Files of one target therefore must not define the same name in an anonymous namespace.
function(artiplan_batch_sources target)
  if(ARTIPLAN_BATCH_SOURCES)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# artiplan_module(NAME DIRS dir... [DEPENDS target...])
# One library per module, built from every src/<dir>/*.cpp (globbed, so adding a file needs no CMake edit),
# exported as artiplan::NAME.
function(artiplan_module name)
  cmake_parse_arguments(ARG "" "" "DIRS;DEPENDS" ${ARGN})
  set(sources "")
  foreach(dir IN LISTS ARG_DIRS)
    file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  if(NOT sources)
    message(STATUS "artiplan: module ${name} has no sources; not built")
    return()
  endif()
  foreach(dep IN LISTS ARG_DEPENDS)
    if(dep MATCHES "^artiplan::" AND NOT TARGET ${dep})
      message(STATUS "artiplan: module ${name} needs ${dep}, which is not built; not built")
      return()
    endif()
  endforeach()
  add_library(artiplan_${name} ${sources})
  add_library(artiplan::${name} ALIAS artiplan_${name})
  set_target_properties(artiplan_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME artiplan_${name})
  target_include_directories(artiplan_${name} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
      PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(artiplan_${name} PUBLIC cxx_std_20)
  target_compile_options(artiplan_${name} PRIVATE ${ARTIPLAN_WARNINGS})
  if(ARG_DEPENDS)
    target_link_libraries(artiplan_${name} PUBLIC ${ARG_DEPENDS})
  endif()
  artiplan_batch_sources(artiplan_${name})
  install(TARGETS artiplan_${name} EXPORT artiplanTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()
