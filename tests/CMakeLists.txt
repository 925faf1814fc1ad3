find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One test binary (header-only templates cost compile time), its sources
# mirroring include/gouge.
add_executable(gouge-tests
  test_main.cpp
  law/test_local_solvers.cpp
  geometry/test_geometry.cpp
  geometry/test_polygon.cpp
  solver/test_dynamics.cpp
  solver/test_fc2d.cpp
  solver/test_stress_cases.cpp
  analysis/test_analysis.cpp
  analysis/test_microstructure.cpp
  scene/test_shear_cell.cpp
  scene/test_bulk.cpp
  scene/test_lees_edwards.cpp
  scene/test_manifolds.cpp
  static/test_concepts.cpp)
target_link_libraries(gouge-tests PRIVATE gouge::gouge gouge_project_options Catch2::Catch2)
target_include_directories(gouge-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
target_compile_definitions(gouge-tests PRIVATE GOUGE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# OpenMP threads that outnumber the cores (ctest -j runs tests side by side) sleep at barriers at once
# -w NoTests: a name ctest cannot pass to Catch (a ";" splits it) fails instead of running nothing
catch_discover_tests(gouge-tests EXTRA_ARGS -w NoTests PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")

if(TARGET gouge-shear)
  add_test(NAME cli.bad_options COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:gouge-shear>)
  add_test(NAME cli.small_run COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/small-run -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/small_run.cmake)
  add_test(NAME cli.config_rerun COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/config-rerun -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/config_rerun.cmake)
  add_test(NAME cli.resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/resume.sh $<TARGET_FILE:gouge-shear>)
  # the reference build of the recorded trajectory hash: g++ 12, Release, no sanitizers
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13 AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT GOUGE_SANITIZE)
    set(reference_build ON)
  else()
    set(reference_build OFF)
  endif()
  # the trajectory is the scene's, whatever the thread count: a run on 1 thread and one on THREADS must end
  # alike on every build (and with the recorded hash on the reference build)
  add_test(NAME determinism.state_hash_2_threads COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism-2 -DREFERENCE_BUILD=${reference_build} -DTHREADS=2
           -DRECORDED=1928071c93571576 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
  set_tests_properties(determinism.state_hash_2_threads PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
  add_test(NAME determinism.state_hash COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism -DREFERENCE_BUILD=${reference_build} -DTHREADS=1
           -DRECORDED=1928071c93571576 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
  # the tolerance tested on two sweeps of every 16 (--check-every 16): the same trajectory on 1 and 2 threads
  add_test(NAME determinism.state_hash_check_every COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism-check-every -DREFERENCE_BUILD=${reference_build} -DTHREADS=2
           "-DEXTRA=--check-every;16" -DRECORDED=e1823ecee2365ad5 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
  set_tests_properties(determinism.state_hash_check_every PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
  # skipping open contacts (--skip-open): the same trajectory on 1 and 2 threads, recorded at 6f1c985
  add_test(NAME determinism.state_hash_skip_open COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism-skip-open -DREFERENCE_BUILD=${reference_build} -DTHREADS=2
           "-DEXTRA=--skip-open;64" -DRECORDED=5da1fddb58073573 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
  set_tests_properties(determinism.state_hash_skip_open PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
  # the Lees-Edwards cell at the default swept alert and its redetections, wide enough for strips: the same
  # trajectory on 1 and 2 threads (no recorded hash)
  add_test(NAME determinism.lees_edwards_2_threads COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism-le -DREFERENCE_BUILD=OFF -DTHREADS=2 -DPARTICLES=300
           "-DEXTRA=--cell;lees-edwards" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
  set_tests_properties(determinism.lees_edwards_2_threads PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
  add_test(NAME physics.bands COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/physics_bands.sh $<TARGET_FILE:gouge-shear>
           ${CMAKE_CURRENT_SOURCE_DIR}/data/physics_bands.json ${CMAKE_CURRENT_BINARY_DIR}/physics-bands)
  add_test(NAME cli.small_run_lees_edwards COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/small-run-lees-edwards "-DARGS=--cell;lees-edwards;--mu-r;0.1;--threads;2"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/small_run.cmake)
  add_test(NAME cli.small_run_lees_edwards_polygons COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/small-run-lees-edwards-polygons
           "-DARGS=--cell;lees-edwards;--shape;polygon;--sides;4" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/small_run.cmake)
  add_test(NAME cli.small_run_polygons COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-shear>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/small-run-polygons "-DARGS=--shape;polygon;--sides;6"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/small_run.cmake)
endif()
if(TARGET gouge-rolling-work)
  add_test(NAME rolling_work.against_formula COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gouge-rolling-work>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rolling-work -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/rolling_work.cmake)
endif()
add_test(NAME package.consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR}
         ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${PROJECT_SOURCE_DIR}/README.md)
# the Python module: pytest (Debian's python3-pytest) against the build's module and gouge-shear
if(TARGET gouge_python AND TARGET gouge-shear)
  add_test(NAME python.pytest COMMAND ${GOUGE_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GOUGE_SHEAR=$<TARGET_FILE:gouge-shear>")
endif()
# the API reference builds without a warning (scripts/apidoc fails on any)
add_test(NAME docs.apidoc COMMAND ${CMAKE_COMMAND} -E env GOUGE_APIDOC_OUT=${CMAKE_CURRENT_BINARY_DIR}/apidoc GOUGE_APIDOC_NO_SETUP=1
         ${PROJECT_SOURCE_DIR}/scripts/apidoc)
add_test(NAME package.downstream COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.sh ${PROJECT_BINARY_DIR}
         ${PROJECT_SOURCE_DIR})
set_tests_properties(package.downstream PROPERTIES COST 1000)  # the longest (three builds): started first
if(TARGET gouge-reproduce)
  add_test(NAME cli.reproduce_bad_options COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_reproduce_cli.sh
           $<TARGET_FILE:gouge-reproduce>)
  add_test(NAME reproduce.chain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/reproduce_chain.sh
           $<TARGET_FILE_DIR:gouge-reproduce> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/reproduce-chain)
endif()
if(TARGET gouge-fc2d)
  add_test(NAME cli.fc2d COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_fc2d_cli.sh $<TARGET_FILE:gouge-fc2d>
           ${CMAKE_CURRENT_SOURCE_DIR}/data/siconos-fc2d)
endif()
