# One CMakeLists for pip (scikit-build-core) and for developers (plain CMake + CTest).
cmake_minimum_required(VERSION 3.18)
project(squirmers VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(SKBUILD)
  set(_squirmers_python_default ON)
else()
  set(_squirmers_python_default OFF)
endif()
option(SQUIRMERS_PYTHON "Build the pybind11 module squirmers._core" ${_squirmers_python_default})
option(SQUIRMERS_TESTS "Build the C++ tests (GoogleTest) and register them with CTest" OFF)

# Sanitizers for the C++ tests (issue 16): e.g. -DSQUIRMERS_SANITIZE=address,undefined with
# -DCMAKE_BUILD_TYPE=RelWithDebInfo; every target, the tests included, is instrumented and a
# UBSan finding aborts the test (tests/sanitize).
set(SQUIRMERS_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every target (empty: none)")
if(SQUIRMERS_SANITIZE)
  add_compile_options(-fsanitize=${SQUIRMERS_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SQUIRMERS_SANITIZE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/extern)
include(FindDependencies)

# The core library: every area under cpp/squirmers/<area>/ (namespace squirmers::<area>).
file(GLOB_RECURSE SQUIRMERS_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/cpp/squirmers/*.cpp)
list(FILTER SQUIRMERS_CORE_SOURCES EXCLUDE REGEX "/cpp/squirmers/io/")  # needs HDF5: below
add_library(squirmers_core STATIC ${SQUIRMERS_CORE_SOURCES})
target_include_directories(squirmers_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
target_link_libraries(squirmers_core PUBLIC Eigen3::Eigen)
target_compile_options(squirmers_core PRIVATE -Wall -Wextra)
# FFTW, optional: the FFTs of the matrix-free far field (hydrodynamics/matrix_free/
# real_fft_3d.hpp) where it is installed (Debian's libfftw3-dev), Eigen's FFT module otherwise.
option(SQUIRMERS_FFTW "Use FFTW for the matrix-free far field where it is found" ON)
if(SQUIRMERS_FFTW)
  find_path(SQUIRMERS_FFTW_INCLUDE fftw3.h)
  find_library(SQUIRMERS_FFTW_LIBRARY fftw3)
endif()
if(SQUIRMERS_FFTW AND SQUIRMERS_FFTW_INCLUDE AND SQUIRMERS_FFTW_LIBRARY)
  # Only real_fft_3d.cpp sees FFTW (its header does not).
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cpp/squirmers/hydrodynamics/matrix_free/real_fft_3d.cpp
                              PROPERTIES COMPILE_DEFINITIONS SQUIRMERS_FFTW INCLUDE_DIRECTORIES ${SQUIRMERS_FFTW_INCLUDE})
  target_link_libraries(squirmers_core PUBLIC ${SQUIRMERS_FFTW_LIBRARY})
  message(STATUS "squirmers: FFTW ${SQUIRMERS_FFTW_LIBRARY} (matrix-free far field)")
else()
  message(STATUS "squirmers: matrix-free far field on Eigen's FFT (kissfft); FFTW not used")
endif()
find_package(Threads REQUIRED)
target_link_libraries(squirmers_core PUBLIC Threads::Threads)
find_package(OpenMP)  # BEM assembly and Eigen's LU use both cores when available
if(OpenMP_CXX_FOUND)
  target_link_libraries(squirmers_core PUBLIC OpenMP::OpenMP_CXX)
endif()
# Optimise for the CPU that builds (pip install . builds on the machine that runs it): Eigen's
# dense kernels use AVX2/FMA where the CPU has them. Measured (docs/dynamics.md "Cost per
# step"): the stokesian evaluation at N = 64 takes 14.4 ms instead of 21.5 ms, the BEM LU is
# 3.6x faster. Off for binaries that must run on other CPUs.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native SQUIRMERS_HAVE_MARCH_NATIVE)
option(SQUIRMERS_NATIVE "Optimise for this CPU (-march=native)" ${SQUIRMERS_HAVE_MARCH_NATIVE})
if(SQUIRMERS_NATIVE)
  target_compile_options(squirmers_core PUBLIC -march=native)  # PUBLIC: one Eigen ABI everywhere
endif()

if(SQUIRMERS_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB SQUIRMERS_BINDING_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/*.cpp)
  pybind11_add_module(_core ${SQUIRMERS_BINDING_SOURCES})
  target_link_libraries(_core PRIVATE squirmers_core)
  install(TARGETS _core LIBRARY DESTINATION squirmers)
endif()

# The run-file library (cpp/squirmers/io/, HDF5 C library) and the standalone executable
# squirmers-run, when HDF5 is found; pip installs it next to the `squirmers` script.
find_package(HDF5 COMPONENTS C QUIET)
if(HDF5_FOUND)
  file(GLOB SQUIRMERS_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/squirmers/io/*.cpp)
  add_library(squirmers_io STATIC ${SQUIRMERS_IO_SOURCES})
  target_include_directories(squirmers_io PUBLIC ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(squirmers_io PUBLIC ${HDF5_DEFINITIONS})
  target_link_libraries(squirmers_io PUBLIC squirmers_core ${HDF5_C_LIBRARIES})
  target_compile_options(squirmers_io PRIVATE -Wall -Wextra)
  add_executable(squirmers-run ${CMAKE_CURRENT_SOURCE_DIR}/cpp/apps/squirmers_run.cpp)
  target_link_libraries(squirmers-run PRIVATE squirmers_io)
  if(SKBUILD)
    install(TARGETS squirmers-run RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
  else()
    install(TARGETS squirmers-run RUNTIME DESTINATION bin)
  endif()
else()
  message(STATUS "squirmers: HDF5 C library not found: squirmers-run (the standalone executable) "
                 "is not built. Install it (Debian/Ubuntu: apt-get install libhdf5-dev) and "
                 "rebuild; the Python driver `squirmers run` works without it.")
endif()

option(SQUIRMERS_BENCHMARKS "Build the C++ benchmarks benchmarks/*.cpp" OFF)
if(SQUIRMERS_BENCHMARKS)
  file(GLOB SQUIRMERS_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*.cpp)
  foreach(src ${SQUIRMERS_BENCHMARK_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE squirmers_core)
  endforeach()
endif()

if(SQUIRMERS_TESTS)
  enable_testing()
  add_subdirectory(cpp/tests)
endif()
