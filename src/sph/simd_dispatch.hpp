#pragma once

/// TRIBOSPH_TARGET_CLONES compiles a hot function for several x86-64 instruction sets and picks
/// the best at run time (GCC function multi-versioning), so the portable build still runs its
/// pair loop with AVX2 or AVX-512. Off for -march=native builds, other compilers and CPUs.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(TRIBOSPH_NATIVE_BUILD)
#define TRIBOSPH_TARGET_CLONES __attribute__((target_clones("default", "avx2", "avx512f")))
#else
#define TRIBOSPH_TARGET_CLONES
#endif
