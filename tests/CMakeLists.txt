# One folder per module; deal_ii_pickup_tests() picks up the tests of the
# folder it is called in.
set(TEST_LIBRARIES mbshell)
# Golden files state their own numdiff tolerances on their first line; the
# wrapper applies them (deal.II's run_test.sh has one fixed pair).
set(NUMDIFF_EXECUTABLE ${CMAKE_CURRENT_SOURCE_DIR}/numdiff_with_tolerance.sh
  CACHE FILEPATH "numdiff with the tolerances of each golden file" FORCE)
include_directories(${MBSHELL_SOURCE_DIR}/include)
add_subdirectory(shell)
add_subdirectory(statics)
add_subdirectory(flow)
add_subdirectory(reduced)
add_subdirectory(postprocess)
add_subdirectory(dynamics)
add_subdirectory(programs)
