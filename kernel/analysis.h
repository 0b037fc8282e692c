/*
** analysis.h: what a run is measured by (docs/model.md section 7). Owns the
** topological charge of the director field face by face, the clustering
** of charged faces into defects, and the detection of tubes (cylindrical
** protrusions) with their length, radius and the charges at their tips
** and bases. Everything here reads a tt_sim (positions, topology, the
** geometry caches, the directors) and writes into the caller's arrays;
** nothing is kept between calls, nothing prints.
**
** Charges are counted in half-units (charge2 = 2 x charge), as ints, so
** every sum is exact. A +1 aster or ring defect has charge2 = +2 (it
** usually shows up as two neighbouring +1/2 faces), a -1/2 defect has
** charge2 = -1, and a closed surface of genus 0 carries a total of +4.
*/
#ifndef TT_ANALYSIS_H
#define TT_ANALYSIS_H

#include "sim.h"

/*
** Per-face charge of the nematic director field, from a discrete
** connection whose holonomy around each face is that face's share of the
** Gaussian curvature (Crane, Desbrun & Schroeder 2010; Knoeppel et al.
** 2013). Each vertex v has a chart: its corner angles theta (between
** consecutive ring edges) rescaled by 2 pi / Theta_v, Theta_v their sum,
** so that the ring edges sit at chart angles phi_vk from 0 (ring edge 0)
** around to 2 pi. A director's chart angle u_v maps its angle about N_v
** (from the tangent projection of ring edge 0) sector by sector onto the
** chart, the projected ring edges onto their phi, symmetrized so n and
** -n give the same line (the projected angle itself where the projected
** ring folds over). Along edge i -> j the transport rho_ij = phi_ji + pi
** - phi_ij takes chart angle a at i to a + rho_ij at j; its holonomy
** around a face is, modulo 2 pi, Omega_f = sum over the face's corners
** of theta (2 pi - Theta_v) / Theta_v: the angle defects of the vertices
** shared among their faces in proportion to the corner angles, summing
** to 2 pi chi = 4 pi over the surface. Angles run counter-clockwise
** about the outward normals, so an aster is positive.
**
** The charge of face f is (sum over its edges of the nematic difference
** u_j - u_i - rho_ij wrapped into [-pi/2, pi/2), plus Omega_f, not
** wrapped) / 2 pi. The wraps are counted as integers: each edge is
** taken once, i -> j along its even half-edge, with k_e half-turns, and
** negated against it; then
**   q[f] = sum over f's half-edges of +-k_e + 2 (w_f + r_f - 2),
** w_f the number of f's corners where a chart wraps (the corner after a
** vertex's last ring edge), r_f the number of f's half-edges against
** their edge. The edge terms cancel in pairs, every vertex wraps once
** and every edge is reversed once, so the total is 2 (V + E - 2 F) = +4
** (charge 2) exactly, on every closed triangulation of genus 0 and for
** every field; |q[f]| <= 1 wherever |Omega_f| < pi / 2 (the three
** wrapped differences stay within 3 pi / 2), as on every mesh and frame
** in the tests but the regular tetrahedron (Omega_f = pi: a face can
** carry +2 there, the total staying +4).
**
** q: nf entries (caller's), 2 x each face's charge; *total (may be
** NULL) gets their sum. Returns TT_EINVAL without directors, TT_EGEOM
** for a degenerate corner or an edge along its vertex normal (q is then
** unspecified), TT_ENOMEM. Uses the sim's cached normals: they are
** current between moves.
*/
int tt_face_charges(const tt_sim *s, signed char *q, int *total);

/* a defect: a cluster of charged faces */
/* tt_defect and TT_DEFECT_LINK: the public header */

/*
** Cluster the charged faces (q from tt_face_charges): two faces with
** nonzero charge whose centroids are at most link apart are in the same
** defect (union-find). Every cluster is reported, neutral ones (a
** +1/2, -1/2 pair) included; clusters come in the order of their
** lowest-numbered face. *n gets the number of clusters; the first
** min(*n, max) are written to out (out may be NULL when max is 0).
** TT_EINVAL unless link > 0 and max >= 0, TT_ENOMEM.
*/
int tt_defects(const tt_sim *s, const signed char *q, double link, tt_defect *out, int max, int *n);

/* options of the tube detector; tt_tube_defaults fills them */
/* tt_tube_opts: the public header */

void tt_tube_defaults(tt_tube_opts *o);

/* a tube */
/* tt_tube: the public header */

/*
** Find the tubes (docs/model.md section 7): elongated protrusions, each with a
** tip, whatever the size of the body they stand on (or none at all).
**
** Candidates. Per vertex the shape operator is smoothed o->smooth times
** over the closed one-ring (each neighbour's operator rotated by the
** minimal rotation taking its normal onto the vertex's, so cylinders and
** spheres are left exact), and its principal curvatures c1 >= c2 are
** taken in the vertex's tangent plane. Seeds have c1 > seed c_ref and
** |c2| < aniso c1; a component is a connected set (over edges) of
** vertices with c1 > grow c_ref holding a seed (hysteresis: cylinders
** seed, the umbilic tip and the neck join through the lower threshold).
** The rest of the surface falls into connected sets; the largest stays
** rest, and any other set enclosed by a single component with at most a
** quarter of its vertices is a hole and joins it.
**
** Branches. Geodesic distance from the base of each component (its
** vertices next to the rest; the component's flattest vertex when it
** touches none, as when the whole surface is tubular): Dijkstra over
** one- and two-ring neighbours within the component, weighted by chord
** length (12 directions on a regular lattice: at most 3.5% long, where
** edges alone give up to 15%). Vertices are then taken from the farthest
** down, each joining the branch of its already-taken neighbours; a
** vertex with none starts a branch (a tip). Where two branches meet, the
** one whose tip is lower ends there when its tip stands at least
** o->branch / c_ref above the junction (a side tube, branching off the
** other), else it is a bump and joins the other. Each branch that ends,
** and the one that reaches the base, is a tube. A merged network of
** tubes thus splits into its arms, however little of the surface is
** left as body.
**
** Measures, per tube. Its base ring is its vertices next to the rest or
** to the tube it branches off (the flattest vertex for a base-less main
** branch); distance is measured again within the tube from there (same
** Dijkstra). length is the largest distance, the tip the vertex that has
** it. Two radii, over the band of distances from max(0.3 length, 1.5
** radius_c1) (clear of the neck) to length - 1.7 radius_c1 (clear of the
** tip's cap, a quarter circle of 1.57 radii):
**   radius     circumference / 2 pi: the band is cut in bins of about
**              1 a0, each bin's area is the exact area of the piecewise
**              linear distance field between its levels, and the median
**              bin's area over its width is the circumference. It is the
**              mean radius of the cross-section; a flattened (elliptic)
**              tube has it above radius_c1.
**   radius_c1  1 / the mean smoothed c1 over the band (iterated with the
**              band three times): the radius of curvature across the
**              tube, what c_perp acts on. On a coarse cylinder (a few
**              vertices around) the discrete shape operator runs a little
**              high: built tubes of radius 1, 1.25, 1.5 with 9 vertices
**              around give radius_c1 13%, 6%, 5% above the radius.
** When the band is shorter than 1 a0 both are 1 / the mean c1 over the
** whole tube. Tubes with fewer than min_nv vertices, no base, or length
** < min_aspect radius are dropped. Charges: the sums of d[].charge2 (nd
** defects; d may be NULL when nd is 0) within reach x radius of the
** tip, and of the base centroid (a short tube may count a defect at
** both).
**
** Tubes come longest first. *n gets their number; the first min(*n, max)
** go to out. vtube (nv, may be NULL) gets each vertex's tube index in
** that order, or -1. TT_EINVAL for bad options (c_ref, grow or aniso not
** positive, seed below grow, smooth outside [0, 100], negative reach,
** min_aspect or branch) or arguments, TT_ENOMEM.
*/
int tt_tubes(const tt_sim *s, const tt_tube_opts *o, const tt_defect *d, int nd, tt_tube *out,
             int max, int *n, int *vtube);

#endif
