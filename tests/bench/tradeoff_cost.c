/*
** tradeoff_cost.c: CPU time per vertex per sweep of the Helfrich and the
** full model (tt_tradeoff; tradeoff.c has the overview).
*/
#define _POSIX_C_SOURCE 200809L
#include "tradeoff.h"

/* 5 timed blocks of blk sweeps, median */
void time_blocks(tt_sim *s, long blk, const char *model, int add) {
  int n = s->m->nv;
  double t[5];
  long long a0[TT_NMOVE], t0[TT_NMOVE];
  bu_time_blocks(s, 5, blk, bu_cpu, t, a0, t0);
  if (add && ncost < MAXROWS) {
    cost_row *r = &cost[ncost++];
    *r = (cost_row){model, n, t[2], t[0], t[4], {0, 0, 0}, s->sigma, s->dir ? s->sigma_phi : NAN};
    for (int k = 0; k < TT_NMOVE; k++) r->acc[k] = bu_rate(s, k, a0, t0);
  }
}

void full_cost(const cfg *c, int nu) {
  double R;
  tt_sim *s = icosphere_sim(nu, 3000 + (unsigned long)nu, &R);
  set_full(s, 1.0);
  bu_tune(s, c->quick ? 3 : 5, 20);
  tt_sim_run(s, c->eq_sweeps / 4, 0, NULL);
  time_blocks(s, c->eq_sweeps / 10 > 0 ? c->eq_sweeps / 10 : 1, "full", 1);
  tt_sim_free(s);
}
