/* The speed yardstick of issue 2: a tight velocity-Verlet loop over all N grains of the
 * vertical chain [HJK eq. 1], absolute overlaps, F = eta delta sqrt(delta) (p = 3/2) or
 * pow(delta, p).  Usage: verlet_reference N steps dt p ; prints ns per contact per step
 * and a checksum (so the loop cannot be optimized away). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

int main(int argc, char **argv) {
    int n = atoi(argv[1]);
    long steps = atol(argv[2]);
    double dt = atof(argv[3]), p = atof(argv[4]);
    double eta = (1.0 + p) * 5657.0, g = 1.0, m = 1.0;
    int hertz = (p == 1.5);
    double *z = malloc((n + 1) * sizeof *z), *v = calloc(n + 1, sizeof *v);
    double *a = calloc(n + 1, sizeof *a), *f = calloc(n + 2, sizeof *f);
    double *d0 = malloc((n + 1) * sizeof *d0);
    for (int k = 0; k < n; k++) d0[k] = pow((k + 1) * m * g / eta, 1.0 / p);
    z[0] = 0.0;
    for (int k = 1; k < n; k++) z[k] = z[k - 1] + 100.0 - d0[k - 1];
    double wall = z[n - 1] + 100.0 - d0[n - 1];
    v[0] = 0.1;
    struct timespec t0, t1;
    for (int step = 0; step <= steps; step++) {
        for (int k = 0; k < n; k++) {
            double next = (k + 1 < n) ? z[k + 1] : wall;
            double d = 100.0 - (next - z[k]);
            d = d > 0.0 ? d : 0.0;
            f[k + 1] = hertz ? eta * d * sqrt(d) : eta * pow(d, p);
        }
        for (int i = 0; i < n; i++) {
            double acc = (f[i] - f[i + 1]) / m + g;
            if (step > 0) v[i] += 0.5 * dt * (a[i] + acc);
            a[i] = acc;
        }
        if (step == steps) break;
        for (int i = 0; i < n; i++) z[i] += dt * v[i] + 0.5 * dt * dt * a[i];
        if (step == 0) clock_gettime(CLOCK_MONOTONIC, &t0);  /* after the first forces */
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double ns = ((t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec)) / ((double)steps * n);
    printf("%.4f %.17g\n", ns, z[n / 2] + v[n / 2]);
    return 0;
}
