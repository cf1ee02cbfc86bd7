cmake_minimum_required(VERSION 3.25)
project(shearbox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SHEARBOX_WERROR "Treat warnings as errors" ON)
option(SHEARBOX_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SHEARBOX_FUZZ "Build the libFuzzer targets (clang only)" OFF)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# Results must not depend on the compiler contracting a*b+c into one rounding: bit-identical
# output across builds and thread counts is a promise of the program.
add_compile_options(-ffp-contract=off)
# GCC's SLP vectorizer still fuses a pair a*b - c, a*b + c into one vfmaddsub where the target has
# FMA (GCC 12 with -march=native), -ffp-contract=off or not: the scalar loops then no longer give
# the vector kernels' bits, and the kernel tests fail. Off, it costs the default build nothing
# measurable (docs/performance.md, What did not help, Session 24), and a -march=native build gives
# the default build's bits.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-slp-vectorize)
endif()

function(shearbox_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion
                         -Wno-missing-field-initializers)  # designated initializers rely on defaults
  if(SHEARBOX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# One library per layer of DESIGN.md section 5; each folder of src/ is one layer (with its
# subfolders: scenarios/shear_box/ is the shear-box scenario).
function(shearbox_layer name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(sources)
    add_library(shearbox_${name} STATIC ${sources})
    target_include_directories(shearbox_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(shearbox_${name} PUBLIC ${ARGN})
    shearbox_warnings(shearbox_${name})
  else()  # a layer of headers only
    add_library(shearbox_${name} INTERFACE)
    target_include_directories(shearbox_${name} INTERFACE ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(shearbox_${name} INTERFACE ${ARGN})
  endif()
endfunction()

shearbox_layer(engine OpenMP::OpenMP_CXX fmt::fmt)
shearbox_layer(measure shearbox_engine)
shearbox_layer(output shearbox_engine fmt::fmt nlohmann_json::nlohmann_json)
shearbox_layer(scene shearbox_engine PkgConfig::TOMLPP fmt::fmt)
shearbox_layer(scenarios shearbox_scene shearbox_measure shearbox_output)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(shearbox ${cli_sources})
target_link_libraries(shearbox PRIVATE shearbox_scenarios CLI11::CLI11)
shearbox_warnings(shearbox)
target_compile_definitions(shearbox PRIVATE SHEARBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# MPI (OpenMPI from Debian) spreads `shearbox sweep` over ranks; without it the sweep uses threads.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(shearbox PRIVATE MPI::MPI_CXX)
  target_compile_definitions(shearbox PRIVATE SHEARBOX_HAVE_MPI)
endif()

enable_testing()
add_subdirectory(tests)
if(SHEARBOX_BENCHMARKS)
  add_subdirectory(bench)
endif()
