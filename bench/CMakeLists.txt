# The bench programs reach into the tracer's internal Embree scene for the bare-Embree and plain-loop baselines (plain_loop.h).
add_executable(pixsrp_bench pixsrp_bench.cpp)
target_link_libraries(pixsrp_bench PRIVATE pixsrp::pixsrp embree fmt::fmt OpenMP::OpenMP_CXX pixsrp_warnings)
target_compile_definitions(pixsrp_bench PRIVATE PIXSRP_MODELS="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(pixsrp_bench PRIVATE pixsrp_internal)

# Native curved primitives against their tessellations.
add_executable(pixsrp_bench_curved native_vs_tessellated.cpp)
target_link_libraries(pixsrp_bench_curved PRIVATE pixsrp::pixsrp fmt::fmt OpenMP::OpenMP_CXX pixsrp_warnings)
target_compile_definitions(pixsrp_bench_curved PRIVATE PIXSRP_MODELS="${PROJECT_SOURCE_DIR}/models")

# Sweep rate of a lat/lon grid, against a plain Embree loop's primary rays.
add_executable(pixsrp_bench_grid grid_rate.cpp)
target_link_libraries(pixsrp_bench_grid PRIVATE pixsrp::pixsrp embree fmt::fmt OpenMP::OpenMP_CXX pixsrp_warnings pixsrp_internal)
target_compile_definitions(pixsrp_bench_grid PRIVATE PIXSRP_MODELS="${PROJECT_SOURCE_DIR}/models")

# Adaptive refinement against the uniform array and a fine reference.
add_executable(pixsrp_bench_adaptive adaptive_accuracy.cpp)
target_link_libraries(pixsrp_bench_adaptive PRIVATE pixsrp::pixsrp fmt::fmt pixsrp_warnings)
target_compile_definitions(pixsrp_bench_adaptive PRIVATE PIXSRP_MODELS="${PROJECT_SOURCE_DIR}/models")

# A two-million-triangle mesh: load and trace time, memory.
add_executable(pixsrp_bench_mesh large_mesh.cpp)
target_link_libraries(pixsrp_bench_mesh PRIVATE pixsrp::pixsrp fmt::fmt pixsrp_warnings)

# What --partials costs a sweep (docs/partials.md).
add_executable(pixsrp_bench_partials partials_cost.cpp)
target_link_libraries(pixsrp_bench_partials PRIVATE pixsrp::pixsrp fmt::fmt OpenMP::OpenMP_CXX pixsrp_warnings)
target_compile_definitions(pixsrp_bench_partials PRIVATE PIXSRP_MODELS="${PROJECT_SOURCE_DIR}/models")

# Earth radiation pressure: one geometry against one SRP direction, the cap's rules, the EPS table.
add_executable(pixsrp_bench_erp erp_cost.cpp)
target_link_libraries(pixsrp_bench_erp PRIVATE pixsrp::pixsrp fmt::fmt OpenMP::OpenMP_CXX pixsrp_warnings)
target_compile_definitions(pixsrp_bench_erp PRIVATE PIXSRP_MODELS="${PROJECT_SOURCE_DIR}/models")

# A non-robust scene of grown triangles for the secondary rays, measured on the tracer's own
# secondary rays against the plain loop and the robust scene (docs/speed.md).
add_executable(pixsrp_bench_secondary_scene secondary_scene.cpp)
target_link_libraries(pixsrp_bench_secondary_scene PRIVATE pixsrp::pixsrp embree fmt::fmt OpenMP::OpenMP_CXX pixsrp_warnings pixsrp_internal)
target_compile_definitions(pixsrp_bench_secondary_scene PRIVATE PIXSRP_MODELS="${PROJECT_SOURCE_DIR}/models")
