/* The speed yardstick of issue 12: a tight PEFRL loop over the window that follows the
 * front of the chain [HJK eq. 1] at both ends, exactly the work of granaudit's depth study
 * (numerics/kernels.advance_following): relative coordinates, the force's Taylor series
 * (9 terms, Horner) inside its radius and the closed form outside, grains behind the
 * trailing edge frozen, grains ahead below a tolerance skipped.  No recording.
 *
 * Usage: window_reference N steps dt p v_i t1 expo w0 w_exp w_min tol_u tol_v radius
 * prints: wall seconds, ns per integrated grain per stage, grain updates, a checksum. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define TERMS 9

static double series(double r, const double *c) {
    double acc = c[TERMS - 1];
    for (int j = TERMS - 2; j >= 0; j--) acc = c[j] + r * acc;
    return r * acc;
}

static double far_force(double r, double p, int hertz) {
    if (r <= -1.0) return -1.0;
    if (hertz) {
        double s = sqrt(1.0 + r);
        return r * (2.0 + r + s) / (1.0 + s);
    }
    return expm1(p * log1p(r));
}

int main(int argc, char **argv) {
    if (argc != 14) {
        fprintf(stderr, "usage: %s N steps dt p v_i t1 expo w0 w_exp w_min tol_u tol_v radius\n",
                argv[0]);
        return 2;
    }
    int n = atoi(argv[1]);
    long steps = atol(argv[2]);
    double dt = atof(argv[3]), p = atof(argv[4]), v_i = atof(argv[5]);
    double t1 = atof(argv[6]), expo = atof(argv[7]), w0 = atof(argv[8]), w_exp = atof(argv[9]);
    double w_min = atof(argv[10]), tol_u = atof(argv[11]), tol_v = atof(argv[12]);
    double radius = atof(argv[13]);
    double eta = (1.0 + p) * 5657.0;
    int hertz = (p == 1.5);
    /* PEFRL, Omelyan, Mryglod & Folk (2002), eq. (20) */
    const double xi = 0.1786178958448091, lam = -0.2123418310626054, chi = -0.06626458266981849;
    const double drift[5] = {xi, chi, 1 - 2 * (chi + xi), chi, xi};
    const double kick[4] = {(1 - 2 * lam) / 2, lam, lam, (1 - 2 * lam) / 2};
    double c[TERMS], b = 1.0;
    for (int j = 1; j <= TERMS; j++) {
        b *= (p - (j - 1)) / j;
        c[j - 1] = b;
    }
    double *u = calloc(n + 1, sizeof *u), *v = calloc(n + 1, sizeof *v);
    double *a = calloc(n + 1, sizeof *a), *q = calloc(n + 1, sizeof *q);
    double *load = malloc(n * sizeof *load), *invd = malloc(n * sizeof *invd);
    for (int k = 0; k < n; k++) {
        load[k] = (k + 1) * 1.0;
        invd[k] = 1.0 / pow((k + 1) / eta, 1.0 / p);
    }
    v[0] = v_i;
    int w = 5 < n ? 5 : n, lo = 0;
    long work = 0;
    struct timespec t0, t_1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long step = 1; step <= steps; step++) {
        for (int s = 0; s < 4; s++) {
            double cd = drift[s] * dt, ck = kick[s] * dt;
            for (int i = lo; i < w; i++) u[i] += cd * v[i];
            int k0 = lo > 0 ? lo - 1 : 0, far = 0;
            for (int k = k0; k < w; k++) {
                double r = (u[k] - u[k + 1]) * invd[k];
                q[k + 1] = load[k] * series(r, c);
                far += fabs(r) >= radius;
            }
            if (far)
                for (int k = k0; k < w; k++) {
                    double r = (u[k] - u[k + 1]) * invd[k];
                    if (fabs(r) >= radius) q[k + 1] = load[k] * far_force(r, p, hertz);
                }
            for (int i = lo; i < w; i++) a[i] = q[i] - q[i + 1];
            for (int i = lo; i < w; i++) v[i] += ck * a[i];
            work += w - lo;
        }
        double cd = drift[4] * dt;
        for (int i = lo; i < w; i++) u[i] += cd * v[i];
        int i = w - 1;
        while (i >= 0 && fabs(u[i]) <= tol_u && fabs(v[i]) <= tol_v) i--;
        w = i + 1 + 4 < n ? i + 1 + 4 : n;
        if (w0 > 0.0) {
            double nf = pow(step * dt / t1, 1.0 / expo);
            double width = w0 * pow(nf, w_exp);
            int cut = (int)(nf - (width > w_min ? width : w_min)) - 1;
            if (cut > lo) lo = cut < w ? cut : w;
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &t_1);
    double sec = (t_1.tv_sec - t0.tv_sec) + 1e-9 * (t_1.tv_nsec - t0.tv_nsec);
    double check = 0.0;
    for (int k = lo; k < w; k++) check += u[k] + v[k];
    printf("%.6f %.4f %ld %.17g\n", sec, 1e9 * sec / (double)work, work, check);
    return 0;
}
