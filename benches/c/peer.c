/* C peer for the batch benchmark: the same SoA Blinn-Phong loops a user would write in C.
 *
 * Two scenes, Blinn-Phong with exponent n, unnormalised normals, RGB out as structure of
 * arrays:
 *   "uniform" (the default): one directional light toward (1, 1, 1), infinite viewer on +z,
 *     so L and H are the same for every sample (computed once);
 *   "local": one point light at (1, 2, 3) with attenuation 1/(1 + 0.1·d + 0.01·d²), a local
 *     eye at (0, 0, 4), positions p = (u, v, 0); per sample it normalises N, L = light − p,
 *     V = eye − p and H = L + V, and calls powf.
 * Built by benches/common/scenario.rs (Peer::start) with
 *   cc -O3 -ffast-math -march=native -o <target>/phong-c-peer benches/c/peer.c -lm
 * so gcc vectorises powf through glibc's libmvec (_ZGVeN16vv_powf on AVX-512,
 * _ZGVdN8vv_powf on AVX2); both loops vectorise (check with -fopt-info-vec).
 *
 * Protocol (so criterion can time it with iter_custom): argv = samples, exponent, tile
 * [, scene]; then for every line "reps" on stdin it shades all samples reps times and
 * prints the elapsed nanoseconds of that work alone on stdout; for a line "check" it shades
 * them once and prints one line "r g b" per sample. The normals and positions
 * follow the same formula as the Rust benches: sample i uses tile position t = i % tile,
 * u = (t % 64)/63·2 − 1, v = (t / 64 % 64)/63·2 − 1, N = (u, v, 1), p = (u, v, 0).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

/* The local scene: I = ka·Ia + f·(kd·max(N̂·L̂, 0) + g·ks·clamp(N̂·Ĥ, 0, 1)^n), light colour
 * white, f = 1/(kc + kl·d + kq·d²), g = 1 if N̂·L̂ > 0. Every direction normalised per sample
 * with 1/sqrtf (gcc -ffast-math turns it into rsqrt + a Newton step). */
static void shade_local(size_t count, const float *restrict nx, const float *restrict ny, const float *restrict nz,
                        const float *restrict px, const float *restrict py, const float *restrict pz,
                        float *restrict r, float *restrict g, float *restrict b, const float light[3],
                        const float att[3], const float eye[3], float shininess, const float amb[3],
                        const float kd[3], const float ks[3]) {
    for (size_t i = 0; i < count; i++) {
        float inv = 1.0f / sqrtf(nx[i] * nx[i] + ny[i] * ny[i] + nz[i] * nz[i]);
        float x = nx[i] * inv, y = ny[i] * inv, z = nz[i] * inv;
        float lx = light[0] - px[i], ly = light[1] - py[i], lz = light[2] - pz[i];
        float d2 = lx * lx + ly * ly + lz * lz;
        float d = sqrtf(d2);
        float il = 1.0f / d;
        lx *= il, ly *= il, lz *= il;
        float f = 1.0f / (att[0] + att[1] * d + att[2] * d2);
        float vx = eye[0] - px[i], vy = eye[1] - py[i], vz = eye[2] - pz[i];
        float iv = 1.0f / sqrtf(vx * vx + vy * vy + vz * vz);
        vx *= iv, vy *= iv, vz *= iv;
        float hx = lx + vx, hy = ly + vy, hz = lz + vz;
        float ih = 1.0f / sqrtf(hx * hx + hy * hy + hz * hz);
        float ndl = x * lx + y * ly + z * lz;
        float ndh = (x * hx + y * hy + z * hz) * ih;
        float lit = ndl > 0.0f ? 1.0f : 0.0f;
        float dif = ndl > 0.0f ? ndl : 0.0f;
        float base = ndh > 0.0f ? (ndh < 1.0f ? ndh : 1.0f) : 0.0f;
        float s = lit * powf(base, shininess);
        r[i] = amb[0] + f * (kd[0] * dif + ks[0] * s);
        g[i] = amb[1] + f * (kd[1] * dif + ks[1] * s);
        b[i] = amb[2] + f * (kd[2] * dif + ks[2] * s);
    }
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: peer SAMPLES EXPONENT TILE [uniform|local]\n");
        return 2;
    }
    int local = argc > 4 && strcmp(argv[4], "local") == 0;
    if (argc > 4 && !local && strcmp(argv[4], "uniform") != 0) {
        fprintf(stderr, "peer: unknown scene %s\n", argv[4]);
        return 2;
    }
    size_t count = strtoull(argv[1], NULL, 10);
    float shininess = strtof(argv[2], NULL);
    size_t tile = strtoull(argv[3], NULL, 10);
    float *buf = malloc(9 * count * sizeof(float));
    if (!buf) return 1;
    float *nx = buf, *ny = buf + count, *nz = buf + 2 * count, *r = buf + 3 * count, *g = buf + 4 * count,
          *b = buf + 5 * count, *px = buf + 6 * count, *py = buf + 7 * count, *pz = buf + 8 * count;
    for (size_t i = 0; i < count; i++) {
        size_t t = i % tile;
        nx[i] = (float)(t % 64) / 63.0f * 2.0f - 1.0f;
        ny[i] = (float)(t / 64 % 64) / 63.0f * 2.0f - 1.0f;
        nz[i] = 1.0f;
        px[i] = nx[i];
        py[i] = ny[i];
        pz[i] = 0.0f;
        r[i] = g[i] = b[i] = 0.0f;
    }
    /* Light toward (1, 1, 1)/√3, viewer +z: H = normalize(L + V). */
    float s3 = 1.0f / sqrtf(3.0f);
    float l[3] = {s3, s3, s3};
    float hv[3] = {s3, s3, s3 + 1.0f};
    float hl = sqrtf(hv[0] * hv[0] + hv[1] * hv[1] + hv[2] * hv[2]);
    float h[3] = {hv[0] / hl, hv[1] / hl, hv[2] / hl};
    float light[3] = {1.0f, 2.0f, 3.0f}, att[3] = {1.0f, 0.1f, 0.01f}, eye[3] = {0.0f, 0.0f, 4.0f};
    float amb[3] = {0.02f, 0.02f, 0.02f}, kd[3] = {0.8f, 0.1f, 0.1f}, ks[3] = {0.5f, 0.5f, 0.5f};
    char line[64];
    double sink = 0.0;
    while (fgets(line, sizeof line, stdin)) {
        if (line[0] == 'c') {
            /* "check": one pass, then every sample's r g b, so the caller can compare the
             * peer with the crate's reference before timing it. */
            if (local)
                shade_local(count, nx, ny, nz, px, py, pz, r, g, b, light, att, eye, shininess, amb, kd, ks);
            else
                shade(count, nx, ny, nz, r, g, b, l, h, shininess, amb, kd, ks);
            for (size_t i = 0; i < count; i++) printf("%.9g %.9g %.9g\n", r[i], g[i], b[i]);
            fflush(stdout);
            continue;
        }
        unsigned long long reps = strtoull(line, NULL, 10);
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        for (unsigned long long k = 0; k < reps; k++) {
            if (local)
                shade_local(count, nx, ny, nz, px, py, pz, r, g, b, light, att, eye, shininess, amb, kd, ks);
            else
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
