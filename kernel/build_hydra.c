/*
** build_hydra.c: the hydra body plan, a surface of revolution: its profile
** runs from the foot pole across a flat disc, a rounded rim, the cylinder
** and the hemispherical cap to the apex; rings of vertices sit at equal
** arc-length steps along it, each with as many vertices as its
** circumference allows, and neighbouring rings are stitched by a zipper
** (both ring tools are shared with other builders: build.h). The radius is
** found by bisection on the exact vertex count. Nothing here prints or
** keeps state between calls.
*/
#include "build.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BUILD_PI 3.14159265358979323846

#define HY_CORNER_FRAC 0.2 /* rim radius over R ... */
#define HY_CORNER_MIN 2.0  /* ... but at least this, and at most R/2 */
#define HY_R_MIN 1.5       /* least radius the search tries */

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
  /* the step that keeps adjacent rings TT_RING_GAP_MIN apart on the rim */
  double hmin = TT_RING_STEP_MIN;
  if (2 * p->rc > TT_RING_GAP_MIN)
    hmin = fmax(hmin, 2 * p->rc * asin(TT_RING_GAP_MIN / (2 * p->rc)));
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
static double hy_chord(double r, int m) { return 2 * r * sin(BUILD_PI / m); }

/* vertices on a ring of radius r: near TT_RING_CHORD apart, within
** [TT_RING_CHORD_MIN, TT_RING_CHORD_MAX] where the circumference allows */
int tt_ring_size(double r) {
  int m = (int)lround(2 * BUILD_PI * r / TT_RING_CHORD);
  if (m < 3) m = 3;
  while (m > 3 && hy_chord(r, m) < TT_RING_CHORD_MIN) m--;
  while (hy_chord(r, m) > TT_RING_CHORD_MAX && hy_chord(r, m + 1) >= TT_RING_CHORD_MIN) m++;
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
    n += tt_ring_size(r);
  }
  return n;
}

/* the radius whose vertex count is nearest n (bisection on the count) */
static double hy_radius(int n, double ratio) {
  /* first guess, area over vertex area (a chord times a ring step):
  ** cap 2 pi R^2, cylinder 2 pi R L, foot ~ pi R^2 */
  double R0 = sqrt(n * TT_RING_CHORD * TT_RING_STEP_MIN / (BUILD_PI * (3 + 2 * ratio)));
  double lo = fmax(R0, HY_R_MIN), hi = lo;
  while (lo > HY_R_MIN && hy_count(lo, ratio) >= n) lo = fmax(0.8 * lo, HY_R_MIN);
  while (hy_count(hi, ratio) < n) hi *= 1.25;
  if (hy_count(lo, ratio) >= n) return lo;
  for (int it = 0; it < 60; it++) {
    double mid = 0.5 * (lo + hi);
    if (hy_count(mid, ratio) >= n) hi = mid;
    else lo = mid;
  }
  return n - hy_count(lo, ratio) < hy_count(hi, ratio) - n ? lo : hi;
}

static double hy_dist2(const double *x, int a, int b) {
  double d2 = 0;
  for (int k = 0; k < 3; k++) d2 += (x[3 * a + k] - x[3 * b + k]) * (x[3 * a + k] - x[3 * b + k]);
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
int tt_ring_zip(int *f, const double *x, int a0, int na, int b0, int nb) {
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
      if (na > 1) {
        g[0] = ai;
        g[1] = an;
        g[2] = bj;
        nfo++;
      }
      i++;
    } else {
      if (nb > 1) {
        g[0] = ai;
        g[1] = bn;
        g[2] = bj;
        nfo++;
      }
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
      !(o->length_ratio >= TT_HYDRA_RATIO_MIN && o->length_ratio <= TT_HYDRA_RATIO_MAX))
    return TT_EINVAL;
  hy_profile p;
  hy_profile_init(&p, hy_radius(o->n, o->length_ratio), o->length_ratio);
  int K = p.K;
  int *size = malloc(sizeof(int) * (size_t)(K + 1));
  int *first = malloc(sizeof(int) * (size_t)(K + 1));
  double *phase = malloc(sizeof(double) * (size_t)(K + 1));
  if (!size || !first || !phase) {
    free(size);
    free(first);
    free(phase);
    return TT_ENOMEM;
  }
  /* ring sizes and phases, each ring half a step of the ring below on
  ** (so equal rings on the cylinder form a triangular lattice) */
  int nv = 0;
  for (int k = 0; k <= K; k++) {
    double r = 0, z;
    if (k > 0 && k < K) hy_point(&p, k * p.h, &r, &z);
    size[k] = k > 0 && k < K ? tt_ring_size(r) : 1;
    first[k] = nv;
    nv += size[k];
    phase[k] = k < 2 ? 0 : fmod(phase[k - 1] + BUILD_PI / size[k - 1], 2 * BUILD_PI);
  }
  int nf = nv > 4 ? 2 * (nv - 2) : 4; /* nv > 4 always: K >= 2, rings >= 3 */
  double *x = malloc(sizeof(double) * 3 * (size_t)nv);
  unsigned char *tag = malloc((size_t)nv);
  int *f = malloc(sizeof(int) * 3 * (size_t)nf);
  int st = TT_ENOMEM;
  if (x && tag && f) {
    for (int k = 0; k <= K; k++) {
      double r, z;
      int t = hy_point(&p, k == K ? p.s4 : k * p.h, &r, &z);
      if (k == 0) r = 0;
      if (k == K) {
        r = 0;
        t = TT_TAG_APEX;
      }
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
      nfo += tt_ring_zip(f + 3 * nfo, x, first[k], size[k], first[k + 1], size[k + 1]);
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
  free(size);
  free(first);
  free(phase);
  free(x);
  free(tag);
  free(f);
  return st;
}
