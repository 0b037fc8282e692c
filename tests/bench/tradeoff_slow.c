/*
** tradeoff_slow.c: the extreme-value checks too slow for the unit tests
** (tt_tradeoff; tradeoff.c has the overview).
*/
#define _POSIX_C_SOURCE 200809L
#include "tradeoff.h"

#include <stdlib.h>
#include <string.h>

static int all_finite(const tt_sim *s) {
  const tt_mesh *m = s->m;
  size_t nv = (size_t)m->nv, ne = (size_t)m->ne, nf = (size_t)m->nf;
  struct {
    const double *p;
    size_t n;
  } a[] = {{m->x, 3 * nv},
           {s->g.fn, TT_FN * nf},
           {s->g.ed, TT_ED * ne},
           {s->g.vn, TT_VN * nv},
           {s->eb, nv},
           {s->e, TT_NENERGY},
           {s->dir, s->dir ? 3 * nv : 0},
           {s->ea, s->ea ? 2 * nv : 0},
           {s->ell, s->ell ? ne : 0}};
  for (size_t k = 0; k < sizeof a / sizeof a[0]; k++)
    for (size_t i = 0; i < a[k].n; i++)
      if (!isfinite(a[k].p[i])) return 0;
  return 1;
}

void slow_case(const cfg *c, const char *what, int full, int activity) {
  double R;
  tt_sim *s = icosphere_sim(70, 5000 + (unsigned long)(2 * full + activity), &R);
  if (full) set_full(s, 1.0);
  else set_kappa(s, 20.0);
  tt_activity *a = NULL;
  if (activity) {
    int nv = s->m->nv, *zone = malloc(sizeof(int) * (size_t)nv);
    if (!zone) die("slow", TT_ENOMEM);
    for (int v = 0; v < nv; v++) zone[v] = v;
    int st = tt_activity_new(s, zone, nv, NULL, &a);
    free(zone);
    if (st || (st = tt_sim_set_activity(s, a)) || (st = tt_activity_randomize(s, nv / 2)))
      die("activity", st);
    a->n0plus = 0.5 * nv;
  }
  const char *res = "ok";
  char msg[256];
  long long a0[TT_NMOVE], t0[TT_NMOVE];
  memcpy(a0, s->acc, sizeof a0);
  memcpy(t0, s->att, sizeof t0);
  double t1 = bu_cpu();
  for (long i = 0; i < c->slow_sweeps; i++) {
    tt_sim_run(s, 1, 0, NULL);
    if ((i + 1) % 25 == 0 && !all_finite(s)) {
      res = "FAIL: non-finite value";
      break;
    }
  }
  double secs = bu_cpu() - t1, drift = fx_energy_drift(s);
  if (strcmp(res, "ok") == 0) {
    if (!all_finite(s)) res = "FAIL: non-finite value";
    else if (tt_mesh_check(s->m, 1, msg, sizeof msg) != TT_OK) res = "FAIL: tt_mesh_check";
    else if (fx_brute_check(s->m)) res = "FAIL: brute-force check";
    else if (!(drift < 1e-9)) res = "FAIL: energy drift";
  }
  if (nslow < MAXROWS) {
    slow_row *r = &slow[nslow++];
    *r = (slow_row){what, s->m->nv, c->slow_sweeps, secs, drift, {0, 0, 0}, res};
    for (int k = 0; k < TT_NMOVE; k++) {
      r->acc[k] = bu_rate(s, k, a0, t0);
      if (s->att[k] > t0[k] && !(r->acc[k] >= 0 && r->acc[k] <= 1)) r->result = "FAIL: acceptance";
    }
  }
  progress("slow %s: %s", what, res);
  tt_sim_free(s);
}
