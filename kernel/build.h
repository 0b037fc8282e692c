/*
** build.h: mesh builders. The geodesic icosphere, the hydra body plan
** and a sphere with grafted tubes of known size (for the tube tests)
** (docs/model.md section 6). Every builder returns a mesh that passes
** tt_mesh_check with geometry on: every tether in [1, sqrt 3), every vertex
** pair at distance >= 1, degrees in [3, 9], no folded hinge.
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

/* Options of the sphere with grafted tubes; tt_graft_defaults fills them. */
#define TT_GRAFT_K_MAX 12
typedef struct tt_graft_opts {
  double radius;       /* body sphere radius, a0, in [4, 200] (default 10;
                          the nearest icosphere is used: body_radius) */
  int k;               /* number of tubes, 0 .. TT_GRAFT_K_MAX (default 1) */
  double tube_radius;  /* r, a0, in [1, 0.35 radius] (default 2.5) */
  double tube_length;  /* arc length of each tube's profile from its first
                          ring to its tip vertex: flare + cylinder + pi r / 2,
                          a0, at most 1000 (default 12) */
  /* outputs, written by tt_build_tubes */
  double body_radius;              /* radius of the icosphere used */
  double axis[TT_GRAFT_K_MAX][3];  /* unit axis of each tube */
  double base[TT_GRAFT_K_MAX][3];  /* centre of the ring where each tube's
                                      cylinder starts (end of the flare) */
  double rim[TT_GRAFT_K_MAX];      /* mean distance from the axis of the
                                      body's rim ring each tube stands on */
  double flare[TT_GRAFT_K_MAX];    /* arc length of each flare */
  int tip[TT_GRAFT_K_MAX];         /* index of each tube's tip vertex */
} tt_graft_opts;

void tt_graft_defaults(tt_graft_opts *o);

/*
** A sphere with k cylindrical tubes grafted on: test meshes with known
** protrusions. The body is the icosphere whose radius is nearest
** o->radius; tube t stands on icosahedron corner c_t (the order 0, 9, 2,
** 3, 7, 5, ... puts the first three pairwise 116.6 degrees apart; from
** the fourth on, tubes sit on neighbouring corners, 63.4 degrees apart).
** The lattice around c_t is cut out inside its rim: the first ring of
** graph distance from c_t whose vertices all lie at least r + 0.2 from
** the axis (a pentagon). The tube is a surface about the axis: a short
** flare whose first ring follows the rim's smoothed shape just inside
** and above it and turns circular (radius r) within a few rings, a
** cylinder of radius r, and a hemispherical tip closed by one vertex.
** Rings are stitched by the zipper of the body plan. tube_length is
** the arc length of the profile from the first ring to the tip along
** the flare's mean slant: flare + cylinder + pi r / 2; the body's rim
** lies about one a0 below the first ring. Tags: body TT_TAG_NONE, flare
** and cylinder TT_TAG_CYLINDER, tip caps TT_TAG_CAP, tip vertices
** TT_TAG_APEX. TT_EINVAL when an option is out of its range, when the
** cylinder would be shorter than 1 a0 (tube_length below flare + pi r /
** 2 + 1; the flare is 1 to 5 a0) or when two tubes' cut-outs would come
** within one ring of each other (too many or too wide tubes for the
** body); TT_EGEOM if the result fails tt_mesh_check with geometry on
** (the builder tries a few collar settings first; not seen over the
** tested range). On any error *out is NULL and the outputs are
** untouched.
*/
int tt_build_tubes(tt_graft_opts *o, tt_mesh **out);

#endif
