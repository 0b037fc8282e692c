/*
** state.c: what the simulation state knows of itself without the energy
** or the moves (state.h): the list of movable vertices, the total energy
** from the running totals and the enclosed volume.
*/
#include "state.h"

void tt_sim_update_movable(tt_sim *s) {
  if (!s->movable_stale) return;
  s->nmovable = 0;
  for (int w = 0; w < s->m->nv; w++)
    if (!s->pinned[w]) s->movable[s->nmovable++] = w;
  s->movable_stale = 0;
}

double tt_sim_energy(const tt_sim *s) {
  double e = 0;
  for (int k = 0; k < TT_NENERGY; k++) e += s->e[k];
  return e;
}

double tt_sim_volume(const tt_sim *s) {
  if (s->terms & (TT_TERM_VOLUME | TT_TERM_PRESSURE)) return s->volume;
  return tt_geom_volume(s->m);
}
