# The ThreadSanitizer build (SLOPELAB_SANITIZE=thread, scripts/sanitize.sh
# thread): the SPH and LEM test programs, whose solvers run OpenMP loops,
# linked against their own libraries only. The tests that run the slopelab
# executable (it needs the FE library, which this build leaves out) are
# filtered out; their solvers' loops are the ones the other tests drive.
find_package(GTest REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
set(tests_dir ${PROJECT_SOURCE_DIR}/tests)

function(slopelab_thread_test name library filter)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} tomlplusplus::tomlplusplus GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SLOPELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SLOPELAB_EXECUTABLE="slopelab-is-not-built-in-the-thread-sanitizer-build")
  add_test(NAME ${name} COMMAND ${name} --gtest_filter=${filter})
  set_tests_properties(${name} PROPERTIES LABELS threads)
endfunction()

file(GLOB sph_tests CONFIGURE_DEPENDS ${tests_dir}/sph/*.cc)
slopelab_thread_test(test_sph_threads slopelab_sph "-RunoutCommand.*:RunoutViscousModels.*:SphSrmCommand.*"
                     ${sph_tests})
set_source_files_properties(${tests_dir}/sph/test_snapshot_writer.cc PROPERTIES
                            INCLUDE_DIRECTORIES "${SLOPELAB_HDF5_INCLUDE_DIR}")
# The SPH strength reduction's tests compare with this project's Bishop.
target_link_libraries(test_sph_threads PRIVATE slopelab_lem ${SLOPELAB_HDF5_LIBRARY} MPI::MPI_CXX)
slopelab_thread_test(test_lem_threads slopelab_lem "*"
                     ${tests_dir}/lem/test_methods.cc ${tests_dir}/lem/test_slices.cc
                     ${tests_dir}/lem/test_noncircular.cc ${tests_dir}/lem/test_probabilistic_lem.cc)
