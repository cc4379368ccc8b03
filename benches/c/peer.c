/* C peer for the batch benchmark: the same SoA Blinn-Phong loop a user would write in C.
 *
 * One directional light, infinite viewer, Blinn-Phong with exponent n, unnormalised
 * normals, RGB out as structure of arrays. Built by benches/c/peer.rs with
 *   cc -O3 -ffast-math -march=native -o <target>/phong-c-peer benches/c/peer.c -lm
 * so gcc vectorises powf through glibc's libmvec (_ZGVeN16vv_powf on AVX-512).
 *
 * Protocol (so criterion can time it with iter_custom): argv = samples, exponent, tile;
 * then for every line "reps" on stdin it shades all samples reps times and prints the
 * elapsed nanoseconds of that work alone on stdout. The normals follow the same formula
 * as the Rust benches: sample i uses tile position t = i % tile, u = (t % 64)/63·2 − 1,
 * v = (t / 64 % 64)/63·2 − 1, N = (u, v, 1).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static void shade(size_t count, const float *restrict nx, const float *restrict ny, const float *restrict nz,
                  float *restrict r, float *restrict g, float *restrict b, const float l[3], const float h[3],
                  float shininess, const float amb[3], const float kd[3], const float ks[3]) {
    for (size_t i = 0; i < count; i++) {
        float inv = 1.0f / sqrtf(nx[i] * nx[i] + ny[i] * ny[i] + nz[i] * nz[i]);
        float x = nx[i] * inv, y = ny[i] * inv, z = nz[i] * inv;
        float ndl = x * l[0] + y * l[1] + z * l[2];
        float ndh = x * h[0] + y * h[1] + z * h[2];
        float lit = ndl > 0.0f ? 1.0f : 0.0f;
        float d = ndl > 0.0f ? ndl : 0.0f;
        float base = ndh > 0.0f ? (ndh < 1.0f ? ndh : 1.0f) : 0.0f;
        float s = lit * powf(base, shininess);
        r[i] = amb[0] + kd[0] * d + ks[0] * s;
        g[i] = amb[1] + kd[1] * d + ks[1] * s;
        b[i] = amb[2] + kd[2] * d + ks[2] * s;
    }
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: peer SAMPLES EXPONENT TILE\n");
        return 2;
    }
    size_t count = strtoull(argv[1], NULL, 10);
    float shininess = strtof(argv[2], NULL);
    size_t tile = strtoull(argv[3], NULL, 10);
    float *buf = malloc(6 * count * sizeof(float));
    if (!buf) return 1;
    float *nx = buf, *ny = buf + count, *nz = buf + 2 * count, *r = buf + 3 * count, *g = buf + 4 * count,
          *b = buf + 5 * count;
    for (size_t i = 0; i < count; i++) {
        size_t t = i % tile;
        nx[i] = (float)(t % 64) / 63.0f * 2.0f - 1.0f;
        ny[i] = (float)(t / 64 % 64) / 63.0f * 2.0f - 1.0f;
        nz[i] = 1.0f;
        r[i] = g[i] = b[i] = 0.0f;
    }
    /* Light toward (1, 1, 1)/√3, viewer +z: H = normalize(L + V). */
    float s3 = 1.0f / sqrtf(3.0f);
    float l[3] = {s3, s3, s3};
    float hv[3] = {s3, s3, s3 + 1.0f};
    float hl = sqrtf(hv[0] * hv[0] + hv[1] * hv[1] + hv[2] * hv[2]);
    float h[3] = {hv[0] / hl, hv[1] / hl, hv[2] / hl};
    float amb[3] = {0.02f, 0.02f, 0.02f}, kd[3] = {0.8f, 0.1f, 0.1f}, ks[3] = {0.5f, 0.5f, 0.5f};
    char line[64];
    double sink = 0.0;
    while (fgets(line, sizeof line, stdin)) {
        unsigned long long reps = strtoull(line, NULL, 10);
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        for (unsigned long long k = 0; k < reps; k++) {
            shade(count, nx, ny, nz, r, g, b, l, h, shininess, amb, kd, ks);
            __asm__ volatile("" : : "r"(r) : "memory");
        }
        clock_gettime(CLOCK_MONOTONIC, &t1);
        sink += r[count / 2];
        long long ns = (long long)(t1.tv_sec - t0.tv_sec) * 1000000000LL + (t1.tv_nsec - t0.tv_nsec);
        printf("%lld\n", ns);
        fflush(stdout);
    }
    free(buf);
    return sink == 12345.0;
}
