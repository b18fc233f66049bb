#pragma once
// BRASH_SIMD_CLONES: compile a function for AVX-512, AVX2 and the baseline instruction set, the
// loader choosing one for the machine (GCC/Clang target_clones). With fused multiply-add
// contraction off (CMakeLists.txt) every version gives the same bits.
#if defined(__x86_64__) && defined(__GNUC__)
#define BRASH_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define BRASH_SIMD_CLONES
#endif
