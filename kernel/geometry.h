/*
** geometry.h: discrete differential geometry of the surface (MODEL.md
** section 2). Owns the geometry caches: unit face normals and areas, the
** per-edge hinge data (edge normal, in-hinge binormal, signed edge
** curvature, dot of the two face normals) and unit vertex normals and
** vertex areas. Also the vertex shape operator and its invariants (2H, K,
** H_par for a tangent director) computed without eigen-decomposition, and
** principal curvatures and directions for output. Convention: a sphere of
** radius R has H = 1/R (the geometric one; R2010's printed formulas give
** 2/R).
*/
#ifndef TT_GEOMETRY_H
#define TT_GEOMETRY_H

#include "mesh.h"

#include <math.h>

/* layout of the cache rows */
#define TT_FN 4  /* face:   n[3], area */
#define TT_ED 8  /* edge:   h_e N_e[3], b_e[3], sign of h_e (+-1), N_f1.N_f2 */
#define TT_VN 4  /* vertex: N_v[3], A_v */

typedef struct tt_geom {
  double *fn;  /* TT_FN nf */
  double *ed;  /* TT_ED ne */
  double *vn;  /* TT_VN nv */
} tt_geom;

int tt_geom_init(tt_geom *g, const tt_mesh *m);
void tt_geom_destroy(tt_geom *g);
/* recompute every cache from positions and topology */
void tt_geom_update(tt_geom *g, const tt_mesh *m);

/* the shape operator S_v as a symmetric 3x3 (xx, yy, zz, xy, xz, yz) */
void tt_geom_shape(const tt_geom *g, const tt_mesh *m, int v, double s[6]);
/* principal curvatures c1 >= c2, directions t1, t2 (may be NULL), mean
** H and Gaussian K at v */
void tt_geom_principal(const tt_geom *g, const tt_mesh *m, int v,
                       double *c1, double *c2, double t1[3], double t2[3],
                       double *h, double *k);

/* total area and enclosed volume (1/6 sum a.(b x c)) from scratch */
double tt_geom_area(const tt_geom *g, const tt_mesh *m);
double tt_geom_volume(const tt_mesh *m);

/* ---------------------------------------------------------------- */
/* the rows the moves recompute: inline, they are the hot path       */

/* one cache row from the current positions (and, for edges and vertices,
** the current face rows) */
static inline void tt_geom_face(tt_geom *g, const tt_mesh *m, int f) {
  int h = m->f_he[f];
  const double *a = m->x + 3 * m->he_to[h ^ 1];
  const double *b = m->x + 3 * m->he_to[h];
  const double *c = m->x + 3 * m->he_to[m->he_next[h]];
  double u0 = b[0] - a[0], u1 = b[1] - a[1], u2 = b[2] - a[2];
  double w0 = c[0] - a[0], w1 = c[1] - a[1], w2 = c[2] - a[2];
  double n0 = u1 * w2 - u2 * w1, n1 = u2 * w0 - u0 * w2, n2 = u0 * w1 - u1 * w0;
  double l = sqrt(n0 * n0 + n1 * n1 + n2 * n2);
  double *r = g->fn + TT_FN * f;
  double il = 1.0 / l;  /* l > 0: tethers and bead size forbid flat faces */
  r[0] = n0 * il; r[1] = n1 * il; r[2] = n2 * il; r[3] = 0.5 * l;
}

/*
** The sign of h_e: MODEL.md takes it from (N_f1 - N_f2).(x_k - x_l), k and
** l the opposite vertices; for every hinge the constraints allow (face
** normals at less than 120 degrees) that has the sign of
** (N_f1 x N_f2).(x_b - x_a), which needs no further vertex.
**
** The row keeps h_e N_e rather than N_e and h_e apart: every use takes
** their product. With S = N_f1 + N_f2 (|S|^2 = 2 + 2c, c = N_f1.N_f2),
** D = N_f1 - N_f2 and R = x_b - x_a (R is perpendicular to S):
**   b_e = (R x S) g,  h_e N_e = +-|R|^2 |D| g / 2 S,  g = 1 / (|R| |S|),
** two square roots and one division. |D| comes from D itself, never from
** 2 - 2c, so flat hinges give exactly zero.
*/
static inline void tt_edge_row(double *q, const double *xa, const double *xb,
                               const double *n1, const double *n2) {
  double c = n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2];
  double s0 = n1[0] + n2[0], s1 = n1[1] + n2[1], s2 = n1[2] + n2[2];
  double d0 = n1[0] - n2[0], d1 = n1[1] - n2[1], d2 = n1[2] - n2[2];
  double r0 = xb[0] - xa[0], r1 = xb[1] - xa[1], r2 = xb[2] - xa[2];
  double rr = r0 * r0 + r1 * r1 + r2 * r2;
  double dd = d0 * d0 + d1 * d1 + d2 * d2;
  /* B = R x S; D.B = -2 (N1 x N2).R: negative on a convex hinge */
  double b0 = r1 * s2 - r2 * s1, b1 = r2 * s0 - r0 * s2, b2 = r0 * s1 - r1 * s0;
  double side = -(d0 * b0 + d1 * b1 + d2 * b2);
  double g = 1.0 / sqrt(rr * (2.0 + 2.0 * c));
  double h = 0.5 * rr * sqrt(dd) * g;
  double sg = side < 0 ? -1.0 : 1.0;
  h *= sg;
  q[0] = s0 * h; q[1] = s1 * h; q[2] = s2 * h;
  q[3] = b0 * g; q[4] = b1 * g; q[5] = b2 * g;
  q[6] = sg;
  q[7] = c;
}

static inline void tt_geom_edge(tt_geom *g, const tt_mesh *m, int e) {
  int h = 2 * e, t = h ^ 1;
  tt_edge_row(g->ed + TT_ED * e, m->x + 3 * m->he_to[t], m->x + 3 * m->he_to[h],
              g->fn + TT_FN * m->he_face[h], g->fn + TT_FN * m->he_face[t]);
}

static inline void tt_geom_vertex(tt_geom *g, const tt_mesh *m, int v) {
  double s0 = 0, s1 = 0, s2 = 0, a = 0;
  const int *r = TT_RING(m, v);
  for (int k = 0, d = m->deg[v]; k < d; k++) {
    const double *f = g->fn + TT_FN * m->he_face[r[k]];
    s0 += f[3] * f[0]; s1 += f[3] * f[1]; s2 += f[3] * f[2];
    a += f[3];
  }
  double il = 1.0 / sqrt(s0 * s0 + s1 * s1 + s2 * s2);
  double *o = g->vn + TT_VN * v;
  o[0] = s0 * il; o[1] = s1 * il; o[2] = s2 * il; o[3] = a / 3.0;
}

/* 2H = tr S_v from the cached rows */
static inline double tt_geom_2h(const tt_geom *g, const tt_mesh *m, int v) {
  const double *nv = g->vn + TT_VN * v;
  double tr = 0;
  const int *r = TT_RING(m, v);
  for (int k = 0, d = m->deg[v]; k < d; k++) {
    const double *q = g->ed + TT_ED * (r[k] >> 1);
    double w = nv[0] * q[0] + nv[1] * q[1] + nv[2] * q[2];
    double nb = nv[0] * q[3] + nv[1] * q[4] + nv[2] * q[5];
    tr += w * (1.0 - nb * nb);
  }
  return tr / nv[3];
}

/* 2H and H_par = n^T S n for the unit tangent director n; H_perp is
** 2H - H_par */
static inline void tt_geom_2h_par(const tt_geom *g, const tt_mesh *m, int v,
                    const double n[3], double *h2, double *hpar) {
  const double *nv = g->vn + TT_VN * v;
  double tr = 0, par = 0;
  const int *r = TT_RING(m, v);
  for (int k = 0, d = m->deg[v]; k < d; k++) {
    const double *q = g->ed + TT_ED * (r[k] >> 1);
    double w = nv[0] * q[0] + nv[1] * q[1] + nv[2] * q[2];
    double nb = nv[0] * q[3] + nv[1] * q[4] + nv[2] * q[5];
    double db = n[0] * q[3] + n[1] * q[4] + n[2] * q[5];
    tr += w * (1.0 - nb * nb);
    par += w * db * db;
  }
  *h2 = tr / nv[3];
  *hpar = par / nv[3];
}


#endif
