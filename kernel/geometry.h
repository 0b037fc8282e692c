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

/* layout of the cache rows */
#define TT_FN 4  /* face:   n[3], area */
#define TT_ED 8  /* edge:   N_e[3], b_e[3], h_e, N_f1.N_f2 */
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

/* one cache row from the current positions (and, for edges and vertices,
** the current face rows) */
void tt_geom_face(tt_geom *g, const tt_mesh *m, int f);
void tt_geom_edge(tt_geom *g, const tt_mesh *m, int e);
void tt_geom_vertex(tt_geom *g, const tt_mesh *m, int v);

/* 2H = tr S_v from the cached rows */
double tt_geom_2h(const tt_geom *g, const tt_mesh *m, int v);
/* 2H and H_par = n^T S n for the unit tangent director n; H_perp is
** 2H - H_par */
void tt_geom_2h_par(const tt_geom *g, const tt_mesh *m, int v,
                    const double n[3], double *h2, double *hpar);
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

#endif
