/*
** build_tubes.h: a sphere with grafted tubes of known size, the test mesh
** of the tube and tentacle tests (test_analysis.c, test_observe.c). It
** passes tt_mesh_check with geometry on like every builder of build.h.
*/
#ifndef TT_BUILD_TUBES_H
#define TT_BUILD_TUBES_H

#include "build.h"

/* Options of the sphere with grafted tubes; tt_graft_defaults fills them. */
#define TT_GRAFT_K_MAX 12
typedef struct tt_graft_opts {
  double radius;      /* body sphere radius, a0, in [4, 200] (default 10;
                          the nearest icosphere is used: body_radius) */
  int k;              /* number of tubes, 0 .. TT_GRAFT_K_MAX (default 1) */
  double tube_radius; /* r, a0, in [1, 0.35 radius] (default 2.5) */
  double tube_length; /* arc length of each tube's profile from its first
                          ring to its tip vertex: flare + cylinder + pi r / 2,
                          a0, at most 1000 (default 12) */
  /* outputs, written by tt_build_tubes */
  double body_radius;             /* radius of the icosphere used */
  double axis[TT_GRAFT_K_MAX][3]; /* unit axis of each tube */
  double base[TT_GRAFT_K_MAX][3]; /* centre of the ring where each tube's
                                      cylinder starts (end of the flare) */
  double rim[TT_GRAFT_K_MAX];     /* mean distance from the axis of the
                                      body's rim ring each tube stands on */
  double flare[TT_GRAFT_K_MAX];   /* arc length of each flare */
  int tip[TT_GRAFT_K_MAX];        /* index of each tube's tip vertex */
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
