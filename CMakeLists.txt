cmake_minimum_required(VERSION 3.22)
project(pixsrp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Link-time optimisation lets the force kernel inline across the tracer's files (bench: +~10%).
include(CheckIPOSupported)
check_ipo_supported(RESULT PIXSRP_IPO OUTPUT ipo_message)
if(PIXSRP_IPO)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()

option(PIXSRP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PIXSRP_BUILD_APPS "Build the pixsrp command line and the bench program" ON)
option(PIXSRP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PIXSRP_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(PIXSRP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE OFF)
endif()
if(PIXSRP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PIXSRP_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
endif()

include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3.13 REQUIRED)
find_package(assimp 5.2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 of the model file in table metadata
find_package(ZLIB REQUIRED)     # CRC-32 of checkpoint records
find_package(CGAL 5.5 REQUIRED)  # model checks (Polygon_mesh_processing), the silhouette oracle (2D Booleans)

# Distributed sweeps (mpirun -n N pixsrp grid ...): on when an MPI is found.
set(MPI_CXX_SKIP_MPICXX ON)  # MPI's C interface only, not the deprecated C++ bindings
find_package(MPI COMPONENTS CXX QUIET)
option(PIXSRP_WITH_MPI "Distributed sweeps over MPI (OpenMPI)" ${MPI_CXX_FOUND})
if(PIXSRP_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  message(STATUS "pixsrp: distributed sweeps over MPI ${MPI_CXX_VERSION} (${MPIEXEC_EXECUTABLE})")
endif()

# Warnings for our own targets only.
add_library(pixsrp_warnings INTERFACE)
target_compile_options(pixsrp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/pixsrp/version.h @ONLY)

add_subdirectory(src)
if(PIXSRP_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(bench)
endif()
if(PIXSRP_BUILD_TESTS OR PIXSRP_FUZZ)
  enable_testing()
endif()
if(PIXSRP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PIXSRP_FUZZ)
  add_subdirectory(fuzz)
endif()

# Exported package: find_package(pixsrp CONFIG) -> pixsrp::pixsrp
include(CMakePackageConfigHelpers)
install(DIRECTORY include/pixsrp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/pixsrp/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pixsrp)
install(EXPORT pixsrpTargets NAMESPACE pixsrp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pixsrp)
configure_package_config_file(cmake/pixsrpConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/pixsrpConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pixsrp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pixsrpConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pixsrpConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/pixsrpConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pixsrp)
