/*
** sim.h: the life cycle of the simulation state (struct tt_sim, state.h),
** its term switching, pinning, director and thread setters and the
** model's step (a sweep, then the activity's switching), all in sim.c;
** they sit above the energy (energy.c), the moves and sweep (moves.c),
** which see only state.h, and the activity (activity.c).
*/
#ifndef TT_SIM_H
#define TT_SIM_H

#include <stddef.h>

#include "state.h"

size_t tt_sim_bytes(const tt_sim *s);

/* declared in the public header: tt_sim_new, tt_sim_free, tt_sim_set_terms,
** tt_sim_pin, tt_sim_set_director, tt_sim_set_threads, tt_sim_threads,
** tt_sim_run, tt_sim_refresh */

#endif
