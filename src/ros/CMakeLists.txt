# artiplan::ros and artiplan_node: Baxter's ROS 1 interface, against Debian 12's ROS packages with plain CMake.
# ON when the ROS 1 development packages and message generators are found (and the pipeline is built), OFF
# otherwise: nothing else in the project depends on it. The message headers of tools/ros/msg/ are generated at
# build time with Debian's generators (tools/ros/README.md names their sources).
set(_ros_generators /usr/lib/gencpp/gen_cpp.py /usr/lib/actionlib_msgs/genaction.py)
set(_have_ros OFF)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND AND ARTIPLAN_HAVE_PIPELINE)
  pkg_check_modules(ARTIPLAN_ROS1 QUIET IMPORTED_TARGET
                    roscpp actionlib std_msgs sensor_msgs trajectory_msgs actionlib_msgs geometry_msgs)
  set(_have_ros ${ARTIPLAN_ROS1_FOUND})
  foreach(generator IN LISTS _ros_generators)
    if(NOT EXISTS ${generator})
      set(_have_ros OFF)
    endif()
  endforeach()
endif()
option(ARTIPLAN_WITH_ROS "Build artiplan::ros and artiplan_node (Debian's ROS 1 packages)" ${_have_ros})
if(NOT ARTIPLAN_WITH_ROS)
  return()
endif()
if(NOT ARTIPLAN_ROS1_FOUND OR NOT ARTIPLAN_HAVE_PIPELINE)
  message(FATAL_ERROR "ARTIPLAN_WITH_ROS needs the pipeline and Debian's ROS 1 packages (tools/install-deps.sh)")
endif()

# ---- messages: control_msgs and baxter_core_msgs (not packaged in Debian) and artiplan_msgs
set(_msg_root ${PROJECT_SOURCE_DIR}/tools/ros/msg)
set(_msg_out ${PROJECT_BINARY_DIR}/ros_msgs)
file(GLOB_RECURSE _msg_sources CONFIGURE_DEPENDS ${_msg_root}/*.msg ${_msg_root}/*.action)
set(_msg_headers "")
foreach(source IN LISTS _msg_sources)
  get_filename_component(pkg ${source} DIRECTORY)
  get_filename_component(pkg ${pkg} NAME)
  get_filename_component(name ${source} NAME_WE)
  if(source MATCHES "\\.action$")
    foreach(part Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
      list(APPEND _msg_headers ${_msg_out}/${pkg}/${name}${part}.h)
    endforeach()
  else()
    list(APPEND _msg_headers ${_msg_out}/${pkg}/${name}.h)
  endif()
endforeach()
add_custom_command(OUTPUT ${_msg_headers}
                   COMMAND bash ${PROJECT_SOURCE_DIR}/tools/ros/generate_messages.sh ${_msg_root} ${_msg_out}
                   DEPENDS ${_msg_sources} ${PROJECT_SOURCE_DIR}/tools/ros/generate_messages.sh
                   COMMENT "Generating the ROS message headers (control_msgs, baxter_core_msgs, artiplan_msgs)"
                   VERBATIM)
add_custom_target(artiplan_ros_messages DEPENDS ${_msg_headers})

# ---- the ROS side (C++17: Debian's ROS 1 headers use std::allocator members that C++20 removed), behind
# plain-typed interfaces (include/artiplan/ros/baxter_client.hpp, node_interface.hpp)
file(GLOB _ros1_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros1/*.cpp)
add_library(artiplan_ros1 STATIC ${_ros1_sources})
add_dependencies(artiplan_ros1 artiplan_ros_messages)
set_target_properties(artiplan_ros1 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(artiplan_ros1 PUBLIC ${PROJECT_SOURCE_DIR}/include ${_msg_out} ${PROJECT_SOURCE_DIR}/src/ros)
target_link_libraries(artiplan_ros1 PUBLIC PkgConfig::ARTIPLAN_ROS1 opencv_core PRIVATE opencv_imgproc)
target_compile_options(artiplan_ros1 PRIVATE ${ARTIPLAN_WARNINGS})

# ---- artiplan::ros: the executor and the node over the pipeline (C++20; not part of the find_package(artiplan)
# package, which must not need ROS)
file(GLOB _ros_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(artiplan_ros STATIC ${_ros_sources})
add_library(artiplan::ros ALIAS artiplan_ros)
target_include_directories(artiplan_ros PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(artiplan_ros PUBLIC artiplan::pipeline artiplan_ros1 PRIVATE urdfdom::urdfdom_model)
target_compile_options(artiplan_ros PRIVATE ${ARTIPLAN_WARNINGS})

add_executable(artiplan_node ${PROJECT_SOURCE_DIR}/tools/ros/artiplan_node.cpp)
target_link_libraries(artiplan_node PRIVATE artiplan::ros)
target_compile_options(artiplan_node PRIVATE ${ARTIPLAN_WARNINGS})
# bin/ for the shell; lib/artiplan_ros/ and share/artiplan_ros/ (package.xml, launch/) for roslaunch.
install(TARGETS artiplan_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS artiplan_node RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/artiplan_ros)
install(FILES ${PROJECT_SOURCE_DIR}/tools/ros/package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/artiplan_ros)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/ros/launch DESTINATION ${CMAKE_INSTALL_DATADIR}/artiplan_ros)
# roslaunch (catkin_find) looks for nodes in lib/<package>/ only under prefixes marked with an empty .catkin file.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/catkin_marker/.catkin "")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/catkin_marker/.catkin DESTINATION .)
