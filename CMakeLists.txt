cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

project(mbshell CXX)

# Library: every module's sources. Programs and tests link against it.
file(GLOB MBSHELL_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/core/*.cc
  ${CMAKE_SOURCE_DIR}/source/shell/*.cc
  ${CMAKE_SOURCE_DIR}/source/statics/*.cc
  ${CMAKE_SOURCE_DIR}/source/flow/*.cc
  ${CMAKE_SOURCE_DIR}/source/time/*.cc
  ${CMAKE_SOURCE_DIR}/source/reduced/*.cc
  ${CMAKE_SOURCE_DIR}/source/dynamics/*.cc
  ${CMAKE_SOURCE_DIR}/source/dynamics/postprocessors/*.cc
  ${CMAKE_SOURCE_DIR}/source/postprocess/*.cc)
add_library(mbshell SHARED ${MBSHELL_SOURCES})
target_include_directories(mbshell PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(mbshell)
# FFTW (libfftw3-dev): the spectra of the resonance analysis.
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
target_include_directories(mbshell PRIVATE ${FFTW3_INCLUDE_DIR})
target_link_libraries(mbshell ${FFTW3_LIBRARY})

foreach(_program mbshell-static mbshell-dynamics mbshell-sweep)
  add_executable(${_program} ${CMAKE_SOURCE_DIR}/source/programs/${_program}.cc)
  target_link_libraries(${_program} mbshell)
  deal_ii_setup_target(${_program})
endforeach()

# Benchmark drivers (not tests): contrib/benchmarks/*.sh configure with this on.
option(MBSHELL_BENCHMARKS "Build the benchmark drivers in contrib/benchmarks" OFF)
if(MBSHELL_BENCHMARKS)
  foreach(_driver static_kernels flow_pulsating block_preconditioner)
    add_executable(${_driver} ${CMAKE_SOURCE_DIR}/contrib/benchmarks/${_driver}.cc)
    target_link_libraries(${_driver} mbshell)
    deal_ii_setup_target(${_driver})
  endforeach()
endif()

enable_testing()
set(MBSHELL_SOURCE_DIR ${CMAKE_SOURCE_DIR})
set(MBSHELL_PLOT_SCRIPT ${CMAKE_SOURCE_DIR}/contrib/plot_bifurcation.py)
add_subdirectory(tests)
