/*
** activity.c: the non-equilibrium '+'/'-' switching of docs/model.md section 5
** (contract in activity.h). The zone is an index list plus per-vertex
** member and state bytes, so N+ is kept exact by counting every switch.
** A switch rewrites c_perp of one vertex and recomputes that vertex's
** energy with the sim's vertex kernel, so the perp energy cache and its
** running total stay equal to a full recomputation. The rates ignore the
** energy on purpose.
*/
#include "activity.h"
#include "energy.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double tt_activity_logistic(double x) {
  if (x > 0) { /* e^-x <= 1: no overflow; exactly 0 once e^-x underflows */
    double e = exp(-x);
    return e / (1.0 + e);
  }
  return 1.0 / (1.0 + exp(x)); /* x <= 0 (NaN falls here and stays NaN) */
}

void tt_activity_free(tt_activity *a) {
  if (!a) return;
  free(a->zone);
  free(a->member);
  free(a->state);
  free(a->c_perp);
  free(a);
}

/* c_perp of v becomes c and its vertex energies are recomputed */
static void set_c_perp(tt_sim *s, int v, double c) {
  s->c_perp[v] = c;
  double e[3];
  tt_energy_vertex(s, v, e);
  s->e[TT_E_PERP] += e[2] - s->ea[2 * v + 1];
  s->ea[2 * v + 1] = e[2];
}

/* TT_OK if zone holds n distinct indices of s's mesh, else the refusal
** naming what is wrong; mark (nv bytes, zeroed by the caller) gets 1 for
** each */
static int check_zone(tt_sim *s, const int *zone, int n, unsigned char *mark) {
  int nv = s->m->nv;
  if (!zone || n <= 0 || n > nv)
    return tt_sim_refuse(s, TT_EINVAL, "the zone must hold [1, %d] vertices, got %d", nv, n);
  for (int i = 0; i < n; i++) {
    int v = zone[i];
    if (v < 0 || v >= nv)
      return tt_sim_refuse(s, TT_EINVAL, "zone vertex %d must be in [0, %d]", v, nv - 1);
    if (mark[v]) return tt_sim_refuse(s, TT_EINVAL, "zone vertex %d is given twice", v);
    mark[v] = 1;
  }
  return TT_OK;
}

int tt_activity_put_params(tt_sim *s, tt_activity *a, const tt_activity_params *p) {
  if (!(p->n0plus >= 0 && p->n0plus <= a->n))
    return tt_sim_refuse(s, TT_EINVAL, "n0plus must be in [0, %d], got %g", a->n, p->n0plus);
  if (!(p->mu >= 0) || !isfinite(p->mu))
    return tt_sim_refuse(s, TT_EINVAL, "mu must be in [0, inf), got %g", p->mu);
  if (!(p->f_switch >= 0 && p->f_switch <= 1))
    return tt_sim_refuse(s, TT_EINVAL, "f_switch must be in [0, 1], got %g", p->f_switch);
  if (p->local != 0 && p->local != 1)
    return tt_sim_refuse(s, TT_EINVAL, "local must be 0 or 1, got %d", p->local);
  a->n0plus = p->n0plus;
  a->mu = p->mu;
  a->f_switch = p->f_switch;
  a->local = p->local;
  return TT_OK;
}

int tt_activity_new(tt_sim *s, const int *zone, int n, const tt_activity_params *p,
                    tt_activity **out) {
  *out = NULL;
  if (!(s->terms & TT_TERM_ANISO) || !s->c_perp || !s->ea)
    return tt_sim_refuse(s, TT_EINVAL, "the activity needs the anisotropic term");
  int nv = s->m->nv;
  tt_activity *a = calloc(1, sizeof *a);
  if (!a) return tt_sim_refuse(s, TT_ENOMEM, "no memory for the activity");
  a->nv = nv;
  a->member = calloc((size_t)nv, 1);
  a->state = calloc((size_t)nv, 1);
  a->c_perp = malloc(sizeof(double) * (size_t)nv);
  a->zone = malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
  if (!a->member || !a->state || !a->c_perp || !a->zone) {
    tt_activity_free(a);
    return tt_sim_refuse(s, TT_ENOMEM, "no memory for the activity");
  }
  if (check_zone(s, zone, n, a->member) != TT_OK) {
    tt_activity_free(a);
    return TT_EINVAL;
  }
  memcpy(a->zone, zone, sizeof(int) * (size_t)n);
  a->n = n;
  for (int v = 0; v < nv; v++) a->c_perp[v] = 1.0;
  a->nplus = 0;
  a->n0plus = 0;
  a->mu = 10.0 / n;
  a->f_switch = 0.1;
  a->local = 1;
  if (p && tt_activity_put_params(s, a, p) != TT_OK) {
    tt_activity_free(a);
    return TT_EINVAL;
  }
  *out = a;
  return TT_OK;
}

/* zone vertex v of a (s's activity) active or inactive */
static void set_state(tt_activity *a, tt_sim *s, int v, int active) {
  unsigned char want = active != 0;
  if (a->state[v] != want) {
    a->state[v] = want;
    a->nplus += want ? 1 : -1;
  }
  set_c_perp(s, v, want ? a->c_perp[v] : 0.0);
}

int tt_sim_set_activity(tt_sim *s, tt_activity *a) {
  if (a && (a->nv != s->m->nv || !(s->terms & TT_TERM_ANISO))) {
    int nv = a->nv;
    tt_activity_free(a);
    if (nv != s->m->nv)
      return tt_sim_refuse(s, TT_EINVAL, "the activity is for %d vertices, the sim has %d", nv,
                           s->m->nv);
    return tt_sim_refuse(s, TT_EINVAL, "the activity needs the anisotropic term");
  }
  if (a)
    for (int i = 0; i < a->n; i++) set_c_perp(s, a->zone[i], 0.0);
  tt_activity *old = s->act;
  if (old) /* the old zone's vertices outside the new one become inactive */
    for (int i = 0; i < old->n; i++) {
      int v = old->zone[i];
      if (!a || !a->member[v]) set_state(old, s, v, 0);
    }
  tt_activity_free(old);
  s->act = a;
  return TT_OK;
}

int tt_activity_set(tt_sim *s, int v, int active) {
  tt_activity *a = s->act;
  if (!a) return tt_sim_refuse(s, TT_EINVAL, "the sim has no activity");
  if (v < 0 || v >= a->nv || !a->member[v])
    return tt_sim_refuse(s, TT_EINVAL, "vertex %d is not in the activity zone", v);
  set_state(a, s, v, active);
  return TT_OK;
}

int tt_activity_randomize(tt_sim *s, int k) {
  tt_activity *a = s->act;
  if (!a) return tt_sim_refuse(s, TT_EINVAL, "the sim has no activity");
  if (k < 0 || k > a->n)
    return tt_sim_refuse(s, TT_EINVAL, "the active count must be in [0, %d], got %d", a->n, k);
  int *pick = malloc(sizeof(int) * (size_t)a->n);
  if (!pick) return tt_sim_refuse(s, TT_ENOMEM, "no memory for the draw");
  memcpy(pick, a->zone, sizeof(int) * (size_t)a->n);
  /* partial Fisher-Yates: the first k entries are a uniform k-subset */
  for (int i = 0; i < k; i++) {
    int j = i + (int)gsl_rng_uniform_int(s->rng, (unsigned long)(a->n - i));
    int t = pick[i];
    pick[i] = pick[j];
    pick[j] = t;
  }
  for (int i = 0; i < a->n; i++) set_state(a, s, pick[i], i < k);
  free(pick);
  return TT_OK;
}

int tt_activity_set_zone(tt_sim *s, const int *zone, int n) {
  tt_activity *a = s->act;
  if (!a) return tt_sim_refuse(s, TT_EINVAL, "the sim has no activity");
  unsigned char *mark = calloc((size_t)a->nv, 1);
  int *z = malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
  if (!mark || !z) {
    free(mark);
    free(z);
    return tt_sim_refuse(s, TT_ENOMEM, "no memory for the zone");
  }
  if (check_zone(s, zone, n, mark) != TT_OK) {
    free(mark);
    free(z);
    return TT_EINVAL;
  }
  memcpy(z, zone, sizeof(int) * (size_t)n);
  for (int i = 0; i < a->n; i++) { /* leavers become inactive, c_perp 0 */
    int v = a->zone[i];
    if (mark[v]) continue;
    if (a->state[v]) a->nplus--;
    a->state[v] = 0;
    set_c_perp(s, v, 0.0);
  }
  for (int i = 0; i < n; i++) { /* joiners start inactive */
    int v = z[i];
    if (a->member[v]) continue;
    a->state[v] = 0;
    set_c_perp(s, v, 0.0);
  }
  free(a->member);
  free(a->zone);
  a->member = mark;
  a->zone = z;
  a->n = n;
  return TT_OK;
}

/* n+ and n of vertex v */
static void neighbours(const tt_activity *a, const tt_sim *s, int v, int *np, int *nn) {
  const tt_mesh *m = s->m;
  const int *r = TT_RING(m, v);
  int d = m->deg[v], c = 0;
  for (int k = 0; k < d; k++) c += a->state[m->he_to[r[k]]];
  *np = c;
  *nn = d;
}

/* mu (A - A0) */
static double drive(const tt_activity *a) {
  double A = 2.0 * a->nplus - a->n, A0 = 2.0 * a->n0plus - a->n;
  return a->mu * (A - A0);
}

/* P(-+) and P(+-) of zone vertex v of a */
static double p_on(const tt_activity *a, const tt_sim *s, int v) {
  double p = (double)a->nplus / a->n * tt_activity_logistic(drive(a));
  if (a->local) {
    int np, nn;
    neighbours(a, s, v, &np, &nn);
    p *= (double)np / nn;
  }
  return p;
}

static double p_off(const tt_activity *a, const tt_sim *s, int v) {
  double p = (double)(a->n - a->nplus) / a->n * tt_activity_logistic(-drive(a));
  if (a->local) {
    int np, nn;
    neighbours(a, s, v, &np, &nn);
    p *= (double)(nn - np) / nn;
  }
  return p;
}

double tt_activity_p_on(const tt_sim *s, int v) {
  const tt_activity *a = s->act;
  return a && v >= 0 && v < a->nv && a->member[v] ? p_on(a, s, v) : 0.0;
}

double tt_activity_p_off(const tt_sim *s, int v) {
  const tt_activity *a = s->act;
  return a && v >= 0 && v < a->nv && a->member[v] ? p_off(a, s, v) : 0.0;
}

void tt_activity_step(tt_sim *s) {
  tt_activity *a = s->act;
  if (!a) return;
  double q = a->f_switch * a->n;
  long tries = q > 0 ? (long)(q + 0.5) : 0;
  for (long i = 0; i < tries; i++) {
    int v = a->zone[gsl_rng_uniform_int(s->rng, (unsigned long)a->n)];
    int on = a->state[v];
    double p = on ? p_off(a, s, v) : p_on(a, s, v);
    a->tries++;
    if (gsl_rng_uniform(s->rng) < p) {
      set_state(a, s, v, !on);
      if (on) a->off++;
      else a->on++;
    }
  }
}
