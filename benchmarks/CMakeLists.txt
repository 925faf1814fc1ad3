# Benchmarks: their own executables; results are committed as CSV under results/.
add_executable(gouge-bench-shear-step bench_shear_step.cpp)
target_link_libraries(gouge-bench-shear-step PRIVATE gouge::gouge gouge_project_options gouge_program_options)

# fc2d solvers; against Siconos's fc2d_nsgs where Debian's libsiconos-numerics-dev is installed
add_executable(gouge-bench-fc2d bench_fc2d.cpp)
target_link_libraries(gouge-bench-fc2d PRIVATE gouge::gouge gouge_project_options gouge_program_options)
# (Debian's siconos-config.cmake wants /usr/bin/siconos from another package: find the library directly)
find_library(SICONOS_NUMERICS_LIBRARY siconos_numerics)
find_path(SICONOS_NUMERICS_INCLUDE fc2d_Solvers.h PATH_SUFFIXES siconos/numerics)
if(SICONOS_NUMERICS_LIBRARY AND SICONOS_NUMERICS_INCLUDE)
  message(STATUS "gouge-bench-fc2d: with Siconos (${SICONOS_NUMERICS_LIBRARY})")
  target_include_directories(gouge-bench-fc2d SYSTEM PRIVATE ${SICONOS_NUMERICS_INCLUDE} ${SICONOS_NUMERICS_INCLUDE}/..)
  target_link_libraries(gouge-bench-fc2d PRIVATE ${SICONOS_NUMERICS_LIBRARY})
  target_compile_definitions(gouge-bench-fc2d PRIVATE GOUGE_HAVE_SICONOS)
endif()

# side by side with Box2D 2.4 where Debian's libbox2d-dev is installed
find_package(box2d 2.4 QUIET CONFIG)
if(TARGET box2d::box2d)
  message(STATUS "gouge-bench-box2d: with Box2D ${box2d_VERSION}")
  add_executable(gouge-bench-box2d bench_box2d.cpp)
  target_link_libraries(gouge-bench-box2d PRIVATE gouge::gouge gouge_project_options gouge_program_options box2d::box2d)
endif()

# micro-benchmarks on Google Benchmark (Debian's libbenchmark-dev): broad phase, narrow phase per
# shape pair, local solve per law, one sweep, a step against N
find_package(benchmark QUIET CONFIG)
if(TARGET benchmark::benchmark)
  add_executable(gouge-bench-micro bench_micro.cpp)
  target_link_libraries(gouge-bench-micro PRIVATE gouge::gouge gouge_project_options gouge_program_options benchmark::benchmark)
else()
  message(STATUS "gouge-bench-micro: skipped (Google Benchmark not found: apt-get install libbenchmark-dev)")
endif()
