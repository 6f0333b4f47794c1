# Benchmarks of issue "Performance: benchmarks" (see bench/README.md):
#   tribosph_bench  Google Benchmark micro-benchmarks of the hot paths of tribosph_core;
#   tribosph_peak   this machine's FP64 FMA peak, memory bandwidth and time per vectorised exp;
#   tribosph_growth the integrators' growth factor per step against the Courant number.
# bench/run.sh times whole runs of the reference cases and compares them with these peaks.
find_package(OpenMP REQUIRED)
find_package(benchmark QUIET)

if(benchmark_FOUND)
  add_executable(tribosph_bench
      micro/exp_bench.cpp
      micro/kernel_bench.cpp
      micro/neighbor_list_bench.cpp
      micro/rate_bench.cpp
      micro/reference_case.cpp)
  target_link_libraries(tribosph_bench PRIVATE tribosph_core benchmark::benchmark_main)
  target_compile_definitions(tribosph_bench PRIVATE TRIBOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # -fopenmp-simd: the `omp simd` loops vectorise even with TRIBOSPH_ENABLE_OPENMP=OFF.
  # -Wno-psabi: exp_bench passes sph::Lanes between inlined functions (as tribosph_core).
  target_compile_options(tribosph_bench PRIVATE -Wall -Wextra -Wpedantic -Wno-psabi -fopenmp-simd)
else()
  message(WARNING "Google Benchmark (Debian: libbenchmark-dev) not found: no tribosph_bench")
endif()

# The integrators' growth factor per step against the Courant number (BENCHMARKS.md, "Stability of the step").
add_executable(tribosph_growth stability/growth_map.cpp)
target_link_libraries(tribosph_growth PRIVATE tribosph_core OpenMP::OpenMP_CXX)
target_compile_options(tribosph_growth PRIVATE -Wall -Wextra -Wpedantic)

set(TRIBOSPH_PEAK_SOURCES
    peak/exp_rate.cpp
    peak/fma_rate.cpp
    peak/main.cpp
    peak/triad_bandwidth.cpp)
add_executable(tribosph_peak ${TRIBOSPH_PEAK_SOURCES})
target_include_directories(tribosph_peak PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tribosph_peak PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(tribosph_peak PRIVATE -Wall -Wextra -Wpedantic)
# The peaks are those of this CPU's widest vector unit, whatever the project's build flags.
set_source_files_properties(${TRIBOSPH_PEAK_SOURCES} PROPERTIES COMPILE_OPTIONS "-O3;-march=native")
