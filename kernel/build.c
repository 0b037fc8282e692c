/*
** build.c: the mesh builders. The geodesic class-I icosphere cuts every
** icosahedron face into nu^2 triangles on a barycentric lattice; corner and
** edge vertices shared by several faces are numbered once, by index
** arithmetic (never by matching coordinates), then everything is projected
** onto the unit sphere and scaled so the shortest tether is 1.02. The hydra
** body plan is a surface of revolution: its profile runs from the foot pole
** across a flat disc, a rounded rim, the cylinder and the hemispherical cap
** to the apex; rings of vertices sit at equal arc-length steps along it, each
** with as many vertices as its circumference allows, and neighbouring rings
** are stitched by a zipper. The radius is found by bisection on the exact
** vertex count. Nothing here prints or keeps state between calls.
*/
#include "build.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BUILD_PI 3.14159265358979323846
#define BUILD_PHI 1.61803398874989484820  /* golden ratio */

/* ---------------------------------------------------------------- */
/* icosphere                                                         */

#define ICO_EDGE 1.02  /* shortest tether after scaling */

static const double ico_x[12][3] = {
  {-1, BUILD_PHI, 0}, {1, BUILD_PHI, 0}, {-1, -BUILD_PHI, 0},
  {1, -BUILD_PHI, 0}, {0, -1, BUILD_PHI}, {0, 1, BUILD_PHI},
  {0, -1, -BUILD_PHI}, {0, 1, -BUILD_PHI}, {BUILD_PHI, 0, -1},
  {BUILD_PHI, 0, 1}, {-BUILD_PHI, 0, -1}, {-BUILD_PHI, 0, 1}};

/* counter-clockwise seen from outside */
static const int ico_f[20][3] = {
  {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
  {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
  {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
  {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};

/* x = normalize(wa A + wb B + wc C) over icosahedron corners a, b, c */
static void ico_point(double *x, int a, double wa, int b, double wb,
                      int c, double wc) {
  double p[3], l2 = 0;
  for (int k = 0; k < 3; k++) {
    p[k] = wa * ico_x[a][k] + wb * ico_x[b][k] + wc * ico_x[c][k];
    l2 += p[k] * p[k];
  }
  double l = sqrt(l2);
  for (int k = 0; k < 3; k++) x[k] = p[k] / l;
}

/*
** Index of lattice point (i, j) of face t: barycentric weights nu-i-j,
** i, j on its corners c[0], c[1], c[2]. Corners are 0..11, then nu-1
** points per icosahedron edge (counted from the lower corner index),
** then (nu-1)(nu-2)/2 interior points per face from base.
*/
static int ico_vid(const int *c, int etab[12][12], int nu, int base,
                   int i, int j) {
  int w[3] = {nu - i - j, i, j}, nz[3], n = 0;
  for (int k = 0; k < 3; k++)
    if (w[k] > 0) nz[n++] = k;
  if (n == 1) return c[nz[0]];
  if (n == 2) {
    int p = c[nz[0]], q = c[nz[1]];
    int t = p > q ? w[nz[0]] : w[nz[1]];  /* weight on the higher corner */
    return 12 + etab[p][q] * (nu - 1) + t - 1;
  }
  return base + (i - 1) * (nu - 1) - (i - 1) * i / 2 + j - 1;
}

int tt_build_icosphere(int nu, tt_mesh **out, double *radius) {
  if (!out) return TT_EINVAL;
  *out = NULL;
  if (nu < 1 || nu > TT_ICO_NU_MAX) return TT_EINVAL;
  int nv = 10 * nu * nu + 2, nf = 20 * nu * nu;
  double *x = malloc(sizeof(double) * 3 * (size_t)nv);
  int *f = malloc(sizeof(int) * 3 * (size_t)nf);
  if (!x || !f) { free(x); free(f); return TT_ENOMEM; }
  /* number the 30 edges; ends[e] = {lower, higher} corner */
  int etab[12][12], ends[30][2], ne = 0;
  memset(etab, -1, sizeof etab);
  for (int t = 0; t < 20; t++)
    for (int k = 0; k < 3; k++) {
      int p = ico_f[t][k], q = ico_f[t][(k + 1) % 3];
      if (etab[p][q] >= 0) continue;
      etab[p][q] = etab[q][p] = ne;
      ends[ne][0] = p < q ? p : q;
      ends[ne][1] = p < q ? q : p;
      ne++;
    }
  for (int v = 0; v < 12; v++) ico_point(x + 3 * v, v, 1, v, 0, v, 0);
  for (int e = 0; e < 30; e++)
    for (int t = 1; t < nu; t++)
      ico_point(x + 3 * (12 + e * (nu - 1) + t - 1), ends[e][0], nu - t,
                ends[e][1], t, ends[e][1], 0);
  int per_face = (nu - 1) * (nu - 2) / 2, nfo = 0;
  for (int t = 0; t < 20; t++) {
    const int *c = ico_f[t];
    int base = 12 + 30 * (nu - 1) + t * per_face;
    for (int i = 1; i < nu; i++)
      for (int j = 1; i + j < nu; j++)
        ico_point(x + 3 * ico_vid(c, etab, nu, base, i, j),
                  c[0], nu - i - j, c[1], i, c[2], j);
    for (int i = 0; i < nu; i++)
      for (int j = 0; i + j < nu; j++) {
        int p00 = ico_vid(c, etab, nu, base, i, j);
        int p10 = ico_vid(c, etab, nu, base, i + 1, j);
        int p01 = ico_vid(c, etab, nu, base, i, j + 1);
        int *g = f + 3 * nfo++;
        g[0] = p00; g[1] = p10; g[2] = p01;
        if (i + j + 2 <= nu) {
          g = f + 3 * nfo++;
          g[0] = p10; g[1] = ico_vid(c, etab, nu, base, i + 1, j + 1);
          g[2] = p01;
        }
      }
  }
  /* scale so the shortest edge is ICO_EDGE */
  double lmin2 = INFINITY;
  for (int i = 0; i < 3 * nf; i++) {
    const double *p = x + 3 * f[i];
    const double *q = x + 3 * f[i % 3 == 2 ? i - 2 : i + 1];
    double d2 = 0;
    for (int k = 0; k < 3; k++) d2 += (p[k] - q[k]) * (p[k] - q[k]);
    if (d2 < lmin2) lmin2 = d2;
  }
  double s = ICO_EDGE / sqrt(lmin2);
  for (int i = 0; i < 3 * nv; i++) x[i] *= s;
  int st = tt_mesh_new(nv, x, nf, f, out);
  free(x);
  free(f);
  if (st == TT_OK && radius) *radius = s;
  return st;
}

/* ---------------------------------------------------------------- */
/* hydra body plan                                                   */

#define HY_CHORD 1.15          /* target in-ring chord */
#define HY_CHORD_MIN 1.02      /* least in-ring chord */
#define HY_CHORD_MAX 1.25      /* most in-ring chord, where avoidable */
#define HY_STEP_MIN 1.05       /* least arc-length step between rings */
#define HY_GAP_MIN 1.03        /* least 3D distance between adjacent rings */
#define HY_CORNER_FRAC 0.2     /* rim radius over R ... */
#define HY_CORNER_MIN 2.0      /* ... but at least this, and at most R/2 */
#define HY_R_MIN 1.5           /* least radius the search tries */

/*
** The profile, by arc length s from the foot pole: flat disc to s1, rim
** (quarter circle of radius rc) to s2, cylinder to s3, cap to s4 (apex).
** Rings k = 0..K sit at s = k h; rings 0 and K are the two poles.
*/
typedef struct {
  double R, L, rc;
  double s1, s2, s3, s4;
  double h;
  int K;
} hy_profile;

static void hy_profile_init(hy_profile *p, double R, double ratio) {
  p->R = R;
  p->L = ratio * R;
  p->rc = fmin(fmax(HY_CORNER_MIN, HY_CORNER_FRAC * R), 0.5 * R);
  p->s1 = R - p->rc;
  p->s2 = p->s1 + 0.5 * BUILD_PI * p->rc;
  p->s3 = p->s2 + p->L;
  p->s4 = p->s3 + 0.5 * BUILD_PI * R;
  /* the step that keeps adjacent rings HY_GAP_MIN apart on the rim */
  double hmin = HY_STEP_MIN;
  if (2 * p->rc > HY_GAP_MIN)
    hmin = fmax(hmin, 2 * p->rc * asin(HY_GAP_MIN / (2 * p->rc)));
  p->K = (int)floor(p->s4 / hmin);
  if (p->K < 2) p->K = 2;
  p->h = p->s4 / p->K;
}

/* radius r and height z of the profile at arc length s; returns the tag */
static int hy_point(const hy_profile *p, double s, double *r, double *z) {
  if (s <= p->s1) {
    *r = s;
    *z = 0;
    return TT_TAG_FOOT;
  }
  if (s < p->s2) {
    double psi = (s - p->s1) / p->rc;
    *r = p->s1 + p->rc * sin(psi);
    *z = p->rc * (1 - cos(psi));
    return TT_TAG_FOOT;
  }
  if (s <= p->s3) {
    *r = p->R;
    *z = fmin(p->rc + (s - p->s2), p->rc + p->L);
    return TT_TAG_CYLINDER;
  }
  double th = (s - p->s3) / p->R;
  *r = p->R * cos(th);
  *z = p->rc + p->L + p->R * sin(th);
  return TT_TAG_CAP;
}

/* chord between neighbours of a ring of m vertices on radius r */
static double hy_chord(double r, int m) {
  return 2 * r * sin(BUILD_PI / m);
}

/* vertices on a ring of radius r: near HY_CHORD apart, within
** [HY_CHORD_MIN, HY_CHORD_MAX] where the circumference allows */
static int hy_ring_size(double r) {
  int m = (int)lround(2 * BUILD_PI * r / HY_CHORD);
  if (m < 3) m = 3;
  while (m > 3 && hy_chord(r, m) < HY_CHORD_MIN) m--;
  while (hy_chord(r, m) > HY_CHORD_MAX && hy_chord(r, m + 1) >= HY_CHORD_MIN)
    m++;
  return m;
}

/* vertex count of the plan with radius R */
static long hy_count(double R, double ratio) {
  hy_profile p;
  hy_profile_init(&p, R, ratio);
  long n = 2;
  for (int k = 1; k < p.K; k++) {
    double r, z;
    hy_point(&p, k * p.h, &r, &z);
    n += hy_ring_size(r);
  }
  return n;
}

/* the radius whose vertex count is nearest n (bisection on the count) */
static double hy_radius(int n, double ratio) {
  /* first guess, area over vertex area (a chord times a ring step):
  ** cap 2 pi R^2, cylinder 2 pi R L, foot ~ pi R^2 */
  double R0 = sqrt(n * HY_CHORD * HY_STEP_MIN / (BUILD_PI * (3 + 2 * ratio)));
  double lo = fmax(R0, HY_R_MIN), hi = lo;
  while (lo > HY_R_MIN && hy_count(lo, ratio) >= n)
    lo = fmax(0.8 * lo, HY_R_MIN);
  while (hy_count(hi, ratio) < n) hi *= 1.25;
  if (hy_count(lo, ratio) >= n) return lo;
  for (int it = 0; it < 60; it++) {
    double mid = 0.5 * (lo + hi);
    if (hy_count(mid, ratio) >= n) hi = mid; else lo = mid;
  }
  return n - hy_count(lo, ratio) < hy_count(hi, ratio) - n ? lo : hi;
}

static double hy_dist2(const double *x, int a, int b) {
  double d2 = 0;
  for (int k = 0; k < 3; k++)
    d2 += (x[3 * a + k] - x[3 * b + k]) * (x[3 * a + k] - x[3 * b + k]);
  return d2;
}

/*
** Stitch ring A (na vertices from index a0, counter-clockwise seen from
** +z) to the next ring B along the profile (nb vertices from b0) by a
** zipper: start at A's first vertex and its nearest B vertex, then walk
** both rings counter-clockwise, each step advancing the ring whose advance
** makes the shorter new edge. Faces (a_i, a_i+1, b_j) and (a_i, b_j+1,
** b_j) are counter-clockwise seen from outside; a ring of one vertex (a
** pole) advances last and makes no face. Returns the faces written to f.
*/
static int hy_zip(int *f, const double *x, int a0, int na, int b0, int nb) {
  int jb = 0;
  for (int j = 1; j < nb; j++)
    if (hy_dist2(x, a0, b0 + j) < hy_dist2(x, a0, b0 + jb)) jb = j;
  int i = 0, j = 0, nfo = 0;
  while (i < na || j < nb) {
    int ai = a0 + i % na, bj = b0 + (jb + j) % nb;
    int an = a0 + (i + 1) % na, bn = b0 + (jb + j + 1) % nb;
    int adv_a;
    if (i == na || na == 1) adv_a = j == nb;
    else if (j == nb || nb == 1) adv_a = 1;
    else adv_a = hy_dist2(x, an, bj) <= hy_dist2(x, ai, bn);
    int *g = f + 3 * nfo;
    if (adv_a) {
      if (na > 1) { g[0] = ai; g[1] = an; g[2] = bj; nfo++; }
      i++;
    } else {
      if (nb > 1) { g[0] = ai; g[1] = bn; g[2] = bj; nfo++; }
      j++;
    }
  }
  return nfo;
}

void tt_hydra_defaults(tt_hydra_opts *o) {
  memset(o, 0, sizeof *o);
  o->n = 3000;
  o->length_ratio = 1.5;
  o->apex = -1;
}

int tt_build_hydra(tt_hydra_opts *o, tt_mesh **out) {
  if (!out) return TT_EINVAL;
  *out = NULL;
  if (!o || o->n < TT_HYDRA_N_MIN || o->n > TT_HYDRA_N_MAX ||
      !(o->length_ratio >= TT_HYDRA_RATIO_MIN &&
        o->length_ratio <= TT_HYDRA_RATIO_MAX))
    return TT_EINVAL;
  hy_profile p;
  hy_profile_init(&p, hy_radius(o->n, o->length_ratio), o->length_ratio);
  int K = p.K;
  int *size = malloc(sizeof(int) * (size_t)(K + 1));
  int *first = malloc(sizeof(int) * (size_t)(K + 1));
  double *phase = malloc(sizeof(double) * (size_t)(K + 1));
  if (!size || !first || !phase) {
    free(size); free(first); free(phase);
    return TT_ENOMEM;
  }
  /* ring sizes and phases, each ring half a step of the ring below on
  ** (so equal rings on the cylinder form a triangular lattice) */
  int nv = 0;
  for (int k = 0; k <= K; k++) {
    double r = 0, z;
    if (k > 0 && k < K) hy_point(&p, k * p.h, &r, &z);
    size[k] = k > 0 && k < K ? hy_ring_size(r) : 1;
    first[k] = nv;
    nv += size[k];
    phase[k] = k < 2 ? 0 : fmod(phase[k - 1] + BUILD_PI / size[k - 1],
                                2 * BUILD_PI);
  }
  int nf = nv > 4 ? 2 * (nv - 2) : 4;  /* nv > 4 always: K >= 2, rings >= 3 */
  double *x = malloc(sizeof(double) * 3 * (size_t)nv);
  unsigned char *tag = malloc((size_t)nv);
  int *f = malloc(sizeof(int) * 3 * (size_t)nf);
  int st = TT_ENOMEM;
  if (x && tag && f) {
    for (int k = 0; k <= K; k++) {
      double r, z;
      int t = hy_point(&p, k == K ? p.s4 : k * p.h, &r, &z);
      if (k == 0) r = 0;
      if (k == K) { r = 0; t = TT_TAG_APEX; }
      for (int i = 0; i < size[k]; i++) {
        double a = phase[k] + 2 * BUILD_PI * i / size[k];
        double *v = x + 3 * (first[k] + i);
        v[0] = r * cos(a);
        v[1] = r * sin(a);
        v[2] = z;
        tag[first[k] + i] = (unsigned char)t;
      }
    }
    int nfo = 0;
    for (int k = 0; k < K; k++)
      nfo += hy_zip(f + 3 * nfo, x, first[k], size[k], first[k + 1],
                    size[k + 1]);
    st = nfo == nf ? tt_mesh_new(nv, x, nf, f, out) : TT_ETOPO;
  }
  if (st == TT_OK) {
    memcpy((*out)->tag, tag, (size_t)nv);
    o->radius = p.R;
    o->length = p.L;
    o->corner = p.rc;
    o->z_foot = p.rc;
    o->z_cap = p.rc + p.L;
    o->apex = nv - 1;
  }
  free(size); free(first); free(phase);
  free(x); free(tag); free(f);
  return st;
}
