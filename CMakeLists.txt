cmake_minimum_required(VERSION 3.25)
project(gouge VERSION 0.1.0 DESCRIPTION "2D granular media by non-smooth contact dynamics" LANGUAGES CXX)

option(GOUGE_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(GOUGE_BUILD_EXAMPLES "Build the example programs" ${PROJECT_IS_TOP_LEVEL})
option(GOUGE_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(GOUGE_BUILD_PYTHON "Build the Python module (pybind11)" ${PROJECT_IS_TOP_LEVEL})
option(GOUGE_WERROR "Treat warnings as errors in gouge's own targets" ON)
set(GOUGE_SANITIZE "" CACHE STRING "Sanitizers for gouge's own targets, e.g. address,undefined")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt 9 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Graph and Geometry are header-only
find_package(OpenMP REQUIRED COMPONENTS CXX)  # the threads of the strip NLGS (GCC: libgomp)

# --- the header-only library: no warning flags on the INTERFACE target ---
add_library(gouge INTERFACE)
add_library(gouge::gouge ALIAS gouge)
target_compile_features(gouge INTERFACE cxx_std_20)
target_include_directories(gouge INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gouge INTERFACE Eigen3::Eigen fmt::fmt Boost::headers OpenMP::OpenMP_CXX)

# --- flags for gouge's own programs and tests ---
add_library(gouge_project_options INTERFACE)
target_compile_options(gouge_project_options INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${GOUGE_WERROR}>:-Werror>)
if(GOUGE_SANITIZE)
  # -Wno-maybe-uninitialized: GCC 12 reports false positives inside libstdc++'s <regex>
  # (pulled in by Catch2) once the sanitizers instrument it
  target_compile_options(gouge_project_options INTERFACE -fsanitize=${GOUGE_SANITIZE} -fno-sanitize-recover=all
                         -fno-omit-frame-pointer -Wno-maybe-uninitialized)
  target_link_options(gouge_project_options INTERFACE -fsanitize=${GOUGE_SANITIZE} -fno-sanitize-recover=all)
  # tests whose physics needs long runs run short under the sanitizers (they look for memory errors there)
  target_compile_definitions(gouge_project_options INTERFACE GOUGE_SANITIZED)
endif()

# --- what the programs (examples, benchmarks) share: CLI11 and examples/common/ ---
if(GOUGE_BUILD_EXAMPLES OR GOUGE_BUILD_BENCHMARKS)
  # every program's command line and --config files: a well-kept parser from Debian (libcli11-dev)
  find_package(CLI11 2 REQUIRED)
  add_library(gouge_program_options INTERFACE)
  target_include_directories(gouge_program_options INTERFACE ${PROJECT_SOURCE_DIR}/examples)  # common/cli.hpp
  target_link_libraries(gouge_program_options INTERFACE CLI11::CLI11)
endif()

if(GOUGE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(GOUGE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(GOUGE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(GOUGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- installation: headers and a CMake package for find_package(gouge) ---
install(DIRECTORY include/gouge DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS gouge EXPORT gougeTargets)
install(EXPORT gougeTargets NAMESPACE gouge:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gouge)
configure_package_config_file(cmake/gougeConfig.cmake.in ${PROJECT_BINARY_DIR}/gougeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gouge)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gougeConfigVersion.cmake COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/gougeConfig.cmake ${PROJECT_BINARY_DIR}/gougeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gouge)
