/*
** sim.h: the life cycle of the simulation state (struct tt_sim, state.h),
** its term switching, pinning, director and thread setters, all in
** sim.c; they sit above the energy (energy.c) and the moves and sweep
** (moves.c), which see only state.h.
*/
#ifndef TT_SIM_H
#define TT_SIM_H

#include <stddef.h>

#include "state.h"

/* Take ownership of mesh m (also on failure) and build the state around
** it: kappa = 10 on every vertex, no other term, beta = 1, sigma = 0.1,
** sigma_phi = 0.5, weights 1, a gsl_rng_taus2 seeded with seed. The
** mesh must pass tt_mesh_check with geometry on (else TT_EGEOM). */
int tt_sim_new(tt_mesh *m, unsigned long seed, tt_sim **out);
void tt_sim_free(tt_sim *s);
size_t tt_sim_bytes(const tt_sim *s);

/* Switch the terms on (the set given; others off). Turning a nematic term
** on allocates directors (random tangent unit vectors from the sim's
** generator) and the anisotropic parameter arrays (zero); turning all
** nematic terms off frees them. Recomputes every energy. */
int tt_sim_set_terms(tt_sim *s, unsigned terms);
/* Mark vertex v pinned or free. A pinned vertex keeps its position, its
** connectivity (no flip touches it) and, with directors, its frozen
** direction (its current director at the time of pinning). */
int tt_sim_pin(tt_sim *s, int v, int pinned);
/* Set the director of v to the tangent projection of d (renormalized);
** for a pinned vertex d also becomes its frozen direction. TT_EINVAL if
** there are no directors or d is along the normal. Call tt_sim_refresh
** after setting directors. */
int tt_sim_set_director(tt_sim *s, int v, const double d[3]);
/* 1: serial sweeps (the default); 2: each sweep split in two halves that
** run at once on two threads (moves.c: a different, equally exact
** trajectory; sweeps with a volume or pressure term stay serial).
** TT_EINVAL for other counts, TT_ENOMEM if the thread or its cell list
** cannot be made. */
int tt_sim_set_threads(tt_sim *s, int threads);
int tt_sim_threads(const tt_sim *s);
/* After changing per-vertex parameters or global coefficients directly,
** recompute caches and totals (full recomputation). */
void tt_sim_refresh(tt_sim *s);

#endif
