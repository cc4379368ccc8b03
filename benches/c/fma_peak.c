/* Peak FMA throughput of this machine at every vector width it has, for the op-count limits
 * in docs/performance.md: ten independent chains of vfmadd (enough to cover a 4-cycle
 * latency on two FMA ports), timed with clock_gettime, on
 *   zmm (512-bit, 16 lanes) when the CPU has AVX-512F: the limit of the AVX-512 loop;
 *   ymm (256-bit, 8 lanes) when it has AVX2 + FMA: the limit of the AVX2 loop;
 *   xmm (128-bit, 4 lanes, SSE mul + add, no FMA) always, for reference.
 * Each width is compiled with its own target attribute and chosen at run time
 * (__builtin_cpu_supports), so the file builds with any -march, AVX2-only machines included
 * (checked by .ci/peer-check with -march=haswell, skylake-avx512 and native):
 *
 *   gcc -O2 -march=native -o target/fma_peak benches/c/fma_peak.c && target/fma_peak
 *
 * Optional argument: millions of iterations per width (default 100). Output, one line per
 * width the CPU has: "<reg> FMA: <vector FMAs per ns> per ns, <lane FMAs per ns> lanes per
 * ns (checksum ...)". Not part of the crate's build; CI only builds it and runs it briefly. */
#include <immintrin.h>
#include <stdio.h>
#include <stdlib.h>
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

static void report(const char *reg, int lanes, long n, double ns, float checksum) {
    double per_ns = n * 10.0 / ns;
    printf("%s FMA: %.2f per ns, %.1f lanes per ns (checksum %g)\n", reg, per_ns, per_ns * lanes, checksum);
}

__attribute__((target("avx512f"))) static void zmm(long n, float seed) {
    __m512 b = _mm512_set1_ps(seed * 0.999999f), c = _mm512_set1_ps(1e-7f);
    CHAINS(__m512, _mm512_set1_ps(seed));
    double t0 = now_ns();
    for (long k = 0; k < n; k++) { STEP(_mm512_fmadd_ps); KEEP; }
    double ns = now_ns() - t0;
    __m512 s = _mm512_add_ps(_mm512_add_ps(a0, a1), _mm512_add_ps(a2, a3));
    s = _mm512_add_ps(s, _mm512_add_ps(_mm512_add_ps(a4, a5), _mm512_add_ps(a6, a7)));
    s = _mm512_add_ps(s, _mm512_add_ps(a8, a9));
    report("zmm", 16, n, ns, _mm512_reduce_add_ps(s));
}

__attribute__((target("avx2,fma"))) static void ymm(long n, float seed) {
    __m256 b = _mm256_set1_ps(seed * 0.999999f), c = _mm256_set1_ps(1e-7f);
    CHAINS(__m256, _mm256_set1_ps(seed));
    double t0 = now_ns();
    for (long k = 0; k < n; k++) { STEP(_mm256_fmadd_ps); KEEP; }
    double ns = now_ns() - t0;
    __m256 s = _mm256_add_ps(_mm256_add_ps(a0, a1), _mm256_add_ps(a8, a9));
    s = _mm256_add_ps(s, _mm256_add_ps(_mm256_add_ps(a2, a3), _mm256_add_ps(a4, a5)));
    s = _mm256_add_ps(s, _mm256_add_ps(a6, a7));
    float out[8];
    _mm256_storeu_ps(out, s);
    report("ymm", 8, n, ns, out[0] + out[7]);
}

/* SSE has no FMA: a multiply and an add per step, counted as one "FMA" (two flops). */
static inline __m128 mul_add_sse(__m128 a, __m128 b, __m128 c) { return _mm_add_ps(_mm_mul_ps(a, b), c); }

static void xmm(long n, float seed) {
    __m128 b = _mm_set1_ps(seed * 0.999999f), c = _mm_set1_ps(1e-7f);
    CHAINS(__m128, _mm_set1_ps(seed));
    double t0 = now_ns();
    for (long k = 0; k < n; k++) { STEP(mul_add_sse); KEEP; }
    double ns = now_ns() - t0;
    __m128 s = _mm_add_ps(_mm_add_ps(a0, a1), _mm_add_ps(a8, a9));
    s = _mm_add_ps(s, _mm_add_ps(_mm_add_ps(a2, a3), _mm_add_ps(a4, a5)));
    s = _mm_add_ps(s, _mm_add_ps(a6, a7));
    float out[4];
    _mm_storeu_ps(out, s);
    report("xmm (mul+add)", 4, n, ns, out[0] + out[3]);
}

int main(int argc, char **argv) {
    long n = (argc > 1 ? strtol(argv[1], NULL, 10) : 100) * 1000000L;
    float seed = argc > 99 ? 2.0f : 1.0f; /* 1, unknown to the compiler: the chains stay finite */
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) zmm(n, seed);
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) ymm(n, seed);
    xmm(n, seed);
    return 0;
}
