/* clones.h — compiling the step's hot functions three times (internal).
 *
 * BG_CLONED compiles a function for AVX-512 (x86-64-v4), for AVX2 and for
 * any x86-64, the version chosen at load time. All do the same IEEE
 * operations (no FMA contraction in ISO C mode), so the numbers are the
 * same on every machine; -DBG_NO_CLONES builds one version, to check
 * that. The AVX-512 clone steps 5-21% faster than the AVX2 one on a Zen 4
 * (doc/PERFORMANCE.md). A function
 * a clone calls is compiled for the clone's target only if it is inlined
 * into it, so each loop of the step sits in a cloned function. */
#ifndef BG_CLONES_H
#define BG_CLONES_H

/* A loop that must be inlined into its cloned caller, or it would be
 * compiled for plain x86-64 only (GCC stops inlining when a function has
 * many compile-time variants). */
#ifdef __GNUC__
#define BG_INLINE static inline __attribute__((always_inline))
#else
#define BG_INLINE static inline
#endif

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(BG_NO_CLONES)
#define BG_CLONED __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define BG_CLONED
#endif

#endif
