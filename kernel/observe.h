/*
** observe.h: the tentacle observables built on analysis.h (docs/
** observables.md). Owns the body axis from a stiff part of the body, the
** per-tube measures that need a body frame or the face charges (base
** position as polar angle and azimuth, the charge of the tube's region,
** the director's angle to the tube's local axis), the net charge near a
** point, and the connected clusters of a vertex set (the active
** vertices). Everything reads a tt_sim or a tt_mesh and writes into the
** caller's arrays; nothing is kept between calls, nothing prints.
** Charges are in half-units, as in analysis.h.
*/
#ifndef TT_OBSERVE_H
#define TT_OBSERVE_H

#include "analysis.h"
#include "sim.h"

/*
** The body axis from a stiff part of the body: the vertices with in[v]
** nonzero (e.g. the foot of the body plan). *origin gets their centroid;
** *axis the unit vector along minus the sum of the area vectors (area x
** outward normal) of the faces whose three vertices are all in the set:
** for the flat foot disc of the body plan that is +z, from the foot into
** the body, and it turns with the foot when the body rotates. TT_EINVAL
** when the set holds no face or its area vectors cancel (a closed or
** symmetric set has no direction).
*/
int tt_obs_axis(const tt_sim *s, const unsigned char *in, double origin[3], double axis[3]);

/* the frame angles are measured in */
/* tt_obs_frame: the public header */

/*
** Fill f from a centre and an axis (need not be unit): ref is the x axis
** made normal to the axis (the y axis when the axis is within 0.1 rad of
** x). TT_EINVAL for a zero or non-finite axis.
*/
int tt_obs_frame_set(tt_obs_frame *f, const double centre[3], const double axis[3]);

/* polar angle of x - centre from the axis in [0, pi], azimuth about it in
** [0, 2 pi) (0 for a point on the axis) */
void tt_obs_angles(const tt_obs_frame *f, const double x[3], double *polar, double *azimuth);

/* what tt_obs_tubes adds to a tube */
/* tt_obs_tube: the public header */

/*
** The observables of tubes t[0..n-1] found by tt_tubes (with vtube, the
** vertices' tube indices it wrote, in the same order) in the frame f.
** Base angles: tt_obs_angles of t[i].base. The region of tube i is every
** face with a vertex in the tube, plus every face whose centroid lies
** within reach x t[i].radius of t[i].base and that has no vertex in
** another tube; its charge is the sum of q over those faces (a tube with
** a +1 tip and two -1/2 defects at its neck has 0). A face with vertices
** in two tubes, or near the bases of two, counts for the lower-numbered
** one. q (face charges from
** tt_face_charges) may be NULL: charges 0, region_faces still counted.
** Local axis: the distance from the tube's base ring (its vertices with
** a neighbour outside the tube) over one- and two-ring neighbours within
** the tube (as in tt_tubes); at each vertex the area-weighted mean
** gradient of that distance over its faces within the tube, averaged
** once more over the vertex's one-ring within the tube and projected
** onto the tangent plane, is the local axis (it points from the base to
** the tip, along the tube even where it bends). Band: the vertices with
** distance in [max(0.3 L, 1.5 rc), L - 1.7 rc] (L length, rc radius_c1:
** clear of neck and tip cap, as tt_tubes' radius band), or in [0, L -
** rc] when that band is empty. dir_angle: the median over the band of
** acos |n . axis| (n the director). TT_EINVAL for bad arguments (n < 0,
** t or vtube or f NULL with n > 0, reach negative), TT_ENOMEM.
*/
int tt_obs_tubes(const tt_sim *s, const signed char *q, const tt_tube *t, int n, const int *vtube,
                 const tt_obs_frame *f, double reach, tt_obs_tube *out);

/*
** *charge2 = the sum of q over the faces whose centroid is within radius
** of x (half-units); *nfaces (may be NULL) their number. TT_EINVAL for a
** negative radius.
*/
int tt_obs_charge_near(const tt_mesh *m, const signed char *q, const double x[3], double radius,
                       int *charge2, int *nfaces);

/*
** Connected components (over edges) of the vertices with on[v] nonzero.
** *n gets their number; the first min(*n, max) sizes go to size, largest
** first. vcl (nv, may be NULL) gets each vertex's cluster index in that
** order (ties by lowest vertex), -1 off the set. TT_EINVAL for max < 0
** or size NULL with max > 0, TT_ENOMEM.
*/
int tt_obs_clusters(const tt_mesh *m, const unsigned char *on, int *size, int max, int *n,
                    int *vcl);

#endif
