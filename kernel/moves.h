/*
** moves.h: the Monte Carlo moves of docs/model.md section 4 and the sweep.
** Each move updates positions, topology, directors, geometry caches and
** energy caches in place, computes the energy change from the pieces it
** touched, and either keeps the result (Metropolis, min(1, exp(-beta dE)))
** or restores every touched value bit for bit from an undo record.
**
** A sweep is weight[SHIFT] * N shift attempts, weight[ROTATE] * N
** rotation attempts (only with directors) and weight[FLIP] * N_L flip
** attempts (N_L = number of edges), interleaved in a fixed even pattern:
** at each step the kind whose share of its quota is furthest behind goes
** next (shift, rotate, flip on ties), so the default mix reads shift,
** rotate, flip, flip, flip, shift, ...
*/
#ifndef TT_MOVES_H
#define TT_MOVES_H

#include "state.h"

/* why a move was refused (>= 0 means accepted: TT_ACCEPT) */
enum {
  TT_ACCEPT = 0,
  TT_REJ_ENERGY,
  TT_REJ_PINNED,
  TT_REJ_TETHER,
  TT_REJ_BEAD,
  TT_REJ_HINGE,
  TT_REJ_DEGREE,
  TT_REJ_EXISTS,
  TT_REJ_REGION /* split sweep: it would leave its half's side */
};

/*
** Propose moving vertex v to y / rotating its director by angle ang /
** flipping edge e. With force nonzero the energy test is skipped (the
** hard constraints still apply). *de (may be NULL) receives the energy
** change of an accepted move. Returns TT_ACCEPT or a TT_REJ_* reason.
** These do not touch the move counters; the sweep does.
*/
int tt_move_shift(tt_sim *s, int v, const double y[3], int force, double *de);
int tt_move_rotate(tt_sim *s, int v, double ang, int force, double *de);
int tt_move_flip(tt_sim *s, int e, int force, double *de);

/* the second thread of split sweeps (tt_sim_set_threads; moves.c) */
int tt_split_new(tt_sim *s, tt_split **out);
void tt_split_free(tt_split *p);
size_t tt_split_bytes(const tt_split *p);
tt_cells *tt_split_cells(tt_split *p);

/* one sweep with random proposals from the sim's generator (split in two
** halves running at once with two threads: see moves.c) */
void tt_sweep(tt_sim *s);

#endif
