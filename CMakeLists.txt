cmake_minimum_required(VERSION 3.25)
project(tribosph VERSION 0.1.0 LANGUAGES CXX)

option(TRIBOSPH_ENABLE_OPENMP "Parallelise the particle loops with OpenMP" ON)
option(TRIBOSPH_ENABLE_MPI "Distributed runs with MPI (domain decomposition)" ON)
option(TRIBOSPH_ENABLE_TESTS "Build the GoogleTest suite" ON)
option(TRIBOSPH_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(TRIBOSPH_WERROR "Treat warnings as errors" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # self-affine surfaces (model/relief)
enable_language(C)  # FindHDF5 test-compiles a C program
# Checkpoints and snapshots (C API). With MPI, the parallel library (Debian
# libhdf5-openmpi-dev: h5pcc), whose MPI-IO driver lets every rank write its own rows; without,
# the serial one (libhdf5-dev: h5cc). Both can be installed side by side.
set(HDF5_PREFER_PARALLEL ${TRIBOSPH_ENABLE_MPI})
# A build directory configured before the writers became parallel cached the serial library:
# forget that choice so that FindHDF5 looks again (preferring the parallel one).
if(TRIBOSPH_ENABLE_MPI AND HDF5_C_COMPILER_EXECUTABLE AND NOT HDF5_C_COMPILER_EXECUTABLE MATCHES "h5pcc")
  get_cmake_property(cached_variables CACHE_VARIABLES)
  foreach(variable IN LISTS cached_variables)
    if(variable MATCHES "^HDF5_")
      unset(${variable} CACHE)
    endif()
  endforeach()
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
if(TRIBOSPH_ENABLE_MPI AND NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "TRIBOSPH_ENABLE_MPI needs the parallel HDF5 library (Debian "
                      "libhdf5-openmpi-dev, scripts/install-deps.sh); found a serial one. "
                      "Build without MPI with -DTRIBOSPH_ENABLE_MPI=OFF")
endif()
if(TRIBOSPH_ENABLE_OPENMP)
  find_package(OpenMP REQUIRED)
endif()
if(TRIBOSPH_ENABLE_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

file(GLOB_RECURSE TRIBOSPH_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER TRIBOSPH_CORE_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
list(FILTER TRIBOSPH_CORE_SOURCES EXCLUDE REGEX ".*/src/python/.*")

add_library(tribosph_core STATIC ${TRIBOSPH_CORE_SOURCES})
target_include_directories(tribosph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tribosph_core PUBLIC tomlplusplus::tomlplusplus CLI11::CLI11 fmt::fmt
                                           nlohmann_json::nlohmann_json HDF5::HDF5
                                           PkgConfig::FFTW3)
# -Wno-psabi: the SIMD lanes of sph/lanes.hpp (8 doubles) are only passed between inlined
# functions, never across an ABI boundary, so GCC's note on their calling convention is moot.
target_compile_options(tribosph_core PRIVATE -Wall -Wextra -Wpedantic -Wno-psabi)
if(TRIBOSPH_WERROR)
  target_compile_options(tribosph_core PRIVATE -Werror)
endif()
if(TRIBOSPH_NATIVE)
  target_compile_options(tribosph_core PUBLIC -march=native)
  target_compile_definitions(tribosph_core PUBLIC TRIBOSPH_NATIVE_BUILD)
endif()
if(TRIBOSPH_ENABLE_OPENMP)
  target_link_libraries(tribosph_core PUBLIC OpenMP::OpenMP_CXX)
endif()
if(TRIBOSPH_ENABLE_MPI)
  target_link_libraries(tribosph_core PUBLIC MPI::MPI_C)
  target_compile_definitions(tribosph_core PUBLIC TRIBOSPH_HAVE_MPI)
endif()
target_compile_definitions(tribosph_core PUBLIC TRIBOSPH_VERSION="${PROJECT_VERSION}")
# io::source_commit(): the sources' git commit, looked up at every build (cmake/source_commit.cmake)
set(TRIBOSPH_SOURCE_COMMIT_CPP ${CMAKE_BINARY_DIR}/generated/source_commit.cpp)
set(TRIBOSPH_SOURCE_COMMIT_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${TRIBOSPH_SOURCE_COMMIT_CPP}
                                -P ${CMAKE_SOURCE_DIR}/cmake/source_commit.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${TRIBOSPH_SOURCE_COMMIT_ARGS})
add_custom_target(tribosph_source_commit
                  COMMAND ${CMAKE_COMMAND} ${TRIBOSPH_SOURCE_COMMIT_ARGS}
                  BYPRODUCTS ${TRIBOSPH_SOURCE_COMMIT_CPP} VERBATIM)
target_sources(tribosph_core PRIVATE ${TRIBOSPH_SOURCE_COMMIT_CPP})
add_dependencies(tribosph_core tribosph_source_commit)

# The material library (configs/materials.toml) compiled in; a change to it reconfigures.
file(READ ${CMAKE_SOURCE_DIR}/configs/materials.toml TRIBOSPH_MATERIALS_TOML)
configure_file(cmake/materials_data.cpp.in ${CMAKE_BINARY_DIR}/generated/materials_data.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/configs/materials.toml)
target_sources(tribosph_core PRIVATE ${CMAKE_BINARY_DIR}/generated/materials_data.cpp)

add_executable(tribosph src/app/main.cpp)
target_link_libraries(tribosph PRIVATE tribosph_core)
set_target_properties(tribosph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The Python package (README "Python"): python/tribosph copied to build/python/tribosph beside
# its engine module _core (pybind11, Debian's pybind11-dev, for Debian's /usr/bin/python3):
# `export PYTHONPATH=$PWD/build/python` after `make build` and `import tribosph` works.
option(TRIBOSPH_ENABLE_PYTHON "Build the Python module tribosph._core (pybind11)" ON)
if(TRIBOSPH_ENABLE_PYTHON)
  if(EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 CONFIG)
endif()
if(TRIBOSPH_ENABLE_PYTHON AND pybind11_FOUND)
  # The engine module links the core: position-independent code, without the interposition
  # that -fPIC would otherwise assume of every global function (it would stop GCC inlining them).
  set_target_properties(tribosph_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(tribosph_core PRIVATE -fno-semantic-interposition)
  pybind11_add_module(tribosph_python NO_EXTRAS src/python/bindings.cpp)  # no LTO: a quick link
  target_link_libraries(tribosph_python PRIVATE tribosph_core)
  target_compile_options(tribosph_python PRIVATE -Wno-psabi)
  set_target_properties(tribosph_python PROPERTIES OUTPUT_NAME _core
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/tribosph)
  file(GLOB TRIBOSPH_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/tribosph/*.py)
  set(TRIBOSPH_PYTHON_COPIES)
  foreach(source ${TRIBOSPH_PYTHON_SOURCES})
    get_filename_component(name ${source} NAME)
    set(copy ${CMAKE_BINARY_DIR}/python/tribosph/${name})
    add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${copy}
                       DEPENDS ${source})
    list(APPEND TRIBOSPH_PYTHON_COPIES ${copy})
  endforeach()
  add_custom_target(tribosph_python_package ALL DEPENDS ${TRIBOSPH_PYTHON_COPIES})
  add_dependencies(tribosph_python tribosph_python_package)
endif()

if(TRIBOSPH_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(TRIBOSPH_ENABLE_BENCH "Build the Google Benchmark suite in bench/" ON)
if(TRIBOSPH_ENABLE_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
