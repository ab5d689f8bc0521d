add_library(slopelab_coupling
  pore_pressure_source.cc
  rainfall_study.cc
  seepage_field_archive.cc
  slip_surface_comparison.cc
  verification.cc
)
target_include_directories(slopelab_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopelab_coupling PUBLIC slopelab_core slopelab_lem slopelab_fem slopelab_sph
                      PRIVATE CGAL::CGAL)
