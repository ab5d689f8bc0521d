add_library(slopelab_core
  bearing_capacity.cc
  case_file.cc
  checkpoint.cc
  figures.cc
  material_keys.cc
  section_json.cc
  case_seepage.cc
  case_sph.cc
  case_probabilistic.cc
  case_srm.cc
  case_study.cc
  case_earthquake.cc
  ground_motion.cc
  spectrum.cc
  ground_motion_record.cc
  case_schema.cc
  material.cc
  memory_estimate.cc
  output.cc
  phreatic_surface.cc
  required_tables.cc
  polyline.cc
  random_variable.cc
  reliability.cc
  rising_water_table.cc
  ru_field.cc
  sampling.cc
  section.cc
  section_polygons.cc
  toml_reader.cc
)
target_include_directories(slopelab_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(slopelab_core
  PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE CGAL::CGAL tomlplusplus::tomlplusplus Boost::headers)
# CGAL's interval arithmetic needs -frounding-math, which CGAL::CGAL passes
# on; Boost.Math's normal distribution is wrong under it (GCC 12, Boost 1.74:
# cdf(1) = 0.826 instead of 0.841, quantile(0.1) = -4e83), so the file that
# uses it is compiled with the default rounding assumptions.
set_source_files_properties(random_variable.cc PROPERTIES COMPILE_OPTIONS -fno-rounding-math)

# CGAL's arrangements keep their faces, halfedges and vertices in
# CGAL::In_place_list and hand them out by casting a base-class node to the
# derived type through an iterator; UndefinedBehaviorSanitizer's vptr check
# reports that on every polygon operation (CGAL/Arrangement_2/
# Arrangement_2_iterators.h:458). It is CGAL's design, so the check is off
# for the files that use CGAL (and stays on everywhere else).
if(SLOPELAB_SANITIZE MATCHES "undefined" OR SLOPELAB_BUILD_FUZZERS)
  set_property(SOURCE section_polygons.cc APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
