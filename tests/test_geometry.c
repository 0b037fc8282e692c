/*
** test_geometry.c: curvature and bending energy against exact values on a
** sphere, a cylinder and a flat slab.
*/
#include "test.h"
#include "build.h"
#include "energy.h"
#include "fixtures.h"
#include "geometry.h"
#include "sim.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Sphere (frequency 16 = subdivision level 4, N = 2562): mean H R within
** 0.5% of 1; bending energy within 1% of 8 pi kappa (any radius). */
int test_geom_sphere(void) {
  tt_mesh *m;
  double R;
  ASSERT_OK(tt_build_icosphere(16, &m, &R));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  double hsum = 0, hmin = 1e9, hmax = -1e9;
  for (int v = 0; v < s->m->nv; v++) {
    double h = 0.5 * tt_geom_2h(&s->g, s->m, v) * R;
    hsum += h;
    hmin = fmin(hmin, h);
    hmax = fmax(hmax, h);
  }
  double hmean = hsum / s->m->nv;
  printf("sphere N=%d R=%.4f: <H R> = %.6f (min %.4f max %.4f), E_bend/(8 pi kappa) = %.6f\n",
         s->m->nv, R, hmean, hmin, hmax, s->e[TT_E_BEND] / (8 * M_PI * 10.0));
  ASSERT_NEAR(hmean, 1.0, 0.005);
  ASSERT_REL(s->e[TT_E_BEND], 8 * M_PI * 10.0, 0.01);
  /* principal curvatures agree with H and are both near 1/R; K near 1/R^2 */
  double c1s = 0, c2s = 0, ks = 0;
  for (int v = 0; v < s->m->nv; v++) {
    double c1, c2, h, k;
    tt_geom_principal(&s->g, s->m, v, &c1, &c2, NULL, NULL, &h, &k);
    ASSERT_NEAR(h, 0.5 * tt_geom_2h(&s->g, s->m, v), 1e-12);
    ASSERT(c1 >= c2);
    c1s += c1 * R;
    c2s += c2 * R;
    ks += k * R * R;
  }
  ASSERT_NEAR(c1s / s->m->nv, 1.0, 0.02);
  ASSERT_NEAR(c2s / s->m->nv, 1.0, 0.02);
  ASSERT_NEAR(ks / s->m->nv, 1.0, 0.02);
  /* area and volume against 4 pi R^2 and 4/3 pi R^3 (inscribed mesh: a
  ** little below, within 1%) */
  ASSERT_REL(tt_geom_area(&s->g, s->m), 4 * M_PI * R * R, 0.01);
  ASSERT_REL(tt_geom_volume(s->m), 4.0 / 3 * M_PI * R * R * R, 0.01);
  tt_sim_free(s);
  return 0;
}

/* Error of <H R> on regular icospheres falls with refinement. */
int test_geom_sphere_converges(void) {
  double prev = 1e9;
  for (int nu = 4; nu <= 32; nu *= 2) {
    tt_mesh *m;
    double R;
    ASSERT_OK(tt_build_icosphere(nu, &m, &R));
    tt_sim *s;
    ASSERT_OK(tt_sim_new(m, 1, &s));
    double err = fabs(s->e[TT_E_BEND] / (8 * M_PI * 10.0) - 1.0);
    printf("nu=%d N=%d: |E/(8 pi kappa) - 1| = %.3g\n", nu, s->m->nv, err);
    ASSERT(err < prev);
    prev = err;
    tt_sim_free(s);
  }
  return 0;
}

/* Cylinder: the middle half of the body plan's cylinder (N ~ 3000):
** mean c1 r within 2% of 1, mean |c2| r below 0.05. */
int test_geom_cylinder(void) {
  tt_hydra_opts o;
  tt_hydra_defaults(&o);
  o.n = 3000;
  o.length_ratio = 3.0;
  tt_mesh *m;
  ASSERT_OK(tt_build_hydra(&o, &m));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  double lo = o.z_foot + 0.25 * o.length, hi = o.z_cap - 0.25 * o.length;
  double c1s = 0, c2s = 0;
  int n = 0;
  for (int v = 0; v < s->m->nv; v++) {
    const double *x = s->m->x + 3 * v;
    if (s->m->tag[v] != TT_TAG_CYLINDER || x[2] < lo || x[2] > hi) continue;
    double c1, c2, t1[3];
    tt_geom_principal(&s->g, s->m, v, &c1, &c2, t1, NULL, NULL, NULL);
    double r = hypot(x[0], x[1]);
    c1s += c1 * r;
    c2s += fabs(c2) * r;
    /* the first principal direction is azimuthal: no axial component */
    ASSERT(fabs(t1[2]) < 0.2);
    n++;
  }
  ASSERT(n > 50);
  printf("cylinder R=%.4f, %d vertices: <c1 r> = %.5f, <|c2| r> = %.5f\n", o.radius, n, c1s / n,
         c2s / n);
  ASSERT_NEAR(c1s / n, 1.0, 0.02);
  ASSERT(c2s / n < 0.05);
  tt_sim_free(s);
  return 0;
}

/* Flat slab: H and K are zero to 1e-12 wherever the one-ring is planar;
** no NaN anywhere, including the right-angle rims. */
int test_geom_flat(void) {
  tt_mesh *m;
  int ninner;
  ASSERT_OK(fx_slab(4, &m, &ninner));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  int flat = 0;
  for (int v = 0; v < s->m->nv; v++) {
    double c1, c2, t1[3], t2[3], h, k;
    tt_geom_principal(&s->g, s->m, v, &c1, &c2, t1, t2, &h, &k);
    ASSERT(isfinite(c1) && isfinite(c2) && isfinite(h) && isfinite(k));
    for (int i = 0; i < 3; i++) ASSERT(isfinite(t1[i]) && isfinite(t2[i]));
    ASSERT(isfinite(s->eb[v]));
    int nb[TT_DEG_MAX], d = tt_mesh_ring(s->m, v, nb), planar = s->m->x[3 * v + 2] == 1.1;
    for (int i = 0; i < d; i++) planar &= s->m->x[3 * nb[i] + 2] == 1.1;
    if (!planar) continue;
    flat++;
    ASSERT(fabs(h) <= 1e-12 && fabs(k) <= 1e-12);
    ASSERT(fabs(tt_geom_2h(&s->g, s->m, v)) <= 1e-12);
  }
  ASSERT(flat == ninner);
  ASSERT(isfinite(tt_sim_energy(s)));
  tt_sim_free(s);
  return 0;
}

/* 0..n-1 into p, shuffled when asked (r: the test's generator state) */
static void perm(int *p, int n, int shuffle, unsigned long *r) {
  for (int i = 0; i < n; i++) p[i] = i;
  for (int i = n - 1; shuffle && i > 0; i--) {
    *r = *r * 6364136223846793005UL + 1442695040888963407UL;
    int j = (int)((*r >> 33) % (unsigned long)(i + 1)), t = p[i];
    p[i] = p[j];
    p[j] = t;
  }
}

/* One row at a time and four at a time (the AVX2 lanes, where the build
** has them) give the same bits: face, edge and vertex rows of a jittered
** icosphere (degrees 5 and 6, so the vertex lanes pad unequal rings),
** each row computed alone, then in lists of 4, 5, 6, 7 rows in shuffled
** order, so rows land in every lane and in the remainders. */
int test_geom_lanes(void) {
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(8, &m, NULL));
  unsigned long r = 12345;
  for (int i = 0; i < 3 * m->nv; i++) {
    r = r * 6364136223846793005UL + 1442695040888963407UL;
    m->x[i] += 0.1 * ((double)(r >> 11) / 9007199254740992.0 - 0.5);
  }
  tt_geom a, b;
  ASSERT_OK(tt_geom_init(&a, m)); /* the full update: batches of 16 rows */
  ASSERT_OK(tt_geom_init(&b, m));
  /* the three kinds of rows: their counts, widths and arrays in a and b */
  const int count[3] = {m->nf, m->ne, m->nv}, width[3] = {TT_FN, TT_ED, TT_VN};
  double *ra[3] = {a.fn, a.ed, a.vn}, *rb[3] = {b.fn, b.ed, b.vn};
  int *idx = malloc(sizeof(int) * (size_t)m->ne);
  ASSERT(idx);
  for (int pass = 0; pass < 2; pass++)
    for (int kind = 0, k = 0; kind < 3; kind++) {
      int n = count[kind];
      size_t bytes = sizeof(double) * (size_t)width[kind] * (size_t)n;
      memset(rb[kind], 0, bytes);
      perm(idx, n, pass, &r);
      /* pass 0: one at a time; pass 1: lists of 4, 5, 6, 7 in turn */
      for (int at = 0, c; at < n; at += c, k++) {
        c = pass ? 4 + k % 4 : 1;
        c = c < n - at ? c : n - at;
        if (kind == 0) tt_geom_faces(&b, m, idx + at, c);
        else if (kind == 1) (void)tt_geom_edges(&b, m, idx + at, c);
        else tt_geom_vertices(&b, m, idx + at, c);
      }
      ASSERT(memcmp(ra[kind], rb[kind], bytes) == 0);
    }
#if defined(__AVX2__) && defined(__FMA__) && !defined(TT_NO_LANES)
  printf("rows one at a time and over 4 lanes: the same bits (%d faces, %d edges, %d vertices)\n",
         m->nf, m->ne, m->nv);
#else
  printf(
      "no 4-wide lanes in this build: rows one at a time only (%d faces, %d edges, %d vertices)\n",
      m->nf, m->ne, m->nv);
#endif
  free(idx);
  tt_geom_destroy(&a);
  tt_geom_destroy(&b);
  tt_mesh_free(m);
  return 0;
}
