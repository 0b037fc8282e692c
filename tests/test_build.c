/*
** test_build.c: the builders. The icosphere's counts, radius, scale and
** orientation are known exactly; the hydra plan is checked against the
** continuum body it samples (every vertex lies on it, the volume converges
** to it) and against the mesh invariants over the whole range of sizes and
** aspect ratios the builder promises.
*/
#include "test.h"
#include "build.h"
#include "mesh.h"
#include "status.h"

#include <stdlib.h>

#define PI 3.14159265358979323846

static double norm3(const double *p) { return sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); }

/* corners of face f and its (unnormalized) normal (b - a) x (c - a) */
static void face_geom(const tt_mesh *m, int f, const double **a, const double **b, const double **c,
                      double n[3]) {
  int h = m->f_he[f];
  *a = m->x + 3 * tt_he_from(m, h);
  *b = m->x + 3 * m->he_to[h];
  *c = m->x + 3 * m->he_to[m->he_next[h]];
  double u[3], w[3];
  for (int k = 0; k < 3; k++) {
    u[k] = (*b)[k] - (*a)[k];
    w[k] = (*c)[k] - (*a)[k];
  }
  n[0] = u[1] * w[2] - u[2] * w[1];
  n[1] = u[2] * w[0] - u[0] * w[2];
  n[2] = u[0] * w[1] - u[1] * w[0];
}

/* enclosed volume, 1/6 sum over faces of a . (b x c) */
static double volume(const tt_mesh *m) {
  double v = 0;
  for (int f = 0; f < m->nf; f++) {
    const double *a, *b, *c;
    double n[3];
    face_geom(m, f, &a, &b, &c, n);
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6;
}

/* every face normal points away from the interior point o */
static int faces_outward(const tt_mesh *m, const double o[3]) {
  for (int f = 0; f < m->nf; f++) {
    const double *a, *b, *c;
    double n[3], d = 0;
    face_geom(m, f, &a, &b, &c, n);
    for (int k = 0; k < 3; k++) d += n[k] * ((a[k] + b[k] + c[k]) / 3 - o[k]);
    if (!(d > 0)) return 0;
  }
  return 1;
}

/*
** Tolerances: counts exact; |x_v| = radius to 1e-12 relative (projection
** then one scaling, so a few ulps); shortest edge 1.02 to 1e-12; every
** face normal has a positive dot product with its centroid (strict).
*/
int test_build_icosphere_counts(void) {
  static const int nus[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 32, 70};
  char msg[256];
  for (size_t t = 0; t < sizeof nus / sizeof nus[0]; t++) {
    int nu = nus[t];
    tt_mesh *m;
    double radius = 0;
    ASSERT_OK(tt_build_icosphere(nu, &m, &radius));
    int n = 10 * nu * nu + 2;
    ASSERT(m->nv == n && m->ne == 3 * (n - 2) && m->nf == 2 * (n - 2));
    int st = tt_mesh_check(m, 1, msg, sizeof msg);
    if (st) fprintf(stderr, "nu %d: %s\n", nu, msg);
    ASSERT_OK(st);
    int five = 0;
    for (int v = 0; v < m->nv; v++) {
      ASSERT(m->deg[v] == 5 || m->deg[v] == 6);
      five += m->deg[v] == 5;
      ASSERT(m->tag[v] == TT_TAG_NONE);
      ASSERT_REL(norm3(m->x + 3 * v), radius, 1e-12);
    }
    ASSERT(five == 12);
    double lmin = INFINITY;
    for (int e = 0; e < m->ne; e++) {
      const double *p = m->x + 3 * m->he_to[2 * e];
      const double *q = m->x + 3 * m->he_to[2 * e + 1];
      double d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
      lmin = fmin(lmin, norm3(d));
    }
    ASSERT_NEAR(lmin, 1.02, 1e-12);
    const double origin[3] = {0, 0, 0};
    ASSERT(faces_outward(m, origin));
    tt_mesh_free(m);
  }
  tt_mesh dummy, *m = &dummy; /* must come back NULL */
  ASSERT(tt_build_icosphere(0, &m, NULL) == TT_EINVAL && m == NULL);
  m = &dummy;
  ASSERT(tt_build_icosphere(TT_ICO_NU_MAX + 1, &m, NULL) == TT_EINVAL && m == NULL);
  ASSERT_OK(tt_build_icosphere(1, &m, NULL)); /* radius may be NULL */
  tt_mesh_free(m);
  return 0;
}

/* volume of the continuum body: cylinder, hemisphere, flat disc with a
** quarter-circle rim of radius rc (a Pappus-style integral of pi r^2 dz) */
static double hydra_volume(const tt_hydra_opts *o) {
  double R = o->radius, L = o->length, rc = o->corner, a = R - rc;
  return PI * R * R * L + 2 * PI * R * R * R / 3 +
         PI * (a * a * rc + PI * a * rc * rc / 2 + 2 * rc * rc * rc / 3);
}

/*
** Build one plan and check everything that does not depend on n. Shared
** by the plan test and the sweep. Tolerances: positions are placed on the
** continuum body, so cylinder radii equal R to 1e-9 absolute and cap
** vertices lie on the hemisphere to 1e-9 relative; cylinder z lies in
** [z_foot, z_cap] and foot vertices in z in [0, z_foot], r <= R, all to
** 1e-9 (a rim ring can fall within rounding of the cylinder's start).
** The inscribed polyhedron's volume is below the convex body's and within
** vtol of it (measured, for length ratios up to 4: under 4% at n = 200,
** under 0.1% at n = 30000; 6.1% at n = 200 with ratio 10, R = 1.9).
*/
static int hydra_check(int n, double ratio, double vtol, tt_hydra_opts *o, tt_mesh **out) {
  char msg[256];
  tt_hydra_defaults(o);
  o->n = n;
  o->length_ratio = ratio;
  tt_mesh *m;
  ASSERT_OK(tt_build_hydra(o, &m));
  *out = m;
  int st = tt_mesh_check(m, 1, msg, sizeof msg);
  if (st) fprintf(stderr, "n %d, ratio %g: %s\n", n, ratio, msg);
  ASSERT_OK(st);
  double R = o->radius, eps = 1e-9;
  ASSERT_REL(o->length, ratio * R, 1e-12);
  ASSERT_NEAR(o->z_cap - o->z_foot, o->length, 1e-9);
  ASSERT(o->corner > 0 && o->corner <= 0.5 * R);
  ASSERT(o->apex >= 0 && o->apex < m->nv);
  int count[TT_NTAG] = {0};
  for (int v = 0; v < m->nv; v++) {
    const double *p = m->x + 3 * v;
    double r = sqrt(p[0] * p[0] + p[1] * p[1]);
    int t = m->tag[v];
    ASSERT(t > TT_TAG_NONE && t < TT_NTAG);
    count[t]++;
    if (t == TT_TAG_APEX) {
      ASSERT(v == o->apex);
    } else {
      ASSERT(p[2] < m->x[3 * o->apex + 2]); /* the apex is the unique top */
    }
    if (t == TT_TAG_CYLINDER) {
      ASSERT_NEAR(r, R, eps);
      ASSERT(p[2] >= o->z_foot - eps && p[2] <= o->z_cap + eps);
    } else if (t == TT_TAG_CAP || t == TT_TAG_APEX) {
      double d[3] = {p[0], p[1], p[2] - o->z_cap};
      ASSERT_REL(norm3(d), R, eps);
      ASSERT(p[2] > o->z_cap);
    } else {
      ASSERT(t == TT_TAG_FOOT);
      ASSERT(p[2] >= -eps && p[2] <= o->z_foot + eps && r <= R + eps);
    }
  }
  for (int t = TT_TAG_APEX; t < TT_NTAG; t++) ASSERT(count[t] > 0);
  ASSERT(count[TT_TAG_APEX] == 1);
  const double *ap = m->x + 3 * o->apex;
  ASSERT_NEAR(ap[0], 0, eps);
  ASSERT_NEAR(ap[1], 0, eps);
  ASSERT_NEAR(ap[2], o->z_cap + R, eps);
  const double mid[3] = {0, 0, 0.5 * (o->z_foot + o->z_cap)};
  ASSERT(faces_outward(m, mid));
  double v = volume(m), v0 = hydra_volume(o);
  ASSERT(v > 0 && v < v0);
  ASSERT_REL(v, v0, vtol);
  return 0;
}

/* fraction of vertices of degree 5, 6 or 7 */
static double regular_fraction(const tt_mesh *m) {
  int k = 0;
  for (int v = 0; v < m->nv; v++) k += m->deg[v] >= 5 && m->deg[v] <= 7;
  return (double)k / m->nv;
}

/*
** Tolerances beyond hydra_check: vertex count within 5% of n (measured:
** under 3.5% over n in [200, 50000] and ratios in [0.25, 10]; the brief
** allows 15%); at least 90% of the vertices of degree 5..7 for n >= 2000
** (measured: all of them).
*/
int test_build_hydra_plan(void) {
  static const int ns[] = {300, 2000, 3000, 8000, 30000};
  static const double ratios[] = {0.5, 1.5, 4};
  for (size_t i = 0; i < sizeof ns / sizeof ns[0]; i++)
    for (size_t j = 0; j < sizeof ratios / sizeof ratios[0]; j++) {
      tt_hydra_opts o;
      tt_mesh *m = NULL;
      int r = hydra_check(ns[i], ratios[j], 0.05, &o, &m);
      if (r) {
        fprintf(stderr, "n %d, ratio %g\n", ns[i], ratios[j]);
        tt_mesh_free(m);
        return r;
      }
      ASSERT_REL(m->nv, ns[i], 0.05);
      if (ns[i] >= 2000) ASSERT(regular_fraction(m) >= 0.9);
      tt_mesh_free(m);
    }
  tt_hydra_opts o;
  tt_hydra_defaults(&o);
  ASSERT(o.n == 3000 && o.length_ratio == 1.5);
  return 0;
}

/*
** The whole promised range: n from 200 to 50000 in steps of about 1.5x,
** length ratios from the smallest to the largest accepted. Same
** tolerances as the plan test, except the volume: 5% up to ratio 4, 8%
** beyond (thin bodies, R < 2 at n = 200, lose more to inscription).
*/
int test_build_hydra_sweep(void) {
  static const int ns[] = {200,  301,  450,   677,   1013,  1519,  2278, 3417,
                           5126, 7689, 11533, 17300, 25949, 38924, 50000};
  static const double ratios[] = {TT_HYDRA_RATIO_MIN, 0.5, 1, 2, 4, TT_HYDRA_RATIO_MAX};
  for (size_t j = 0; j < sizeof ratios / sizeof ratios[0]; j++)
    for (size_t i = 0; i < sizeof ns / sizeof ns[0]; i++) {
      tt_hydra_opts o;
      tt_mesh *m = NULL;
      int r = hydra_check(ns[i], ratios[j], ratios[j] <= 4 ? 0.05 : 0.08, &o, &m);
      if (r) {
        fprintf(stderr, "n %d, ratio %g\n", ns[i], ratios[j]);
        tt_mesh_free(m);
        return r;
      }
      ASSERT_REL(m->nv, ns[i], 0.05);
      if (ns[i] >= 2000) ASSERT(regular_fraction(m) >= 0.9);
      tt_mesh_free(m);
    }
  return 0;
}

/* out-of-domain options fail with TT_EINVAL, leave *out NULL and the
** outputs in the options untouched */
int test_build_hydra_rejects(void) {
  static const struct {
    int n;
    double ratio;
  } bad[] = {
      {199, 1.5}, {TT_HYDRA_N_MAX + 1, 1.5}, {-5, 1.5}, {3000, 0.2}, {3000, 10.5}, {3000, NAN},
      {3000, -1}};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    tt_hydra_opts o;
    tt_hydra_defaults(&o);
    o.n = bad[i].n;
    o.length_ratio = bad[i].ratio;
    o.radius = -7;
    tt_mesh dummy, *m = &dummy;
    ASSERT(tt_build_hydra(&o, &m) == TT_EINVAL);
    ASSERT(m == NULL && o.radius == -7 && o.apex == -1);
  }
  tt_mesh dummy, *m = &dummy;
  ASSERT(tt_build_hydra(NULL, &m) == TT_EINVAL && m == NULL);
  tt_hydra_opts o;
  tt_hydra_defaults(&o);
  ASSERT(tt_build_hydra(&o, NULL) == TT_EINVAL);
  /* the limits themselves are accepted */
  o.n = TT_HYDRA_N_MIN;
  o.length_ratio = TT_HYDRA_RATIO_MAX;
  ASSERT_OK(tt_build_hydra(&o, &m));
  tt_mesh_free(m);
  return 0;
}
