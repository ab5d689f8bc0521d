find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per module; labels: unit (fast, per model) and
# integration (whole commands, verification problems).
function(slopelab_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE slopelab_app_full tomlplusplus::tomlplusplus
                        GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SLOPELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SLOPELAB_EXECUTABLE="$<TARGET_FILE:slopelab>")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

slopelab_test(test_core unit
  core/test_polyline.cc
  core/test_section.cc
  core/test_pore_pressure.cc
  core/test_case_errors.cc
  core/test_study_case_errors.cc
  core/test_case_reading.cc
  core/test_declared_defaults.cc
  core/test_output.cc
  core/test_checkpoint.cc
  core/test_limits.cc
  core/test_ground_motion.cc
  core/test_spectrum.cc
  core/test_probability.cc
  core/test_docs.cc)
# The SPH and FE test programs take every file of their folder.
file(GLOB sph_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sph/*.cc)
slopelab_test(test_sph unit ${sph_tests})
# The snapshot test reads the HDF5 files back with the library that wrote
# them (sph/CMakeLists.txt: the OpenMPI build, whose headers include mpi.h).
find_package(MPI REQUIRED COMPONENTS CXX)
set_source_files_properties(sph/test_snapshot_writer.cc PROPERTIES INCLUDE_DIRECTORIES "${SLOPELAB_HDF5_INCLUDE_DIR}")
target_link_libraries(test_sph PRIVATE ${SLOPELAB_HDF5_LIBRARY} MPI::MPI_CXX)
file(GLOB fem_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fem/*.cc)
if(fem_tests)
  slopelab_test(test_fem unit ${fem_tests})
endif()
slopelab_test(test_lem unit lem/test_methods.cc lem/test_slices.cc lem/test_noncircular.cc lem/test_probabilistic_lem.cc lem/test_seismic.cc)
slopelab_test(test_lem_verification integration lem/test_verification.cc)
slopelab_test(test_coupling unit coupling/test_slip_comparison.cc coupling/test_rainfall_study.cc coupling/test_srm_bracket.cc
  coupling/test_verification.cc)
slopelab_test(test_cli integration app/test_cli.cc)
slopelab_test(test_compare integration app/test_compare.cc)
slopelab_test(test_faults integration app/test_faults.cc)
slopelab_test(test_seismic_command integration app/test_seismic_command.cc)
# The reduced rain study runs once (a ctest fixture); its tests read the folder.
set(study_quick_folder ${CMAKE_BINARY_DIR}/test-output/study_quick)
add_test(NAME study_quick_run
         COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
                 $<TARGET_FILE:slopelab> study ${PROJECT_SOURCE_DIR}/examples/rain-slope-quick.toml -q
                 -o ${study_quick_folder})
add_test(NAME study_quick_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${study_quick_folder})
set_tests_properties(study_quick_clean PROPERTIES FIXTURES_SETUP study_quick_clean LABELS integration)
set_tests_properties(study_quick_run PROPERTIES FIXTURES_SETUP study_quick FIXTURES_REQUIRED study_quick_clean
                     LABELS integration)
add_executable(test_study app/test_study.cc)
target_link_libraries(test_study PRIVATE slopelab_app_full GTest::gtest GTest::gtest_main)
target_compile_definitions(test_study PRIVATE
  SLOPELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SLOPELAB_EXECUTABLE="$<TARGET_FILE:slopelab>"
  STUDY_QUICK_FOLDER="${study_quick_folder}")
gtest_discover_tests(test_study PROPERTIES LABELS integration FIXTURES_REQUIRED study_quick
                     DISCOVERY_TIMEOUT 60)
add_dependencies(test_study slopelab)
# Every long command killed with SIGKILL at random moments, then resumed.
add_executable(test_kill_resume app/test_kill_resume.cc)
target_link_libraries(test_kill_resume PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_kill_resume PRIVATE
  SLOPELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SLOPELAB_EXECUTABLE="$<TARGET_FILE:slopelab>"
  STUDY_QUICK_FOLDER="${study_quick_folder}")
gtest_discover_tests(test_kill_resume PROPERTIES LABELS integration FIXTURES_REQUIRED study_quick
                     DISCOVERY_TIMEOUT 60)
add_dependencies(test_kill_resume slopelab)
add_dependencies(test_cli slopelab)
add_dependencies(test_compare slopelab)
add_dependencies(test_faults slopelab)
add_dependencies(test_seismic_command slopelab)
add_dependencies(test_lem_verification slopelab)
# The distributed seepage solver on 2 ranks against 1 rank (the same heads to
# 1e-8 relative). Open
# MPI will not start as root without the two variables, nor more ranks than
# it counts cores without --oversubscribe; both are harmless otherwise.
find_program(SLOPELAB_MPIEXEC NAMES mpiexec mpirun)
if(SLOPELAB_MPIEXEC)
  add_executable(test_seepage_mpi fem_mpi/test_seepage_mpi.cc)
  target_link_libraries(test_seepage_mpi PRIVATE slopelab_fem GTest::gtest)
  add_test(NAME seepage_mpi_2_ranks
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
                   ${SLOPELAB_MPIEXEC} --oversubscribe -np 2 $<TARGET_FILE:test_seepage_mpi>)
  set_tests_properties(seepage_mpi_2_ranks PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
  # `mpirun -np 2 slopelab seepage` against the serial command (files, summary).
  set(seepage_mpi_case ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/rain-slope-mpi.toml)
  set(seepage_mpi_folder ${CMAKE_BINARY_DIR}/test-output/seepage_mpi)
  add_test(NAME seepage_mpi_cli_serial
           COMMAND $<TARGET_FILE:slopelab> seepage ${seepage_mpi_case} -q -o ${seepage_mpi_folder}/serial)
  add_test(NAME seepage_mpi_cli_2_ranks
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
                   ${SLOPELAB_MPIEXEC} --oversubscribe -np 2 $<TARGET_FILE:slopelab> seepage ${seepage_mpi_case} -q
                   -o ${seepage_mpi_folder}/mpi)
  add_test(NAME seepage_mpi_cli_compare
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/check_mpi_run.py ${seepage_mpi_folder}/serial
                   ${seepage_mpi_folder}/mpi)
  set_tests_properties(seepage_mpi_cli_serial PROPERTIES FIXTURES_SETUP seepage_mpi_cli LABELS integration)
  set_tests_properties(seepage_mpi_cli_2_ranks PROPERTIES FIXTURES_SETUP seepage_mpi_cli LABELS integration
                       PROCESSORS 2 TIMEOUT 300)
  set_tests_properties(seepage_mpi_cli_compare PROPERTIES FIXTURES_REQUIRED seepage_mpi_cli LABELS integration)
  # `mpirun -np 2 slopelab srm --solver sph`: the ranks take trials,
  # against one process running two trials at once in threads.
  set(sph_srm_mpi_folder ${CMAKE_BINARY_DIR}/test-output/sph_srm_mpi)
  add_test(NAME sph_srm_mpi_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${sph_srm_mpi_folder})
  set_tests_properties(sph_srm_mpi_clean PROPERTIES FIXTURES_SETUP sph_srm_mpi_clean LABELS integration)
  add_test(NAME sph_srm_mpi_cli_threads
           COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
                   $<TARGET_FILE:slopelab> srm --solver sph ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi/srm-threads.toml -q
                   -o ${sph_srm_mpi_folder}/threads)
  add_test(NAME sph_srm_mpi_cli_2_ranks
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
                   ${SLOPELAB_MPIEXEC} --oversubscribe -np 2 $<TARGET_FILE:slopelab> srm --solver sph
                   ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi/srm-ranks.toml -q -o ${sph_srm_mpi_folder}/mpi)
  add_test(NAME sph_srm_mpi_cli_compare
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi/check_srm_mpi_run.py ${sph_srm_mpi_folder}/threads
                   ${sph_srm_mpi_folder}/mpi)
  set_tests_properties(sph_srm_mpi_cli_threads sph_srm_mpi_cli_2_ranks PROPERTIES FIXTURES_SETUP sph_srm_mpi_cli
                       FIXTURES_REQUIRED sph_srm_mpi_clean LABELS integration PROCESSORS 2 TIMEOUT 300)
  set_tests_properties(sph_srm_mpi_cli_compare PROPERTIES FIXTURES_REQUIRED sph_srm_mpi_cli LABELS integration)
  # --resume on 2 ranks from the finished search's checkpoint parts.
  add_test(NAME sph_srm_mpi_cli_2_ranks_resume
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
                   ${SLOPELAB_MPIEXEC} --oversubscribe -np 2 $<TARGET_FILE:slopelab> srm --solver sph
                   ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi/srm-ranks.toml --resume -q -o ${sph_srm_mpi_folder}/mpi)
  add_test(NAME sph_srm_mpi_cli_resume_check
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/sph_mpi/check_srm_mpi_resume.py ${sph_srm_mpi_folder}/threads
                   ${sph_srm_mpi_folder}/mpi)
  set_tests_properties(sph_srm_mpi_cli_2_ranks_resume PROPERTIES DEPENDS sph_srm_mpi_cli_compare
                       FIXTURES_REQUIRED sph_srm_mpi_cli FIXTURES_SETUP sph_srm_mpi_resumed LABELS integration
                       PROCESSORS 2 TIMEOUT 300)
  set_tests_properties(sph_srm_mpi_cli_resume_check PROPERTIES FIXTURES_REQUIRED sph_srm_mpi_resumed
                       LABELS integration)
  # `mpirun -np 1` against `mpirun -np 2 slopelab srm|footing --solver fem`:
  # one rank runs the serial solver (UMFPACK), two the
  # distributed one (p4est, Trilinos, MUMPS; fem/mechanics/elastoplastic_distributed.cc);
  # the FOS and every point of the footing curve must agree to 1e-6.
  set(fem_mpi_folder ${CMAKE_BINARY_DIR}/test-output/fem_mpi)
  add_test(NAME fem_mpi_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${fem_mpi_folder})
  set_tests_properties(fem_mpi_clean PROPERTIES FIXTURES_SETUP fem_mpi_clean LABELS integration)
  # footing_adaptive: the footing with one pass of refinement over the
  # mechanism (the same cells split on 1 and 2 ranks); footing_serendipity:
  # the same with the 8-node cells and 2 x 2 points.
  foreach(analysis srm footing footing_adaptive footing_serendipity)
    set(fem_mpi_command ${analysis})
    if(analysis STREQUAL "srm")
      set(fem_mpi_case ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/srm-gl-coarse.toml)
    elseif(analysis STREQUAL "footing")
      set(fem_mpi_case ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/footing-undrained-coarse.toml)
    elseif(analysis STREQUAL "footing_adaptive")
      set(fem_mpi_command footing)
      set(fem_mpi_case ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/footing-undrained-adaptive.toml)
    else()
      set(fem_mpi_command footing)
      set(fem_mpi_case ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/footing-undrained-serendipity.toml)
    endif()
    foreach(ranks 1 2)
      if(ranks EQUAL 1)
        set(fem_mpi_test fem_${analysis}_mpi_cli_1_rank)
      else()
        set(fem_mpi_test fem_${analysis}_mpi_cli_${ranks}_ranks)
      endif()
      add_test(NAME ${fem_mpi_test}
               COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
                       ${SLOPELAB_MPIEXEC} --oversubscribe -np ${ranks} $<TARGET_FILE:slopelab> ${fem_mpi_command} --solver fem
                       ${fem_mpi_case} -q -o ${fem_mpi_folder}/${analysis}_${ranks})
      set_tests_properties(${fem_mpi_test} PROPERTIES FIXTURES_SETUP fem_${analysis}_mpi_cli
                           FIXTURES_REQUIRED fem_mpi_clean LABELS integration PROCESSORS ${ranks} TIMEOUT 180)
    endforeach()
    add_test(NAME fem_${analysis}_mpi_cli_compare
             COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/check_fem_mpi_run.py ${fem_mpi_command}
                     ${fem_mpi_folder}/${analysis}_1 ${fem_mpi_folder}/${analysis}_2)
    set_tests_properties(fem_${analysis}_mpi_cli_compare PROPERTIES FIXTURES_REQUIRED fem_${analysis}_mpi_cli
                         LABELS integration)
  endforeach()
  # A killed FE footing or strength reduction resumed with --resume ends as
  # the uninterrupted run of the fixtures above (checkpoints after every
  # settlement step or trial), on the serial solver (1 rank) and the
  # distributed one (2 ranks: a part per rank).
  foreach(analysis srm footing)
    # The footing's uninterrupted run is the fixture's; the strength
    # reduction runs its own, on a case with more trials.
    if(analysis STREQUAL "srm")
      set(fem_resume_case ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/srm-gl-coarse-resume.toml)
      set(fem_resume_options --kill-after 2 --run-reference)
      set(fem_resume_reference ${fem_mpi_folder}/srm_resume_reference)
    else()
      set(fem_resume_case ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/footing-undrained-coarse.toml)
      set(fem_resume_options --kill-after 4)
      set(fem_resume_reference ${fem_mpi_folder}/footing)
    endif()
    foreach(ranks 1 2)
      add_test(NAME fem_${analysis}_resume_cli_${ranks}
               COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/fem_mpi/check_fem_resume.py ${analysis} ${SLOPELAB_MPIEXEC}
                       $<TARGET_FILE:slopelab> ${fem_resume_case} ${ranks} ${fem_resume_reference}_${ranks}
                       ${fem_mpi_folder}/${analysis}_resumed_${ranks} ${fem_resume_options})
      set_tests_properties(fem_${analysis}_resume_cli_${ranks} PROPERTIES FIXTURES_REQUIRED fem_${analysis}_mpi_cli
                           LABELS integration PROCESSORS ${ranks} TIMEOUT 300)
    endforeach()
  endforeach()
endif()
add_subdirectory(fuzz)
