/*
** fixtures.h: test meshes and independent checks shared by the tests.
*/
#ifndef TT_FIXTURES_H
#define TT_FIXTURES_H

#include "mesh.h"
#include "sim.h"

/* A closed flat slab: two parallel hexagonal patches of triangular
** lattice (spacing 1.1, `rings` rings around a centre) at z = 0 and
** z = 1.1, joined at their rims by a band of triangles. *ninner gets
** the number of top vertices whose one-ring lies entirely in z = 1.1. */
int fx_slab(int rings, tt_mesh **out, int *ninner);

/* Brute-force check of every invariant straight from positions and the
** face list (no use of the kernel's checker or caches): each undirected
** edge in exactly two faces with opposite orientations, Euler
** characteristic 2, no duplicate edges, degrees in [3, 9], every tether
** in [1, sqrt 3), every pair of vertices at distance >= 1 (all pairs).
** Returns 0, or 1 after printing the first failure. */
int fx_brute_check(const tt_mesh *m);

/* coefficients set on every vertex by fx_sphere (the nematic ones only
** when a nematic term is on) */
typedef struct fx_coef {
  double kappa, kpar, kperp, c_perp, eps_ll;
} fx_coef;

/* icosphere of frequency nu with the given terms switched on (random
** directors from the sim's generator) and coefficients c on every vertex */
int fx_sphere(int nu, unsigned long seed, unsigned terms, fx_coef c, tt_sim **out);

/* relative difference of running total and full recomputation */
double fx_energy_drift(const tt_sim *s);

/* canonical face list (each face rotated to start at its least vertex,
** then sorted) into f (3 nf ints) */
void fx_canonical_faces(const tt_mesh *m, int *f);


/* a copy of every array of the state (positions, topology, caches,
** directors, energies) for bit-for-bit comparisons */
typedef struct fx_snap {
  size_t n;
  unsigned char *bytes;
} fx_snap;
int fx_snapshot(const tt_sim *s, fx_snap *out);
/* byte offset of the first difference from the snapshot, or -1 */
long fx_snap_diff(const tt_sim *s, const fx_snap *snap);
void fx_snap_free(fx_snap *snap);
#endif
