/* Peak 512-bit FMA throughput of this machine, for the op-count limit in
 * docs/performance.md: ten independent chains of vfmadd on zmm registers (enough to cover
 * the 4-cycle latency on two FMA ports), timed with clock_gettime; and the same on ymm.
 *
 *   gcc -O2 -march=native -o target/fma_peak benches/c/fma_peak.c && target/fma_peak
 *
 * Not part of the crate's build; run by hand. */
#include <immintrin.h>
#include <stdio.h>
#include <time.h>

static double now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e9 + t.tv_nsec;
}

#define CHAINS(T, init) T a0 = init, a1 = init, a2 = init, a3 = init, a4 = init, \
    a5 = init, a6 = init, a7 = init, a8 = init, a9 = init
#define STEP(f) a0 = f(a0, b, c); a1 = f(a1, b, c); a2 = f(a2, b, c); a3 = f(a3, b, c); \
    a4 = f(a4, b, c); a5 = f(a5, b, c); a6 = f(a6, b, c); a7 = f(a7, b, c);             \
    a8 = f(a8, b, c); a9 = f(a9, b, c)
#define KEEP __asm__ volatile("" : "+v"(a0), "+v"(a1), "+v"(a2), "+v"(a3), "+v"(a4), \
    "+v"(a5), "+v"(a6), "+v"(a7), "+v"(a8), "+v"(a9))

int main(int argc, char **argv) {
    (void)argv;
    const long n = 100000000;
    {
        __m512 b = _mm512_set1_ps(argc * 0.999999f), c = _mm512_set1_ps(1e-7f);
        CHAINS(__m512, _mm512_set1_ps((float)argc));
        double t0 = now_ns();
        for (long k = 0; k < n; k++) { STEP(_mm512_fmadd_ps); KEEP; }
        double ns = now_ns() - t0;
        __m512 s = _mm512_add_ps(_mm512_add_ps(a0, a1), _mm512_add_ps(a2, a3));
        s = _mm512_add_ps(s, _mm512_add_ps(_mm512_add_ps(a4, a5), _mm512_add_ps(a6, a7)));
        s = _mm512_add_ps(s, _mm512_add_ps(a8, a9));
        printf("zmm FMA: %.2f per ns (checksum %g)\n", n * 10.0 / ns, _mm512_reduce_add_ps(s));
    }
    {
        __m256 b = _mm256_set1_ps(argc * 0.999999f), c = _mm256_set1_ps(1e-7f);
        CHAINS(__m256, _mm256_set1_ps((float)argc));
        double t0 = now_ns();
        for (long k = 0; k < n; k++) { STEP(_mm256_fmadd_ps); KEEP; }
        double ns = now_ns() - t0;
        __m256 s = _mm256_add_ps(_mm256_add_ps(a0, a1), _mm256_add_ps(a8, a9));
        s = _mm256_add_ps(s, _mm256_add_ps(_mm256_add_ps(a2, a3), _mm256_add_ps(a4, a5)));
        s = _mm256_add_ps(s, _mm256_add_ps(a6, a7));
        printf("ymm FMA: %.2f per ns (checksum %g)\n", n * 10.0 / ns, s[0] + s[7]);
    }
    return 0;
}
