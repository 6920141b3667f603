#pragma once
// The attribute of the functions that compute several lanes at once (internal: the smooth
// strikes, the curved sides' refinement, the curved parts' intersection): where the compiler
// can, they are also compiled for AVX2 and the processor picks the build at load time. AVX2
// alone, not FMA: every product and sum is rounded as in the scalar build, so both builds give
// the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define PIXSRP_LANE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PIXSRP_LANE_CLONES
#endif

// What those functions call for each lane: always inlined, so that it is compiled into each build
// of its caller (a call would leave the lanes to the baseline build, one at a time).
#if defined(__GNUC__)
#define PIXSRP_LANE_INLINE inline __attribute__((always_inline))
#else
#define PIXSRP_LANE_INLINE inline
#endif
