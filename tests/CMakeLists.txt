find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE TRIBOSPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER TRIBOSPH_TEST_SOURCES EXCLUDE REGEX ".*/tests/mpi/.*")
add_executable(tribosph_tests ${TRIBOSPH_TEST_SOURCES})
target_link_libraries(tribosph_tests PRIVATE tribosph_core GTest::gtest_main)
target_compile_options(tribosph_tests PRIVATE -Wno-psabi)  # sph/lanes.hpp, see ../CMakeLists.txt
target_include_directories(tribosph_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # single_thread.hpp
target_compile_definitions(tribosph_tests PRIVATE
    TRIBOSPH_BINARY="$<TARGET_FILE:tribosph>"
    TRIBOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    $<$<BOOL:${TRIBOSPH_ENABLE_MPI}>:TRIBOSPH_MPIEXEC="${MPIEXEC_EXECUTABLE}">)
add_dependencies(tribosph_tests tribosph)
gtest_discover_tests(tribosph_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Multi-rank tests: the same executable under mpirun with 1 to 4 ranks (3: an uneven split, 4: a
# 2 x 2 grid). OpenMPI refuses to run as root (CI) unless told that it is meant. Under the asan
# preset the leak check is off for processes that load OpenMPI: its plugins' allocations live
# until exit and are reported from unloaded modules, which no suppression can name (tribosph's
# own code is leak-checked by the serial tests).
if(TRIBOSPH_ENABLE_MPI)
  file(GLOB TRIBOSPH_MPI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp)
  add_executable(tribosph_mpi_tests ${TRIBOSPH_MPI_TEST_SOURCES})
  target_link_libraries(tribosph_mpi_tests PRIVATE tribosph_core GTest::gtest)
  target_compile_options(tribosph_mpi_tests PRIVATE -Wno-psabi)  # sph/lanes.hpp, as above
  foreach(ranks 1 2 3 4)
    add_test(NAME mpi.decomposition.np${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                     $<TARGET_FILE:tribosph_mpi_tests>)
    set_tests_properties(mpi.decomposition.np${ranks} PROPERTIES TIMEOUT 300
        ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;ASAN_OPTIONS=detect_leaks=0")
  endforeach()
endif()

# The Python scripts' own checks (Debian's python3 with python3-numpy, scripts/install-deps.sh).
find_program(TRIBOSPH_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TRIBOSPH_PYTHON3)
  add_test(NAME python.reduced_model
           COMMAND ${TRIBOSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_reduced_model.py -v)
  set_tests_properties(python.reduced_model PROPERTIES TIMEOUT 300)
endif()
if(TRIBOSPH_PYTHON3 AND TARGET tribosph_python)
  # The Python package (python/tests, pytest from Debian's python3-pytest) on the built engine.
  add_test(NAME python.package
           COMMAND ${TRIBOSPH_PYTHON3} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python.package PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TRIBOSPH_BINARY=$<TARGET_FILE:tribosph>;TRIBOSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
if(TRIBOSPH_PYTHON3)
  # The documentation against the binary and its links (tests/docs, pytest).
  add_test(NAME python.docs
           COMMAND ${TRIBOSPH_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/docs)
  set_tests_properties(python.docs PROPERTIES TIMEOUT 120
      ENVIRONMENT "TRIBOSPH_BINARY=$<TARGET_FILE:tribosph>;TRIBOSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
