#pragma once
// CREEPDEM_VECTOR_CLONES before a function compiles it three times, for AVX-512, AVX2 and the
// x86-64 baseline (SSE2), and the loader picks the widest the CPU has. The clones run the same
// IEEE operations in more lanes: no FMA (the library builds with -ffp-contract=off, and the
// baseline has none), no reassociation, so the bits are the same whichever runs and results
// do not depend on the machine (tests/test_rate_process.cpp checks one such function).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CREEPDEM_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define CREEPDEM_VECTOR_CLONES
#endif
