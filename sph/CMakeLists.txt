add_library(slopelab_sph
  models/bingham.cc
  numerics/cell_list.cc
  analyses/checkpoint.cc
  models/constitutive_model.cc
  numerics/cubic_spline_kernel.cc
  models/drucker_prager.cc
  analyses/gravity_loading.cc
  analyses/initial_state.cc
  analyses/k0_initialisation.cc
  analyses/phase_loop.cc
  models/linear_elastic.cc
  models/mu_i_rheology.cc
  numerics/particle_generation.cc
  analyses/rigid_footing.cc
  analyses/runout.cc
  analyses/shaking_table.cc
  output/runout_output.cc
  output/shaking_output.cc
  analyses/shear_band.cc
  analyses/slope_model.cc
  output/snapshot_writer.cc
  numerics/solver.cc
  output/srm_output.cc
  analyses/srm_records.cc
  analyses/strength_reduction.cc
  analyses/strip_footing.cc
  output/footing_output.cc
  analyses/trial_classifier.cc
  analyses/trial_ranks.cc
  numerics/wendland_c2_kernel.cc
)
target_include_directories(slopelab_sph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopelab_sph PUBLIC slopelab_core Eigen3::Eigen OpenMP::OpenMP_CXX)

# HDF5 for the particle snapshots: the OpenMPI build that deal.II links
# (one HDF5 library per executable, or the two clash at run time). Its headers include
# mpi.h, so MPI's include path comes along (output/snapshot_writer.cc; analyses/trial_ranks.cc
# shares strength-reduction trials among MPI ranks).
set(HDF5_PREFER_PARALLEL TRUE)
find_package(MPI REQUIRED COMPONENTS CXX)
find_path(SLOPELAB_HDF5_INCLUDE_DIR hdf5.h
  HINTS /usr/include/hdf5/openmpi /usr/lib/x86_64-linux-gnu/hdf5/openmpi/include NO_DEFAULT_PATH)
find_library(SLOPELAB_HDF5_LIBRARY NAMES hdf5_openmpi hdf5
  HINTS /usr/lib/x86_64-linux-gnu/hdf5/openmpi/lib /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(NOT SLOPELAB_HDF5_INCLUDE_DIR OR NOT SLOPELAB_HDF5_LIBRARY)
  message(FATAL_ERROR "the OpenMPI build of HDF5 (libhdf5-openmpi-dev) is required")
endif()
set_source_files_properties(output/snapshot_writer.cc PROPERTIES INCLUDE_DIRECTORIES "${SLOPELAB_HDF5_INCLUDE_DIR}")
target_link_libraries(slopelab_sph PRIVATE ${SLOPELAB_HDF5_LIBRARY} MPI::MPI_CXX)
target_include_directories(slopelab_sph PRIVATE ${MPI_CXX_INCLUDE_DIRS})
