# The curved shapes (their intersections are the traversal's callbacks) and the trace stage: the
# sources whose Eigen is forced inline below.
set(PIXSRP_SHAPE_SOURCES
  geometry/shapes/cone.cpp
  geometry/shapes/cylinder.cpp
  geometry/shapes/disc.cpp
  geometry/shapes/paraboloid.cpp
  geometry/shapes/part_hit_lanes.cpp
  geometry/shapes/quadric_lanes.cpp
  geometry/shapes/sphere.cpp
  geometry/shapes/triangle_mesh.cpp
)
set(PIXSRP_TRACE_SOURCES
  trace/block_tracer.cpp
  trace/edge_ties.cpp
  trace/embree_scene.cpp
  trace/footprint.cpp
  trace/kink_rule.cpp
  trace/mirror_escape.cpp
  trace/curved_leave.cpp
  trace/curved_patches.cpp
  trace/smooth_leave.cpp
  trace/smooth_strikes.cpp
  trace/curved_strikes.cpp
  trace/emitted_parts.cpp
  trace/optics.cpp
  trace/outline.cpp
  trace/pixel_array.cpp
  trace/primary_lanes.cpp
  trace/ray_log.cpp
  trace/srp_model.cpp
  trace/surface_emission.cpp
  trace/surface_sampler.cpp
)
add_library(pixsrp ${PIXSRP_LIBRARY_TYPE}
  # geometry: the spacecraft file, its shapes, meshes, articulations, model checks, silhouette
  geometry/articulation.cpp
  geometry/mesh_checks.cpp
  geometry/mesh_import.cpp
  geometry/model_check.cpp
  geometry/optical_parameters.cpp
  geometry/polygon.cpp
  ${PIXSRP_SHAPE_SOURCES}
  geometry/silhouette.cpp
  geometry/spacecraft.cpp
  geometry/spacecraft_loader.cpp
  # trace: scene, pixel array, footprint, outline, mirror escape, block and path tracers, optics, model
  ${PIXSRP_TRACE_SOURCES}
  # sweep: directions, sweeps, spin averages, the Fourier fit, checkpoints
  sweep/checkpoint.cpp
  sweep/fourier.cpp
  sweep/spin.cpp
  sweep/sweep.cpp
  # cluster: how directions are handed out to threads and ranks
  cluster/compute_each.cpp
  cluster/direction_run.cpp
  # earth: Earth radiation pressure, the cap's directions traced
  earth/earth_radiation.cpp
  earth/erp_output.cpp
  earth/erp_response_build.cpp
  # tables: hit clouds and reports (the table model and its formats are in pixsrp_eval)
  tables/hit_cloud.cpp
  tables/report.cpp
  # helpers
  support/atomic_file.cpp
  units.cpp
)
add_library(pixsrp::pixsrp ALIAS pixsrp)
# The tracer's hot loops (a hit's refinement, the kernel, the sums) are written with Eigen's
# fixed-size vectors. GCC declines to inline some of their small expressions (o + t d) into the
# large functions that use them, and calls them out of line at every hit: 5 % of the instructions
# of a 1 cm grid (docs/speed.md). Eigen lets its STRONG_INLINE be set; in the trace stage and the
# curved shapes' intersections it is forced. The arithmetic is the same (no FMA in this target),
# so are the results, to the bit.
set_source_files_properties(${PIXSRP_TRACE_SOURCES} ${PIXSRP_SHAPE_SOURCES} PROPERTIES COMPILE_DEFINITIONS "EIGEN_STRONG_INLINE=inline __attribute__((always_inline))")
# The lanes (trace/smooth_strikes.cpp, curved_strikes.cpp, primary_lanes.cpp,
# geometry/shapes/quadric_lanes.cpp, part_hit_lanes.cpp) vectorise only where the compiler may
# take a square root without setting errno, evaluate both arms of a select and assume the default
# rounding (CGAL's target asks for -frounding-math; the tracer never changes the rounding mode):
# none changes a result's bits. Out of link-time optimisation, which would compile them with the
# library's options.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(trace/smooth_strikes.cpp trace/curved_strikes.cpp trace/primary_lanes.cpp
                              geometry/shapes/quadric_lanes.cpp geometry/shapes/part_hit_lanes.cpp
                              PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-fno-rounding-math;-fno-lto")
endif()
target_include_directories(pixsrp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # internal headers by stage: "trace/embree_scene.h"
target_compile_features(pixsrp PUBLIC cxx_std_20)
target_link_libraries(pixsrp
  PUBLIC Eigen3::Eigen pixsrp_eval
  PRIVATE embree assimp::assimp yaml-cpp fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX OpenSSL::Crypto ZLIB::ZLIB CGAL::CGAL
          $<BUILD_INTERFACE:pixsrp_warnings>)
set_target_properties(pixsrp PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS pixsrp EXPORT pixsrpTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# pixsrp::eval: the one table model with its readers and writers of every format, the Sun
# conventions, and reading and evaluating tables, for orbit-determination codes; the tracing library
# uses its tables too. Eigen only in its interface; no Embree, assimp, yaml-cpp or OpenSSL anywhere
# in it.
add_library(pixsrp_eval ${PIXSRP_LIBRARY_TYPE}
  sun.cpp
  earth/cap_quadrature.cpp
  earth/earth_model.cpp
  earth/erp_response.cpp
  tables/fourier_json.cpp
  tables/table_csv.cpp
  tables/table_formats.cpp
  tables/table_parts.cpp
  eval/spad_file.cpp
  eval/srp_lookup.cpp
  eval/spin_drift.cpp
  eval/spin_rate.cpp
  eval/spin_table.cpp
  eval/table_file.cpp
)
add_library(pixsrp::eval ALIAS pixsrp_eval)
set_target_properties(pixsrp_eval PROPERTIES EXPORT_NAME eval VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(pixsrp_eval PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(pixsrp_eval PUBLIC cxx_std_20)
target_link_libraries(pixsrp_eval PUBLIC Eigen3::Eigen PRIVATE fmt::fmt nlohmann_json::nlohmann_json $<BUILD_INTERFACE:pixsrp_warnings>)
install(TARGETS pixsrp_eval EXPORT pixsrpTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# pixsrp_internal: the internal headers by stage (src/), for pixsrp's own programs, tests and bench:
# the command-line helpers (support/: atomic files, number lists, SHA-256) and the rank link are
# not installed.
add_library(pixsrp_internal INTERFACE)
target_include_directories(pixsrp_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# pixsrp_mpi: the ranks of a distributed run over MPI, for the command line only (not installed):
# pixsrp::pixsrp itself needs no MPI.
if(PIXSRP_WITH_MPI)
  add_library(pixsrp_mpi STATIC cluster/mpi/mpi_link.cpp)
  target_include_directories(pixsrp_mpi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(pixsrp_mpi PUBLIC pixsrp MPI::MPI_CXX PRIVATE pixsrp_warnings)
endif()

# CGAL's arrangement iterators (behind the 2D Booleans) cast a face base to its derived face type
# in their filtered iterators, which UBSan's vptr check reports; it is the library's own design, not
# an error of ours, so that one check is off for the one file that instantiates them.
if(PIXSRP_SANITIZE)
  set_source_files_properties(geometry/silhouette.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()

# The fuzz targets' coverage feedback comes from the readers they feed; the tracer itself is left
# uninstrumented (the comparison hooks would slow the sanitized test suite many times over).
if(PIXSRP_FUZZ)
  set_property(SOURCE geometry/spacecraft_loader.cpp geometry/polygon.cpp geometry/mesh_import.cpp units.cpp
               geometry/model_check.cpp
  geometry/optical_parameters.cpp geometry/mesh_checks.cpp sweep/checkpoint.cpp eval/spad_file.cpp eval/srp_lookup.cpp eval/table_file.cpp
               tables/table_csv.cpp tables/fourier_json.cpp eval/spin_table.cpp eval/spin_rate.cpp
               APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
