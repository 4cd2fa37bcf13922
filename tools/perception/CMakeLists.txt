# perception_accuracy: reads rendered scenes of the 7-link object back and measures the orientation error and the
# discretised configuration; then the paper's relative-vs-absolute noise study (table + SVG plot).
if(TARGET artiplan::perception)
  add_executable(perception_accuracy perception_accuracy.cpp)
  target_link_libraries(perception_accuracy PRIVATE artiplan::perception CLI11::CLI11)
  target_compile_options(perception_accuracy PRIVATE ${ARTIPLAN_WARNINGS})
  target_compile_definitions(perception_accuracy PRIVATE ARTIPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
