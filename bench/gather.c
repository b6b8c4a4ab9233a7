/* gather.c — whether a pair test over SIMD lanes beats the scalar one on
 * this CPU, run by hand:
 *
 *   bagnold_gather
 *
 * The force loop's cost at the paper's rates is the pair test (forces.c,
 * doc/PERFORMANCE.md): decode a pair word, load both disks' positions and
 * the image shift and size of its kind, and keep the pair if it touches or
 * is hinted. Here the same test over 1160 pairs of 1024 disks (the near
 * list of N = 1024 at phi 0.80: each row's partners within 40 of it, as in
 * cell order; a tenth hinted) three ways: scalar and branchless, as
 * forces.c's screen_pairs; four lanes with AVX2 gathers; eight with
 * AVX-512 gathers and a compress of the kept indices. Prints ns per pair,
 * three rounds of each. All three keep the same pairs (the checksum). */
#define _POSIX_C_SOURCE 200809L
#include <immintrin.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define NPAIRS 1160
#define NDISKS 1024
#define KINDS 27
#define REPEATS 200000

static double x[NDISKS], y[NDISKS], sx[32], sy[32], d2[32];
static uint64_t packed[NPAIRS];
static int32_t list[NPAIRS + 16];

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* pair k's test, as forces.c makes it: kept if touching or hinted */
static inline int kept(int k)
{
    const uint64_t q = packed[k];
    const int i = q & 0x0fffffff, j = (q >> 28) & 0x0fffffff, c = (int)(q >> 59);
    const double dx = x[i] - x[j] + sx[c], dy = y[i] - y[j] + sy[c];
    return (dx * dx + dy * dy < d2[c]) | (int)((q >> 58) & 1);
}

__attribute__((noinline)) static int scalar(void)
{
    int n = 0;
    for (int k = 0; k < NPAIRS; k++) {
        list[n] = k;
        n += kept(k);
    }
    return n;
}

__attribute__((noinline, target("avx2"))) static int avx2(void)
{
    const __m256i low28 = _mm256_set1_epi64x(0x0fffffff);
    int n = 0, k = 0;
    for (; k + 4 <= NPAIRS; k += 4) {
        const __m256i q = _mm256_loadu_si256((const __m256i *)(packed + k));
        const __m256i i = _mm256_and_si256(q, low28);
        const __m256i j = _mm256_and_si256(_mm256_srli_epi64(q, 28), low28);
        const __m256i c = _mm256_srli_epi64(q, 59);
        const __m256d dx = _mm256_add_pd(_mm256_sub_pd(_mm256_i64gather_pd(x, i, 8),
                                                       _mm256_i64gather_pd(x, j, 8)),
                                         _mm256_i64gather_pd(sx, c, 8));
        const __m256d dy = _mm256_add_pd(_mm256_sub_pd(_mm256_i64gather_pd(y, i, 8),
                                                       _mm256_i64gather_pd(y, j, 8)),
                                         _mm256_i64gather_pd(sy, c, 8));
        const __m256d r2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
        int m = _mm256_movemask_pd(_mm256_cmp_pd(r2, _mm256_i64gather_pd(d2, c, 8), _CMP_LT_OQ))
                | _mm256_movemask_pd(_mm256_castsi256_pd(_mm256_slli_epi64(q, 5)));  /* hint */
        for (; m; m &= m - 1)
            list[n++] = k + __builtin_ctz(m);
    }
    for (; k < NPAIRS; k++) {
        list[n] = k;
        n += kept(k);
    }
    return n;
}

__attribute__((noinline, target("avx512f,avx512vl"))) static int avx512(void)
{
    const __m512i low28 = _mm512_set1_epi64(0x0fffffff), hint = _mm512_set1_epi64(1LL << 58);
    const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    int n = 0, k = 0;
    for (; k + 8 <= NPAIRS; k += 8) {
        const __m512i q = _mm512_loadu_si512(packed + k);
        const __m512i i = _mm512_and_si512(q, low28);
        const __m512i j = _mm512_and_si512(_mm512_srli_epi64(q, 28), low28);
        const __m512i c = _mm512_srli_epi64(q, 59);
        const __m512d dx = _mm512_add_pd(_mm512_sub_pd(_mm512_i64gather_pd(i, x, 8),
                                                       _mm512_i64gather_pd(j, x, 8)),
                                         _mm512_i64gather_pd(c, sx, 8));
        const __m512d dy = _mm512_add_pd(_mm512_sub_pd(_mm512_i64gather_pd(i, y, 8),
                                                       _mm512_i64gather_pd(j, y, 8)),
                                         _mm512_i64gather_pd(c, sy, 8));
        const __m512d r2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
        const __mmask8 m = _mm512_cmp_pd_mask(r2, _mm512_i64gather_pd(c, d2, 8), _CMP_LT_OQ)
                           | _mm512_test_epi64_mask(q, hint);
        const __m256i at = _mm256_add_epi32(lanes, _mm256_set1_epi32(k));
        _mm256_storeu_si256((__m256i *)(list + n), _mm256_maskz_compress_epi32(m, at));
        n += __builtin_popcount(m);
    }
    for (; k < NPAIRS; k++) {
        list[n] = k;
        n += kept(k);
    }
    return n;
}

static void time_it(const char *name, int (*test)(void))
{
    long sum = 0;
    const double t0 = now();
    for (int r = 0; r < REPEATS; r++)
        sum += test();
    printf("  %-7s %.3f ns/pair  (checksum %ld)\n", name,
           (now() - t0) / REPEATS / NPAIRS * 1e9, sum);
}

int main(void)
{
    srand(1);
    for (int i = 0; i < NDISKS; i++) {
        x[i] = i * 0.03;
        y[i] = (i % 32) * 1.1;
    }
    for (int c = 0; c < 32; c++) {
        sx[c] = (c % 9) * 0.1 - 0.4;
        sy[c] = 0.0;
        d2[c] = 1.0 + 0.1 * (c % 3);
    }
    int i = 0;
    for (int k = 0; k < NPAIRS; k++) {
        if (rand() % 100 < 88 && i < NDISKS - 1)
            i++;
        const int after = i + 1 + rand() % 40, j = after < NDISKS ? after : NDISKS - 1;
        const uint64_t kind = (uint64_t)(rand() % KINDS), hinted = rand() % 10 == 0;
        packed[k] = (uint64_t)i | (uint64_t)j << 28 | hinted << 58 | kind << 59;
    }
    __builtin_cpu_init();
    for (int round = 0; round < 3; round++) {
        printf("round %d\n", round + 1);
        time_it("scalar", scalar);
        if (__builtin_cpu_supports("avx2"))
            time_it("avx2", avx2);
        if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl"))
            time_it("avx512", avx512);
    }
    return 0;
}
