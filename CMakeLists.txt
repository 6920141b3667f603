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

include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3.13 REQUIRED)
find_package(assimp 5.2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 of the model file in table metadata
find_package(CGAL 5.5 REQUIRED)  # model checks (Polygon_mesh_processing), the silhouette oracle (2D Booleans)

# Warnings for our own targets only.
add_library(pixsrp_warnings INTERFACE)
target_compile_options(pixsrp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/pixsrp/version.h @ONLY)

add_subdirectory(src)
if(PIXSRP_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(bench)
endif()
if(PIXSRP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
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
