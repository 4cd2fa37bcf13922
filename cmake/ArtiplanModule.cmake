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
  install(TARGETS artiplan_${name} EXPORT artiplanTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()
