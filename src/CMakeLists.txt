add_library(pixsrp ${PIXSRP_LIBRARY_TYPE}
  articulation.cpp
  block_tracer.cpp
  compute_each.cpp
  atomic_file.cpp
  checkpoint.cpp
  direction_run.cpp
  embree_scene.cpp
  footprint.cpp
  fourier.cpp
  hit_cloud.cpp
  mesh_checks.cpp
  mesh_import.cpp
  mirror_escape.cpp
  model_check.cpp
  optics.cpp
  outline.cpp
  pixel_array.cpp
  polygon.cpp
  report.cpp
  shapes/cone.cpp
  shapes/cylinder.cpp
  shapes/disc.cpp
  shapes/paraboloid.cpp
  shapes/sphere.cpp
  shapes/triangle_mesh.cpp
  spacecraft.cpp
  spacecraft_loader.cpp
  srp_model.cpp
  sun.cpp
  silhouette.cpp
  spin.cpp
  sweep.cpp
  table_csv.cpp
  table_formats.cpp
  units.cpp
)
add_library(pixsrp::pixsrp ALIAS pixsrp)
target_include_directories(pixsrp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pixsrp PUBLIC cxx_std_20)
target_link_libraries(pixsrp
  PUBLIC Eigen3::Eigen
  PRIVATE embree assimp::assimp yaml-cpp fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX OpenSSL::Crypto ZLIB::ZLIB CGAL::CGAL
          $<BUILD_INTERFACE:pixsrp_warnings>)
set_target_properties(pixsrp PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS pixsrp EXPORT pixsrpTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# pixsrp::eval: reading and evaluating tables, for orbit-determination codes. Eigen only in its
# interface; no Embree, assimp, yaml-cpp or OpenSSL anywhere in it.
add_library(pixsrp_eval ${PIXSRP_LIBRARY_TYPE}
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
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pixsrp_eval PUBLIC cxx_std_20)
target_link_libraries(pixsrp_eval PUBLIC Eigen3::Eigen PRIVATE fmt::fmt nlohmann_json::nlohmann_json $<BUILD_INTERFACE:pixsrp_warnings>)
install(TARGETS pixsrp_eval EXPORT pixsrpTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# pixsrp_mpi: the ranks of a distributed run over MPI, for the command line only (not installed):
# pixsrp::pixsrp itself needs no MPI.
if(PIXSRP_WITH_MPI)
  add_library(pixsrp_mpi STATIC mpi/mpi_link.cpp)
  target_include_directories(pixsrp_mpi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(pixsrp_mpi PUBLIC pixsrp MPI::MPI_CXX PRIVATE pixsrp_warnings)
endif()

# CGAL's arrangement iterators (behind the 2D Booleans) cast a face base to its derived face type
# in their filtered iterators, which UBSan's vptr check reports; it is the library's own design, not
# an error of ours, so that one check is off for the one file that instantiates them.
if(PIXSRP_SANITIZE)
  set_source_files_properties(silhouette.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()

# The fuzz targets' coverage feedback comes from the readers they feed; the tracer itself is left
# uninstrumented (the comparison hooks would slow the sanitized test suite many times over).
if(PIXSRP_FUZZ)
  set_property(SOURCE spacecraft_loader.cpp polygon.cpp mesh_import.cpp units.cpp model_check.cpp mesh_checks.cpp
               checkpoint.cpp eval/spad_file.cpp eval/srp_lookup.cpp eval/table_file.cpp eval/spin_table.cpp eval/spin_rate.cpp
               APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
