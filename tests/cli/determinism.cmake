# Determinism: the same seed and build give the same trajectory, whatever the
# thread count (run with THREADS = 1 and 2: the NLGS's strips are fixed by the
# scene, solver/strip_schedule.hpp, and the norms are summed in block order).
# The recorded hash is a change detector, not a physics test: the physics
# bands (tests/cli/physics_bands.sh) are the regression tests of the results.
# Two runs of gouge-shear, one on 1 thread and one on THREADS, must end with
# the same state_hash (an FNV-1a hash of every pose, velocity and wall
# position) on every build, and, on the reference build, with the recorded
# one below.
#
# When the recorded value may legitimately change: any change of the
# algorithm or of its defaults (detection, contact order, NLGS sweep, time
# step, compaction, the strips of the NLGS sweep), of the compiler, its version or flags (-O level,
# -march, FMA contraction), of Eigen or of libm. Such a change must be made
# on purpose: rerun this test, check the physics tests still pass, and record
# the new value with the commit that changes it.
# EXTRA: further options of both runs (a list), e.g. --skip-open;64 for the
# trajectory with open contacts skipped.
# PARTICLES: the cell's size (80 unless given).
if(NOT DEFINED PARTICLES)
  set(PARTICLES 80)
endif()
set(recorded_hash "${RECORDED}")
set(threads_a 1)
set(threads_b ${THREADS})
foreach(run a b)
  file(REMOVE_RECURSE ${OUT}/${run})
  execute_process(COMMAND ${EXE} --particles ${PARTICLES} --strain 0.04 --seed 3 --quiet --threads ${threads_${run}} ${EXTRA} --out ${OUT}/${run}
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gouge-shear exited with ${rc}")
  endif()
  file(READ ${OUT}/${run}/summary.json summary)
  string(JSON hash_${run} GET "${summary}" state_hash)
endforeach()
if(NOT hash_a STREQUAL hash_b)
  message(FATAL_ERROR "the runs on 1 and ${THREADS} threads differ: ${hash_a} and ${hash_b}")
endif()
message(STATUS "state hash ${hash_a}")
if(REFERENCE_BUILD)
  if(NOT hash_a STREQUAL recorded_hash)
    message(FATAL_ERROR "state hash ${hash_a} differs from the recorded ${recorded_hash} (see the comment in "
                        "tests/cli/determinism.cmake for when that is legitimate)")
  endif()
  message(STATUS "equals the recorded hash of the reference build")
endif()
