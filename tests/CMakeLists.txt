# One folder per module; deal_ii_pickup_tests() picks up the tests of the
# folder it is called in.
set(TEST_LIBRARIES mbshell)
include_directories(${MBSHELL_SOURCE_DIR}/include)
add_subdirectory(shell)
add_subdirectory(statics)
add_subdirectory(flow)
add_subdirectory(reduced)
add_subdirectory(dynamics)
add_subdirectory(programs)
