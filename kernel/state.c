/*
** state.c: what the simulation state knows of itself without the energy
** or the moves (state.h): the list of movable vertices, the total energy
** from the running totals and the enclosed volume, and the message of its
** last refusal.
*/
#include "state.h"

#include <stdarg.h>
#include <stdio.h>

void tt_sim_update_movable(tt_sim *s) {
  if (!s->movable_stale) return;
  s->nmovable = 0;
  for (int w = 0; w < s->m->nv; w++)
    if (!s->pinned[w]) s->movable[s->nmovable++] = w;
  s->movable_stale = 0;
}

int tt_sim_refuse(tt_sim *s, int st, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(s->errmsg, sizeof s->errmsg, fmt, ap);
  va_end(ap);
  return st;
}

const char *tt_sim_errmsg(const tt_sim *s) { return s->errmsg; }

double tt_sim_energy(const tt_sim *s) {
  double e = 0;
  for (int k = 0; k < TT_NENERGY; k++) e += s->e[k];
  return e;
}

double tt_sim_volume(const tt_sim *s) {
  if (s->terms & (TT_TERM_VOLUME | TT_TERM_PRESSURE)) return s->volume;
  return tt_geom_volume(s->m);
}
