/*
** geometry.h: discrete differential geometry of the surface (docs/model.md
** section 2). Owns the geometry caches: unit face normals and areas, the
** per-edge hinge data (the edge normal scaled by the signed edge
** curvature, the in-hinge binormal, the sign, the dot of the two face
** normals) and unit vertex normals and vertex areas, each row on a
** cache-line boundary. Also the vertex shape operator and its invariants (2H, K,
** H_par for a tangent director) computed without eigen-decomposition, and
** principal curvatures and directions for output. Convention: a sphere of
** radius R has H = 1/R (the geometric one; R2010's printed formulas give
** 2/R).
*/
#ifndef TT_GEOMETRY_H
#define TT_GEOMETRY_H

#include "mesh.h"

#include <math.h>

/* a * b + c in one rounding where the processor has fused multiply-add
** (then the compiler emits it: the hot dot products take a third fewer
** instructions), else in two. Results are bit-reproducible per build;
** builds for different processors differ in the last bits. */
#ifdef __FMA__
#define TT_FMA(a, b, c) fma((a), (b), (c))
#else
#define TT_FMA(a, b, c) ((a) * (b) + (c))
#endif
/* for the hot row loops: in line wherever they are called (GCC and Clang
** would otherwise keep one out-of-line copy once a file calls them twice) */
#if defined(__GNUC__)
#define TT_HOT static inline __attribute__((always_inline))
#else
#define TT_HOT static inline
#endif

/* a0 b0 + a1 b1 + a2 b2 */
#define TT_DOT3(a0, a1, a2, b0, b1, b2) TT_FMA((a0), (b0), TT_FMA((a1), (b1), (a2) * (b2)))

/* layout of the cache rows */
#define TT_FN 4 /* face:   n[3], area */
#define TT_ED \
  8             /* edge:   h_e N_e and b_e interleaved (x, x, y, y, z, z), sign of h_e
                   (+-1), N_f1.N_f2 */
#define TT_VN 4 /* vertex: N_v[3], A_v */

typedef struct tt_geom {
  double *fn; /* TT_FN nf */
  double *ed; /* TT_ED ne */
  double *vn; /* TT_VN nv */
} tt_geom;

int tt_geom_init(tt_geom *g, const tt_mesh *m);
void tt_geom_destroy(tt_geom *g);
/* recompute every cache from positions and topology */
void tt_geom_update(tt_geom *g, const tt_mesh *m);

/* the shape operator S_v as a symmetric 3x3 (xx, yy, zz, xy, xz, yz) */
void tt_geom_shape(const tt_geom *g, const tt_mesh *m, int v, double s[6]);
/* principal curvatures c1 >= c2, directions t1, t2 (may be NULL), mean
** H and Gaussian K at v */
void tt_geom_principal(const tt_geom *g, const tt_mesh *m, int v, double *c1, double *c2,
                       double t1[3], double t2[3], double *h, double *k);

/* total area and enclosed volume (1/6 sum a.(b x c)) from scratch */
double tt_geom_area(const tt_geom *g, const tt_mesh *m);
double tt_geom_volume(const tt_mesh *m);

/* ---------------------------------------------------------------- */
/* the rows the moves recompute: inline, they are the hot path       */

/*
** Rows are recomputed for lists of faces, edges and vertices given by
** index; the moves and the full update call the same functions, so
** running caches and a fresh computation agree bit for bit. Where the
** build has AVX2 and FMA, face, edge and vertex rows go four at a time
** over vector lanes (geometry.c), with the same operations in the same
** order as one row alone, so a row has the same bits either way.
**
** Edge rows: the sign of h_e. docs/model.md takes it from (N_f1 - N_f2).(x_k -
** x_l), k and l the opposite vertices; for every hinge the constraints
** allow (face normals at less than 120 degrees) that has the sign of
** (N_f1 x N_f2).(x_b - x_a), which needs no further vertex. The row keeps
** h_e N_e rather than N_e and h_e apart: every use takes their product.
** With S = N_f1 + N_f2 (|S|^2 = 2 + 2c, c = N_f1.N_f2), D = N_f1 - N_f2
** and R = x_b - x_a (R is perpendicular to S):
**   b_e = (R x S) g,  h_e N_e = +-|R|^2 |D| g / 2 S,  g = 1 / (|R| |S|),
** two square roots and one division. |D| comes from D itself, never from
** 2 - 2c, so flat hinges give exactly zero.
*/
#define TT_BATCH 16 /* most vertices per vertex-energy call */

/* the rows of faces f[0..n-1] from the positions */
void tt_geom_faces(tt_geom *g, const tt_mesh *m, const int *f, int n);
/* the rows of edges e[0..n-1] from the positions and face rows; returns
** the least N_f1.N_f2 among them (2 for n = 0) */
double tt_geom_edges(tt_geom *g, const tt_mesh *m, const int *e, int n);
/* the normals and areas of vertices v[0..n-1] from the face rows */
void tt_geom_vertices(tt_geom *g, const tt_mesh *m, const int *v, int n);

/*
** The terms of the traces for normal nv and edge row q, added to tr (and
** par for the director n), as TT_DOT3 computes them. Without fused
** multiply-add (a portable x86-64 build) w = N_v.h_e N_e and N_v.b_e go
** side by side in two lanes (the row interleaves their components), the
** same operations in the same order; with it, one at a time (fewer
** instructions than the lanes' loads and extractions). tt_nv2_of makes
** the lanes of a normal or director once per vertex.
*/
#if defined(__SSE2__) && !defined(__FMA__)
#include <emmintrin.h>
#define TT_FMA2(a, b, c) _mm_add_pd(_mm_mul_pd((a), (b)), (c))
typedef struct tt_nv2 {
  __m128d c0, c1, c2;
} tt_nv2;
static inline tt_nv2 tt_nv2_of(const double *n) {
  tt_nv2 r = {_mm_set1_pd(n[0]), _mm_set1_pd(n[1]), _mm_set1_pd(n[2])};
  return r;
}
/* (a.h_e N_e, a.b_e) for the lane pairs a of a vector */
static inline __m128d tt_dot2(const tt_nv2 *a, const double *q) {
  return TT_FMA2(a->c0, _mm_loadu_pd(q),
                 TT_FMA2(a->c1, _mm_loadu_pd(q + 2), _mm_mul_pd(a->c2, _mm_loadu_pd(q + 4))));
}
#define TT_TR_ADD(nv2, q, tr)                            \
  do {                                                   \
    __m128d t_ = tt_dot2(&(nv2), (q));                   \
    double w_ = _mm_cvtsd_f64(t_);                       \
    double nb_ = _mm_cvtsd_f64(_mm_unpackhi_pd(t_, t_)); \
    tr = TT_FMA(w_, TT_FMA(-nb_, nb_, 1.0), tr);         \
  } while (0)
#define TT_TR_PAR_ADD(nv2, n2, q, tr, par)                       \
  do {                                                           \
    __m128d t_ = tt_dot2(&(nv2), (q)), u_ = tt_dot2(&(n2), (q)); \
    double w_ = _mm_cvtsd_f64(t_);                               \
    double nb_ = _mm_cvtsd_f64(_mm_unpackhi_pd(t_, t_));         \
    double db_ = _mm_cvtsd_f64(_mm_unpackhi_pd(u_, u_));         \
    tr = TT_FMA(w_, TT_FMA(-nb_, nb_, 1.0), tr);                 \
    par = TT_FMA(w_ * db_, db_, par);                            \
  } while (0)
#else
typedef struct tt_nv2 {
  double c0, c1, c2;
} tt_nv2;
static inline tt_nv2 tt_nv2_of(const double *n) {
  tt_nv2 r = {n[0], n[1], n[2]};
  return r;
}
#define TT_TR_ADD(nv2, q, tr)                                                   \
  do {                                                                          \
    double w_ = TT_DOT3((nv2).c0, (nv2).c1, (nv2).c2, (q)[0], (q)[2], (q)[4]);  \
    double nb_ = TT_DOT3((nv2).c0, (nv2).c1, (nv2).c2, (q)[1], (q)[3], (q)[5]); \
    tr = TT_FMA(w_, TT_FMA(-nb_, nb_, 1.0), tr);                                \
  } while (0)
#define TT_TR_PAR_ADD(nv2, n2, q, tr, par)                                      \
  do {                                                                          \
    double w_ = TT_DOT3((nv2).c0, (nv2).c1, (nv2).c2, (q)[0], (q)[2], (q)[4]);  \
    double nb_ = TT_DOT3((nv2).c0, (nv2).c1, (nv2).c2, (q)[1], (q)[3], (q)[5]); \
    double db_ = TT_DOT3((n2).c0, (n2).c1, (n2).c2, (q)[1], (q)[3], (q)[5]);    \
    tr = TT_FMA(w_, TT_FMA(-nb_, nb_, 1.0), tr);                                \
    par = TT_FMA(w_ * db_, db_, par);                                           \
  } while (0)
#endif

/* sum_e (N_v.h_e N_e)(1 - (N_v.b_e)^2) at v: A_v tr S_v */
TT_HOT double tt_geom_tr(const tt_geom *g, const tt_mesh *m, int v) {
  tt_nv2 nv = tt_nv2_of(g->vn + TT_VN * TT_IX(v));
  double tr = 0;
  const int *r = TT_RING(m, v);
  for (int k = 0, d = m->deg[v]; k < d; k++) TT_TR_ADD(nv, g->ed + TT_ED * (TT_IX(r[k]) >> 1), tr);
  return tr;
}

/* the same and sum_e (N_v.h_e N_e)(n.b_e)^2 (A_v n^T S_v n) for the unit
** tangent director n */
TT_HOT void tt_geom_tr_par(const tt_geom *g, const tt_mesh *m, int v, const double n[3], double *tr,
                           double *par) {
  tt_nv2 nv = tt_nv2_of(g->vn + TT_VN * TT_IX(v)), n2 = tt_nv2_of(n);
  double t = 0, p = 0;
  const int *r = TT_RING(m, v);
  for (int k = 0, d = m->deg[v]; k < d; k++)
    TT_TR_PAR_ADD(nv, n2, g->ed + TT_ED * (TT_IX(r[k]) >> 1), t, p);
  *tr = t;
  *par = p;
}

/* 2H = tr S_v from the cached rows */
static inline double tt_geom_2h(const tt_geom *g, const tt_mesh *m, int v) {
  return tt_geom_tr(g, m, v) / g->vn[TT_VN * v + 3];
}

/* 2H and H_par = n^T S n for the unit tangent director n; H_perp is
** 2H - H_par */
static inline void tt_geom_2h_par(const tt_geom *g, const tt_mesh *m, int v, const double n[3],
                                  double *h2, double *hpar) {
  double tr, par;
  tt_geom_tr_par(g, m, v, n, &tr, &par);
  *h2 = tr / g->vn[TT_VN * v + 3];
  *hpar = par / g->vn[TT_VN * v + 3];
}

#endif
