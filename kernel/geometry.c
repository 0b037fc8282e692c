/*
** geometry.c: face, edge and vertex caches and the vertex shape operator
** S_v = (1/A_v) sum_e (N_v.N_e) h_e (P_v b_e)(P_v b_e)^T of docs/model.md
** section 2. Edge curvature uses |N_f1 - N_f2|, never acos, so flat
** hinges give exactly zero.
*/
#include "geometry.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

/* n rows of w doubles on cache-line boundaries: an edge row is one line,
** a face or vertex row half of one, never two (plain malloc puts a row
** across two lines) */
static double *rows(size_t n, size_t w) {
  size_t bytes = (sizeof(double) * w * n + 63) / 64 * 64;
  return aligned_alloc(64, bytes ? bytes : 64);
}

int tt_geom_init(tt_geom *g, const tt_mesh *m) {
  g->fn = rows((size_t)m->nf, TT_FN);
  g->ed = rows((size_t)m->ne, TT_ED);
  g->vn = rows((size_t)m->nv, TT_VN);
  if (!g->fn || !g->ed || !g->vn) {
    tt_geom_destroy(g);
    return TT_ENOMEM;
  }
  tt_geom_update(g, m);
  return TT_OK;
}

void tt_geom_destroy(tt_geom *g) {
  free(g->fn);
  free(g->ed);
  free(g->vn);
  g->fn = g->ed = g->vn = NULL;
}

/* ---------------------------------------------------------------- */
/* rows                                                              */

#define B TT_BATCH

/* the row of face f */
TT_HOT void face1(tt_geom *g, const tt_mesh *m, int f) {
  int h = m->f_he[f];
  const double *a = m->x + 3 * TT_IX(m->he_to[h ^ 1]);
  const double *b = m->x + 3 * TT_IX(m->he_to[h]);
  const double *c = m->x + 3 * TT_IX(m->he_to[m->he_next[h]]);
  double u0 = b[0] - a[0], u1 = b[1] - a[1], u2 = b[2] - a[2];
  double w0 = c[0] - a[0], w1 = c[1] - a[1], w2 = c[2] - a[2];
  double n0 = u1 * w2 - u2 * w1, n1 = u2 * w0 - u0 * w2, n2 = u0 * w1 - u1 * w0;
  double l = sqrt(TT_DOT3(n0, n1, n2, n0, n1, n2));
  double il = 1.0 / l; /* l > 0: tethers and bead size forbid flat faces */
  double *r = g->fn + TT_FN * TT_IX(f);
  r[0] = n0 * il;
  r[1] = n1 * il;
  r[2] = n2 * il;
  r[3] = 0.5 * l;
}

/* the row of edge e; returns N_f1.N_f2 */
TT_HOT double edge1(tt_geom *g, const tt_mesh *m, int e) {
  size_t h = 2 * TT_IX(e); /* the pair h, h + 1 side by side */
  const int *to = m->he_to + h, *fc = m->he_face + h;
  const double *xa = m->x + 3 * TT_IX(to[1]), *xb = m->x + 3 * TT_IX(to[0]);
  const double *n1 = g->fn + TT_FN * TT_IX(fc[0]), *n2 = g->fn + TT_FN * TT_IX(fc[1]);
  double c = TT_DOT3(n1[0], n1[1], n1[2], n2[0], n2[1], n2[2]);
  double s0 = n1[0] + n2[0], s1 = n1[1] + n2[1], s2 = n1[2] + n2[2];
  double d0 = n1[0] - n2[0], d1 = n1[1] - n2[1], d2 = n1[2] - n2[2];
  double r0 = xb[0] - xa[0], r1 = xb[1] - xa[1], r2 = xb[2] - xa[2];
  double rr = TT_DOT3(r0, r1, r2, r0, r1, r2);
  double dd = TT_DOT3(d0, d1, d2, d0, d1, d2);
  /* B = R x S; D.B = -2 (N1 x N2).R: negative on a convex hinge */
  double b0 = r1 * s2 - r2 * s1, b1 = r2 * s0 - r0 * s2, b2 = r0 * s1 - r1 * s0;
  double side = -TT_DOT3(d0, d1, d2, b0, b1, b2);
  double gi = 1.0 / sqrt(rr * (2.0 + 2.0 * c));
  double sg = side < 0 ? -1.0 : 1.0;
  double hh = sg * (0.5 * rr * sqrt(dd) * gi);
  double *q = g->ed + TT_ED * TT_IX(e);
  q[0] = s0 * hh;
  q[1] = b0 * gi;
  q[2] = s1 * hh;
  q[3] = b1 * gi;
  q[4] = s2 * hh;
  q[5] = b2 * gi;
  q[6] = sg;
  q[7] = c;
  return c;
}

#if defined(__AVX2__) && defined(__FMA__) && !defined(TT_NO_LANES)
/*
** Four rows at once (face4, edge4, vertex4): lane l is row l of the list,
** every operation the one of face1, edge1, vertex1 in the same order (the
** same fused multiply-adds, no others; the kernel is built without
** contraction), so each row has the same bits either way (test
** geom_lanes). Inputs are read 4 doubles at a time (a position as three
** and a zero, by a masked load) and turned into lanes by in-lane unpacks
** and a cross-lane permute; results go back the same way.
** A remainder of 1-3 rows goes one at a time (padding it to 4 lanes costs
** more than it saves); -DTT_NO_LANES builds the one-at-a-time code alone,
** for comparison (docs/performance.md).
*/
#define LANES 4

/* components 0..3 of the 4-double rows at p0..p3, read by load, as lanes */
#define LANES4L(load, p0, p1, p2, p3, c0, c1, c2, c3)                               \
  do {                                                                              \
    __m256d r0_ = load(p0), r1_ = load(p1), r2_ = load(p2), r3_ = load(p3);         \
    __m256d t0_ = _mm256_unpacklo_pd(r0_, r1_), t1_ = _mm256_unpackhi_pd(r0_, r1_); \
    __m256d t2_ = _mm256_unpacklo_pd(r2_, r3_), t3_ = _mm256_unpackhi_pd(r2_, r3_); \
    c0 = _mm256_permute2f128_pd(t0_, t2_, 0x20);                                    \
    c1 = _mm256_permute2f128_pd(t1_, t3_, 0x20);                                    \
    c2 = _mm256_permute2f128_pd(t0_, t2_, 0x31);                                    \
    c3 = _mm256_permute2f128_pd(t1_, t3_, 0x31);                                    \
  } while (0)
#define LANES4(p0, p1, p2, p3, c0, c1, c2, c3) \
  LANES4L(_mm256_loadu_pd, p0, p1, p2, p3, c0, c1, c2, c3)

/* components 0, 1, 2 alone (the compiler drops the fourth's permute) */
#define LANES3L(load, p0, p1, p2, p3, c0, c1, c2)   \
  do {                                              \
    __m256d c3_;                                    \
    LANES4L(load, p0, p1, p2, p3, c0, c1, c2, c3_); \
    (void)c3_;                                      \
  } while (0)
#define LANES3(p0, p1, p2, p3, c0, c1, c2) LANES3L(_mm256_loadu_pd, p0, p1, p2, p3, c0, c1, c2)

/* the first three doubles at p, the fourth lane zero: a position, with
** no read of the next one (the other half of a split sweep may be
** writing it) */
static inline __m256d load3(const double *p) {
  return _mm256_maskload_pd(p, _mm256_set_epi64x(0, -1, -1, -1));
}

/* the positions at p0..p3 as lanes */
#define POS3(p0, p1, p2, p3, c0, c1, c2) LANES3L(load3, p0, p1, p2, p3, c0, c1, c2)

/* rows q0..q3 get lane l of (a, b, c, d) at offset o */
#define ROWS4(q0, q1, q2, q3, o, a, b, c, d)                                \
  do {                                                                      \
    __m256d t0_ = _mm256_unpacklo_pd(a, b), t1_ = _mm256_unpackhi_pd(a, b); \
    __m256d t2_ = _mm256_unpacklo_pd(c, d), t3_ = _mm256_unpackhi_pd(c, d); \
    _mm256_store_pd((q0) + (o), _mm256_permute2f128_pd(t0_, t2_, 0x20));    \
    _mm256_store_pd((q1) + (o), _mm256_permute2f128_pd(t1_, t3_, 0x20));    \
    _mm256_store_pd((q2) + (o), _mm256_permute2f128_pd(t0_, t2_, 0x31));    \
    _mm256_store_pd((q3) + (o), _mm256_permute2f128_pd(t1_, t3_, 0x31));    \
  } while (0)

/* a0 b0 + a1 b1 + a2 b2 lane by lane, as TT_DOT3 */
#define DOT3V(a0, a1, a2, b0, b1, b2) \
  _mm256_fmadd_pd(a0, b0, _mm256_fmadd_pd(a1, b1, _mm256_mul_pd(a2, b2)))

/* the rows of faces f[0..3], as face1 */
TT_HOT void face4(tt_geom *g, const tt_mesh *m, const int *f) {
  const int *to = m->he_to, *nx = m->he_next;
  const double *x = m->x;
  int h0 = m->f_he[f[0]], h1 = m->f_he[f[1]], h2 = m->f_he[f[2]], h3 = m->f_he[f[3]];
  __m256d a0, a1, a2, b0, b1, b2, c0, c1, c2;
  POS3(x + 3 * TT_IX(to[h0 ^ 1]), x + 3 * TT_IX(to[h1 ^ 1]), x + 3 * TT_IX(to[h2 ^ 1]),
       x + 3 * TT_IX(to[h3 ^ 1]), a0, a1, a2);
  POS3(x + 3 * TT_IX(to[h0]), x + 3 * TT_IX(to[h1]), x + 3 * TT_IX(to[h2]), x + 3 * TT_IX(to[h3]),
       b0, b1, b2);
  POS3(x + 3 * TT_IX(to[nx[h0]]), x + 3 * TT_IX(to[nx[h1]]), x + 3 * TT_IX(to[nx[h2]]),
       x + 3 * TT_IX(to[nx[h3]]), c0, c1, c2);
  __m256d u0 = _mm256_sub_pd(b0, a0), u1 = _mm256_sub_pd(b1, a1), u2 = _mm256_sub_pd(b2, a2);
  __m256d w0 = _mm256_sub_pd(c0, a0), w1 = _mm256_sub_pd(c1, a1), w2 = _mm256_sub_pd(c2, a2);
  __m256d n0 = _mm256_sub_pd(_mm256_mul_pd(u1, w2), _mm256_mul_pd(u2, w1));
  __m256d n1 = _mm256_sub_pd(_mm256_mul_pd(u2, w0), _mm256_mul_pd(u0, w2));
  __m256d n2 = _mm256_sub_pd(_mm256_mul_pd(u0, w1), _mm256_mul_pd(u1, w0));
  __m256d l = _mm256_sqrt_pd(DOT3V(n0, n1, n2, n0, n1, n2));
  __m256d il = _mm256_div_pd(_mm256_set1_pd(1.0), l);
  double *fn = g->fn;
  ROWS4(fn + TT_FN * TT_IX(f[0]), fn + TT_FN * TT_IX(f[1]), fn + TT_FN * TT_IX(f[2]),
        fn + TT_FN * TT_IX(f[3]), 0, _mm256_mul_pd(n0, il), _mm256_mul_pd(n1, il),
        _mm256_mul_pd(n2, il), _mm256_mul_pd(_mm256_set1_pd(0.5), l));
}

/* the rows of edges e[0..3]; returns the least N_f1.N_f2 */
TT_HOT double edge4(tt_geom *g, const tt_mesh *m, const int *e) {
  const int *to = m->he_to, *fc = m->he_face;
  const double *x = m->x, *fn = g->fn;
  size_t h0 = 2 * TT_IX(e[0]), h1 = 2 * TT_IX(e[1]), h2 = 2 * TT_IX(e[2]), h3 = 2 * TT_IX(e[3]);
  __m256d xa0, xa1, xa2, xb0, xb1, xb2, n10, n11, n12, n20, n21, n22;
  POS3(x + 3 * TT_IX(to[h0 + 1]), x + 3 * TT_IX(to[h1 + 1]), x + 3 * TT_IX(to[h2 + 1]),
       x + 3 * TT_IX(to[h3 + 1]), xa0, xa1, xa2);
  POS3(x + 3 * TT_IX(to[h0]), x + 3 * TT_IX(to[h1]), x + 3 * TT_IX(to[h2]), x + 3 * TT_IX(to[h3]),
       xb0, xb1, xb2);
  LANES3(fn + TT_FN * TT_IX(fc[h0]), fn + TT_FN * TT_IX(fc[h1]), fn + TT_FN * TT_IX(fc[h2]),
         fn + TT_FN * TT_IX(fc[h3]), n10, n11, n12);
  LANES3(fn + TT_FN * TT_IX(fc[h0 + 1]), fn + TT_FN * TT_IX(fc[h1 + 1]),
         fn + TT_FN * TT_IX(fc[h2 + 1]), fn + TT_FN * TT_IX(fc[h3 + 1]), n20, n21, n22);
  __m256d c = DOT3V(n10, n11, n12, n20, n21, n22);
  __m256d s0 = _mm256_add_pd(n10, n20), s1 = _mm256_add_pd(n11, n21), s2 = _mm256_add_pd(n12, n22);
  __m256d d0 = _mm256_sub_pd(n10, n20), d1 = _mm256_sub_pd(n11, n21), d2 = _mm256_sub_pd(n12, n22);
  __m256d r0 = _mm256_sub_pd(xb0, xa0), r1 = _mm256_sub_pd(xb1, xa1), r2 = _mm256_sub_pd(xb2, xa2);
  __m256d rr = DOT3V(r0, r1, r2, r0, r1, r2), dd = DOT3V(d0, d1, d2, d0, d1, d2);
  __m256d b0 = _mm256_sub_pd(_mm256_mul_pd(r1, s2), _mm256_mul_pd(r2, s1));
  __m256d b1 = _mm256_sub_pd(_mm256_mul_pd(r2, s0), _mm256_mul_pd(r0, s2));
  __m256d b2 = _mm256_sub_pd(_mm256_mul_pd(r0, s1), _mm256_mul_pd(r1, s0));
  const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0);
  __m256d side = _mm256_xor_pd(DOT3V(d0, d1, d2, b0, b1, b2), _mm256_set1_pd(-0.0));
  __m256d gi = _mm256_div_pd(
      one, _mm256_sqrt_pd(_mm256_mul_pd(rr, _mm256_add_pd(two, _mm256_mul_pd(two, c)))));
  __m256d sg = _mm256_blendv_pd(one, _mm256_set1_pd(-1.0),
                                _mm256_cmp_pd(side, _mm256_setzero_pd(), _CMP_LT_OQ));
  __m256d hh = _mm256_mul_pd(
      sg,
      _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(0.5), rr), _mm256_sqrt_pd(dd)), gi));
  double *ed = g->ed;
  double *q0 = ed + TT_ED * TT_IX(e[0]), *q1 = ed + TT_ED * TT_IX(e[1]);
  double *q2 = ed + TT_ED * TT_IX(e[2]), *q3 = ed + TT_ED * TT_IX(e[3]);
  ROWS4(q0, q1, q2, q3, 0, _mm256_mul_pd(s0, hh), _mm256_mul_pd(b0, gi), _mm256_mul_pd(s1, hh),
        _mm256_mul_pd(b1, gi));
  ROWS4(q0, q1, q2, q3, 4, _mm256_mul_pd(s2, hh), _mm256_mul_pd(b2, gi), sg, c);
  __m128d lo = _mm_min_pd(_mm256_castpd256_pd128(c), _mm256_extractf128_pd(c, 1));
  return _mm_cvtsd_f64(_mm_min_sd(lo, _mm_unpackhi_pd(lo, lo)));
}
#else
#define LANES 0
#endif

void tt_geom_faces(tt_geom *g, const tt_mesh *m, const int *f, int n) {
  int i = 0;
#if LANES
  for (; i + LANES <= n; i += LANES) face4(g, m, f + i);
#endif
  for (; i < n; i++) face1(g, m, f[i]);
}

double tt_geom_edges(tt_geom *g, const tt_mesh *m, const int *e, int n) {
  double least = 2.0;
  int i = 0;
#if LANES
  for (; i + LANES <= n; i += LANES) {
    double c = edge4(g, m, e + i);
    least = c < least ? c : least;
  }
#endif
  for (; i < n; i++) {
    double c = edge1(g, m, e[i]);
    least = c < least ? c : least;
  }
  return least;
}

/* the normal and area of vertex v */
TT_HOT void vertex1(tt_geom *g, const tt_mesh *m, int v) {
  double s0 = 0, s1 = 0, s2 = 0, a = 0;
  const int *r = TT_RING(m, v);
  for (int k = 0, d = m->deg[v]; k < d; k++) {
    const double *f = g->fn + TT_FN * TT_IX(m->he_face[r[k]]);
    s0 = TT_FMA(f[3], f[0], s0);
    s1 = TT_FMA(f[3], f[1], s1);
    s2 = TT_FMA(f[3], f[2], s2);
    a += f[3];
  }
  double il = 1.0 / sqrt(TT_DOT3(s0, s1, s2, s0, s1, s2));
  double *q = g->vn + TT_VN * TT_IX(v);
  q[0] = s0 * il;
  q[1] = s1 * il;
  q[2] = s2 * il;
  q[3] = a / 3.0;
}

#if LANES
/* a row of zeros for the lanes of a ring already done (adding its zero
** products leaves a sum as it is: the sums here are never -0) */
static _Alignas(64) const double zero_row[8] = {0, 0, 0, 0, 0, 0, 0, 0};

/* the ring slots of v[0..3] and their degrees, and the largest degree */
#define RINGS4(m, v)                                                                              \
  const int *r0 = TT_RING(m, (v)[0]), *r1 = TT_RING(m, (v)[1]);                                   \
  const int *r2 = TT_RING(m, (v)[2]), *r3 = TT_RING(m, (v)[3]);                                   \
  int d0 = (m)->deg[(v)[0]], d1 = (m)->deg[(v)[1]], d2 = (m)->deg[(v)[2]], d3 = (m)->deg[(v)[3]]; \
  int dm = d0 > d1 ? d0 : d1;                                                                     \
  dm = dm > d2 ? dm : d2;                                                                         \
  dm = dm > d3 ? dm : d3

/* the normals and areas of v[0..3], as vertex1 lane by lane */
TT_HOT void vertex4(tt_geom *g, const tt_mesh *m, const int *v) {
  RINGS4(m, v);
  const int *hf = m->he_face;
  const double *fn = g->fn;
  __m256d s0 = _mm256_setzero_pd(), s1 = s0, s2 = s0, a = s0;
  for (int k = 0; k < dm; k++) {
    __m256d n0, n1, n2, ar;
    LANES4(k < d0 ? fn + TT_FN * TT_IX(hf[r0[k]]) : zero_row,
           k < d1 ? fn + TT_FN * TT_IX(hf[r1[k]]) : zero_row,
           k < d2 ? fn + TT_FN * TT_IX(hf[r2[k]]) : zero_row,
           k < d3 ? fn + TT_FN * TT_IX(hf[r3[k]]) : zero_row, n0, n1, n2, ar);
    s0 = _mm256_fmadd_pd(ar, n0, s0);
    s1 = _mm256_fmadd_pd(ar, n1, s1);
    s2 = _mm256_fmadd_pd(ar, n2, s2);
    a = _mm256_add_pd(a, ar);
  }
  __m256d il = _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(DOT3V(s0, s1, s2, s0, s1, s2)));
  double *vn = g->vn;
  ROWS4(vn + TT_VN * TT_IX(v[0]), vn + TT_VN * TT_IX(v[1]), vn + TT_VN * TT_IX(v[2]),
        vn + TT_VN * TT_IX(v[3]), 0, _mm256_mul_pd(s0, il), _mm256_mul_pd(s1, il),
        _mm256_mul_pd(s2, il), _mm256_div_pd(a, _mm256_set1_pd(3.0)));
}

#endif

void tt_geom_vertices(tt_geom *g, const tt_mesh *m, const int *v, int n) {
  int i = 0;
#if LANES
  for (; i + LANES <= n; i += LANES) vertex4(g, m, v + i);
#endif
  for (; i < n; i++) vertex1(g, m, v[i]);
}

/* idx = at, at + 1, ... up to B of them below count; returns how many */
static int span(int *idx, int at, int count) {
  int n = count - at < B ? count - at : B;
  for (int i = 0; i < n; i++) idx[i] = at + i;
  return n;
}

void tt_geom_update(tt_geom *g, const tt_mesh *m) {
  int idx[B];
  for (int a = 0; a < m->nf; a += B) tt_geom_faces(g, m, idx, span(idx, a, m->nf));
  for (int a = 0; a < m->ne; a += B) (void)tt_geom_edges(g, m, idx, span(idx, a, m->ne));
  for (int a = 0; a < m->nv; a += B) tt_geom_vertices(g, m, idx, span(idx, a, m->nv));
}

/* ---------------------------------------------------------------- */
/* shape operator                                                    */

void tt_geom_shape(const tt_geom *g, const tt_mesh *m, int v, double s[6]) {
  const double *nv = g->vn + TT_VN * v;
  for (int i = 0; i < 6; i++) s[i] = 0;
  const int *r = TT_RING(m, v);
  for (int k = 0, d = m->deg[v]; k < d; k++) {
    const double *q = g->ed + TT_ED * (r[k] >> 1);
    double w = nv[0] * q[0] + nv[1] * q[2] + nv[2] * q[4];
    double nb = nv[0] * q[1] + nv[1] * q[3] + nv[2] * q[5];
    double p0 = q[1] - nb * nv[0], p1 = q[3] - nb * nv[1], p2 = q[5] - nb * nv[2];
    s[0] += w * p0 * p0;
    s[1] += w * p1 * p1;
    s[2] += w * p2 * p2;
    s[3] += w * p0 * p1;
    s[4] += w * p0 * p2;
    s[5] += w * p1 * p2;
  }
  for (int i = 0; i < 6; i++) s[i] /= nv[3];
}

/* quadratic form t^T S u of the packed symmetric S */
static double sform(const double s[6], const double t[3], const double u[3]) {
  return t[0] * (s[0] * u[0] + s[3] * u[1] + s[4] * u[2]) +
         t[1] * (s[3] * u[0] + s[1] * u[1] + s[5] * u[2]) +
         t[2] * (s[4] * u[0] + s[5] * u[1] + s[2] * u[2]);
}

void tt_geom_principal(const tt_geom *g, const tt_mesh *m, int v, double *c1, double *c2,
                       double t1[3], double t2[3], double *hm, double *kg) {
  double s[6];
  tt_geom_shape(g, m, v, s);
  const double *n = g->vn + TT_VN * v;
  /* tangent basis: e1 from the axis least aligned with n */
  double a[3] = {0, 0, 0};
  int i = fabs(n[0]) < fabs(n[1]) ? (fabs(n[0]) < fabs(n[2]) ? 0 : 2)
                                  : (fabs(n[1]) < fabs(n[2]) ? 1 : 2);
  a[i] = 1;
  double d = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
  double e1[3] = {a[0] - d * n[0], a[1] - d * n[1], a[2] - d * n[2]};
  double l = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  e1[0] /= l;
  e1[1] /= l;
  e1[2] /= l;
  double e2[3] = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2],
                  n[0] * e1[1] - n[1] * e1[0]};
  double saa = sform(s, e1, e1), sbb = sform(s, e2, e2), sab = sform(s, e1, e2);
  double mean = 0.5 * (saa + sbb), half = 0.5 * (saa - sbb);
  double disc = sqrt(half * half + sab * sab);
  if (c1) *c1 = mean + disc;
  if (c2) *c2 = mean - disc;
  if (hm) *hm = mean;
  if (kg) { /* K = ((tr S)^2 - tr S^2) / 2, no eigen-decomposition */
    double tr = s[0] + s[1] + s[2];
    double tr2 =
        s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + 2 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
    *kg = 0.5 * (tr * tr - tr2);
  }
  if (t1 || t2) {
    double th = 0.5 * atan2(2 * sab, saa - sbb), c = cos(th), sn = sin(th);
    double u[3] = {c * e1[0] + sn * e2[0], c * e1[1] + sn * e2[1], c * e1[2] + sn * e2[2]};
    if (t1) {
      t1[0] = u[0];
      t1[1] = u[1];
      t1[2] = u[2];
    }
    if (t2) {
      t2[0] = n[1] * u[2] - n[2] * u[1];
      t2[1] = n[2] * u[0] - n[0] * u[2];
      t2[2] = n[0] * u[1] - n[1] * u[0];
    }
  }
}

double tt_geom_area(const tt_geom *g, const tt_mesh *m) {
  double a = 0;
  for (int f = 0; f < m->nf; f++) a += g->fn[TT_FN * f + 3];
  return a;
}

double tt_geom_volume(const tt_mesh *m) {
  double v = 0;
  for (int f = 0; f < m->nf; f++) {
    int h = m->f_he[f];
    const double *a = m->x + 3 * m->he_to[h ^ 1];
    const double *b = m->x + 3 * m->he_to[h];
    const double *c = m->x + 3 * m->he_to[m->he_next[h]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6.0;
}
