find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(pixsrp_tests
  geometry/test_polygon.cpp
  geometry/test_mesh.cpp
  geometry/test_articulation.cpp
  geometry/test_input_errors.cpp
  geometry/test_check.cpp
  geometry/test_silhouette.cpp
  geometry/test_part_hit_lanes.cpp
  geometry/test_quadric_lanes.cpp
  trace/test_optics.cpp
  trace/test_kink_rule.cpp
  trace/test_plate.cpp
  trace/test_thermal.cpp
  trace/test_partials.cpp
  trace/test_cube.cpp
  trace/test_bounces.cpp
  trace/test_torque.cpp
  trace/test_threads.cpp
  trace/test_adaptive.cpp
  trace/test_hit_cloud.cpp
  trace/test_sphere.cpp
  trace/test_cylinder.cpp
  trace/test_cone_dish.cpp
  trace/test_energy.cpp
  trace/test_tessellation.cpp
  trace/test_smooth_mesh.cpp
  trace/test_smooth_leave.cpp
  trace/test_mirror_escape.cpp
  trace/test_curved_leave.cpp
  trace/test_convex_faces.cpp
  trace/test_edge_ties.cpp
  trace/test_footprint.cpp
  trace/test_facet_tally.cpp
  trace/test_smooth_strikes.cpp
  trace/test_curved_strikes.cpp
  trace/test_primary_lanes.cpp
  trace/test_diffuse.cpp
  trace/test_curved_scene.cpp
  trace/test_edge_cases.cpp
  sweep/test_sweep.cpp
  sweep/test_fourier.cpp
  sweep/test_spin.cpp
  sweep/test_checkpoint.cpp
  sweep/test_partials_tables.cpp
  sweep/test_units_sun.cpp
  cluster/test_direction_run.cpp
  tables/test_table_formats.cpp
  eval/test_eval.cpp
  eval/test_spin_drift.cpp
  eval/test_spin_rate.cpp
  eval/test_fuzz_regressions.cpp
  earth/test_earth_radiation.cpp
  earth/test_erp_lookup.cpp
)
target_include_directories(pixsrp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # test_util.h
target_link_libraries(pixsrp_tests PRIVATE pixsrp::pixsrp pixsrp::eval pixsrp_internal OpenMP::OpenMP_CXX embree GTest::gtest_main fmt::fmt pixsrp_warnings)
target_compile_definitions(pixsrp_tests PRIVATE
  PIXSRP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PIXSRP_MODELS="${PROJECT_SOURCE_DIR}/models"
  PIXSRP_SHARED_DATA="${PROJECT_SOURCE_DIR}/data"
  PIXSRP_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/fuzz/regressions")
# The long physics runs: convergence against closed forms over several pitches, phase counts or
# ray counts, and the largest meshes. They carry the label `long` and run once, in the main build;
# the checking build (sanitizers) runs every other test, whose code paths are the same ones, and
# the golden outputs cover every primitive there (run_checked_suite.sh: ctest -LE long).
set(PIXSRP_LONG_TESTS
  "*ErrorShrinks*:*Converge*:*TendsTo*:*ErrorFalls*:SpinAverage.Element*:EdgeCases.MeshOfTwoMillionTriangles:Adaptive.MatchesUniform*:ErpLookup.MatchesTheDirectTrace*")
# A hang fails, not stalls the run.
gtest_discover_tests(pixsrp_tests TEST_FILTER "-${PIXSRP_LONG_TESTS}" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
gtest_discover_tests(pixsrp_tests TEST_FILTER "${PIXSRP_LONG_TESTS}" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS long)

# The command line: exit status 2 and no output file on bad input.
if(TARGET pixsrp_cli)
  add_test(NAME cli.bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh $<TARGET_FILE:pixsrp_cli> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  add_test(NAME cli.sweeps COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_sweep.sh $<TARGET_FILE:pixsrp_cli> ${PROJECT_SOURCE_DIR}/models)
  add_test(NAME cli.spin COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_spin.sh $<TARGET_FILE:pixsrp_cli> ${PROJECT_SOURCE_DIR}/models)
  if(PIXSRP_SANITIZE)
    set(PIXSRP_CHECKPOINT_PITCH 3cm)  # eight sweeps under the sanitizers: 1 cm took 8.6 min there
  else()
    set(PIXSRP_CHECKPOINT_PITCH 1cm)
  endif()
  add_test(NAME cli.checkpoint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_checkpoint.sh $<TARGET_FILE:pixsrp_cli> ${PROJECT_SOURCE_DIR}/models
                                       ${PIXSRP_CHECKPOINT_PITCH})
  # Distributed sweeps under mpirun: the main build only (OpenMPI's own allocations would be
  # reported by the checking build's leak checker).
  if(PIXSRP_WITH_MPI AND NOT PIXSRP_SANITIZE)
    add_test(NAME cli.mpi COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_mpi.sh $<TARGET_FILE:pixsrp_cli> ${PROJECT_SOURCE_DIR}/models
                                  ${MPIEXEC_EXECUTABLE})
    set_tests_properties(cli.mpi PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
  endif()
  # The Python package against this build's command line (the main build only).
  if(NOT PIXSRP_SANITIZE)
    add_test(NAME python.pytest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:pixsrp_cli>)
    set_tests_properties(python.pytest PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
    # The Orekit adapter (docs/orekit.md): its JUnit tests, and Orekit propagations from Python. Each
    # skips, saying why, without a JDK, Maven or orekit-jpype (exit 77; pytest's skip names the reason).
    add_test(NAME java.orekit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_java.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    set_tests_properties(java.orekit PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
    add_test(NAME python.orekit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:pixsrp_cli> python/tests/orekit)
    set_tests_properties(python.orekit PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  endif()
  # Every table, fit, hit cloud and report of the bundled models, byte for byte (golden/).
  add_test(NAME golden.outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.sh $<TARGET_FILE:pixsrp_cli> ${PROJECT_SOURCE_DIR}/models)
  # The CAD-like orbiter's meshes are what its script writes (models/cad_orbiter/make_orbiter.py).
  add_test(NAME models.cad_orbiter COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/models_cad_orbiter.sh ${PROJECT_SOURCE_DIR}/models)
  # Every command line the README and docs/ show runs, or is marked as an example (docs/).
  if(NOT PIXSRP_SANITIZE)
    add_test(NAME docs.commands COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:pixsrp_cli>)
    set_tests_properties(docs.commands PROPERTIES TIMEOUT 900)
  endif()
  # The lane functions' baseline (SSE2) builds, under an emulated CPU without AVX2 (not in the
  # sanitizers' build: their shadow memory does not map under qemu-user).
  if(NOT PIXSRP_SANITIZE)
    add_test(NAME portable.without_avx2 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_without_avx2.sh $<TARGET_FILE:pixsrp_tests>
                                                $<TARGET_FILE:pixsrp_cli> ${PROJECT_SOURCE_DIR}/models)
    set_tests_properties(portable.without_avx2 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  endif()
  add_test(NAME cli.force_json COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_force.sh $<TARGET_FILE:pixsrp_cli> ${PROJECT_SOURCE_DIR}/models)
  add_test(NAME cli.erp COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_erp.sh $<TARGET_FILE:pixsrp_cli> ${PROJECT_SOURCE_DIR}/models)
endif()

# An installed tree is usable from another CMake project through find_package(pixsrp CONFIG).
add_test(NAME consumer.find_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${PROJECT_SOURCE_DIR}/models)
set_tests_properties(consumer.find_package PROPERTIES TIMEOUT 600)

# The checking build's suite (ASan + UBSan) and the short fuzz runs, when that build is there.
if(NOT PIXSRP_SANITIZE AND NOT PIXSRP_FUZZ)
  set(PIXSRP_CHECK_BUILD_DIR "${PROJECT_SOURCE_DIR}/build-check" CACHE PATH "The checking build (clang, sanitizers, fuzzers)")
  add_test(NAME checked.suite COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_checked_suite.sh ${PIXSRP_CHECK_BUILD_DIR})
  set_tests_properties(checked.suite PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 2400)
endif()
