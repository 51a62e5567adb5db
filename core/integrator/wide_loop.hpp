// RAILCAR_WIDE_LOOP: compile a loop function twice, for AVX2 and for the
// x86-64 baseline (SSE2), and let the loader pick the clone once for the CPU it
// runs on (GCC target_clones, a GNU ifunc). For the per-step passes over the
// state vector (the RK4 stage updates, the run's bound and YMAX checks): a few
// hundred operations on 2 nq doubles, about a sixth of a run on a profile,
// which run 4 wide instead of 2. The clones do the same IEEE operations in the
// same order on each element, so they give the same bits; the build's
// -ffp-contract=off holds in them (no fused multiply-add), and AVX2 does not
// enable FMA instructions anyway.
//
// Off under AddressSanitizer (its instrumentation and the ifunc resolver, which
// runs before the sanitizer's runtime is set up, do not mix) and off the
// compilers and targets that lack target_clones: the plain loop then.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define RAILCAR_WIDE_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define RAILCAR_WIDE_LOOP
#endif

// RAILCAR_AVX512_LOOP: a third form of such a loop, for AVX-512 with 512-bit
// vectors, for the passes over 8 lanes (a row of the lane batch one
// register). Not a clone in RAILCAR_WIDE_LOOP: GCC 12 prefers 256-bit vectors
// on AVX-512 (its default prefer-vector-width), so such a clone stays 256
// bits wide (docs/performance.md, "Where a lane sweep's time goes"). The
// caller calls it only where the CPU has AVX-512F (railcar_avx512(), at run
// time); the same operations on each element, so the same bits (no FMA:
// -ffp-contract=off holds here too). Off where RAILCAR_WIDE_LOOP is
// (RAILCAR_HAVE_AVX512_LOOP undefined: the caller keeps its other form).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define RAILCAR_HAVE_AVX512_LOOP 1
#define RAILCAR_AVX512_LOOP __attribute__((target("avx512f,prefer-vector-width=512")))
/// The CPU has AVX-512F (asked once).
inline bool railcar_avx512() {
  static const bool has = __builtin_cpu_supports("avx512f");
  return has;
}
#endif
