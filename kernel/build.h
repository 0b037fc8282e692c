/*
** build.h: mesh builders. The geodesic icosphere (build_icosphere.c) and
** the hydra body plan (build_hydra.c) (docs/model.md section 6); the test
** mesh with grafted tubes is in tests/build_tubes.h. Every builder returns
** a mesh that passes tt_mesh_check with geometry on: every tether in [1,
** sqrt 3), every vertex pair at distance >= 1, degrees in [3, 9], no
** folded hinge.
*/
#ifndef TT_BUILD_H
#define TT_BUILD_H

#include "mesh.h"

/*
** Geodesic icosphere of frequency nu >= 1 (every icosahedron face cut into
** nu^2 triangles, vertices projected to the sphere): N = 10 nu^2 + 2.
** Scaled so the shortest edge has length 1.02 (all edges in [1, sqrt 3)).
** Subdivision level L is frequency 2^L. The radius is written to *radius
** when radius is not NULL. Tags are TT_TAG_NONE. Vertices 0..11 are the
** icosahedron's corners (degree 5). TT_EINVAL unless 1 <= nu <=
** TT_ICO_NU_MAX (the public header; it keeps every count within int).
*/
int tt_build_icosphere(int nu, tt_mesh **out, double *radius);

/* Options of the body plan; tt_hydra_defaults fills them. */
/* (tt_hydra_opts and its limits TT_HYDRA_*: the public header) */
void tt_hydra_defaults(tt_hydra_opts *o);

/*
** The hydra body plan: a cylinder of radius R and length L along +z, a
** hemispherical cap on top, a nearly flat disc at the bottom, built as a
** surface of revolution from rings of vertices. R is chosen from o->n and
** o->length_ratio so the vertex count is near n (within a ring's worth,
** a few percent). Vertices are tagged TT_TAG_APEX (the top vertex),
** TT_TAG_CAP, TT_TAG_CYLINDER or TT_TAG_FOOT (disc and rim).
** Geometry: the foot disc lies flat in z = 0 with a single pole vertex
** (index 0) at the origin, the rim is a quarter circle of radius
** o->corner, the cylinder spans z in [z_foot, z_cap] = [corner,
** corner + L], the cap is the hemisphere of radius R about (0, 0, z_cap)
** and the apex is the last vertex, at z_cap + R. Rings run from the foot
** to the apex in vertex order. TT_EINVAL unless n in [TT_HYDRA_N_MIN,
** TT_HYDRA_N_MAX] and length_ratio in [TT_HYDRA_RATIO_MIN,
** TT_HYDRA_RATIO_MAX]. On any error *out is NULL, the outputs in o are
** untouched and no memory is held.
*/
int tt_build_hydra(tt_hydra_opts *o, tt_mesh **out);

/*
** Ring tools of the surface-of-revolution builders (build_hydra.c; the
** test builder tests/build_tubes.c uses them too). tt_ring_size: the
** vertex count of a ring of radius r, its chords near TT_RING_CHORD and
** within [TT_RING_CHORD_MIN, TT_RING_CHORD_MAX] where the circumference
** allows (at least 3). tt_ring_zip:
** stitch ring A (na vertices from index a0 of x, counter-clockwise seen
** from the side the rings advance to) to the next ring B (nb vertices from
** b0) by a zipper that always makes the shorter new edge; writes the
** faces, counter-clockwise seen from outside, to f (at most na + nb) and
** returns their count. A ring of one vertex (a pole) makes no face.
*/
#define TT_RING_CHORD 1.15     /* target in-ring chord */
#define TT_RING_CHORD_MIN 1.02 /* least in-ring chord */
#define TT_RING_CHORD_MAX 1.25 /* most in-ring chord, where avoidable */
#define TT_RING_STEP_MIN 1.05  /* least arc-length step between rings */
#define TT_RING_GAP_MIN 1.03   /* least 3D distance between adjacent rings */
int tt_ring_size(double r);
int tt_ring_zip(int *f, const double *x, int a0, int na, int b0, int nb);

#endif
