/*
** benchutil.h: what the bench programs share: clocks, a comparator for
** qsort, acceptance rates over an interval, and step tuning.
*/
#ifndef TT_BENCHUTIL_H
#define TT_BENCHUTIL_H

#include "moves.h"
#include "sim.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

/* wall-clock and process CPU seconds */
static inline double bu_wall(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static inline double bu_cpu(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static inline int bu_cmp_d(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* acceptance of move kind k since the counters a0 (accepted), t0 (tried) */
static inline double bu_rate(const tt_sim *s, int k, const long long *a0, const long long *t0) {
  long long t = s->att[k] - t0[k];
  return t ? (double)(s->acc[k] - a0[k]) / (double)t : 0.0;
}

/* nblk timed blocks of sweeps sweeps each into t[] (ns per vertex per
** sweep, by clock: bu_wall or bu_cpu), sorted ascending; the counters at
** the start into a0, t0 (for bu_rate over the blocks) */
static inline void bu_time_blocks(tt_sim *s, int nblk, long sweeps, double (*clock)(void),
                                  double *t, long long *a0, long long *t0) {
  int n = s->m->nv;
  memcpy(a0, s->acc, sizeof(long long) * TT_NMOVE);
  memcpy(t0, s->att, sizeof(long long) * TT_NMOVE);
  for (int r = 0; r < nblk; r++) {
    double t1 = clock();
    tt_sim_run(s, sweeps, 0, NULL);
    t[r] = (clock() - t1) / (double)sweeps / n * 1e9;
  }
  qsort(t, (size_t)nblk, sizeof *t, bu_cmp_d);
}

/* tune sigma towards 50% shift and sigma_phi towards 40% rotation
** acceptance: rounds of `sweeps` sweeps, each scaling the step by the
** ratio of measured to target acceptance */
static inline void bu_tune(tt_sim *s, int rounds, int sweeps) {
  for (int r = 0; r < rounds; r++) {
    long long a0[TT_NMOVE], t0[TT_NMOVE];
    memcpy(a0, s->acc, sizeof a0);
    memcpy(t0, s->att, sizeof t0);
    tt_sim_run(s, sweeps, 0, NULL);
    double as = bu_rate(s, TT_MOVE_SHIFT, a0, t0);
    s->sigma *= as > 0.02 ? as / 0.5 : 0.5;
    if (s->sigma > 0.5) s->sigma = 0.5;
    if (s->dir) {
      double ar = bu_rate(s, TT_MOVE_ROTATE, a0, t0);
      s->sigma_phi *= ar > 0.02 ? ar / 0.4 : 0.5;
      if (s->sigma_phi > 3.14159265358979) s->sigma_phi = 3.14159265358979;
    }
  }
}

#endif
