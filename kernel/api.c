/*
** api.c: the thin accessors and setters of the public header
** (tentacle/tentacle.h) over the kernel's private structs: sizes, views,
** per-vertex queries and parameters with the kernel's invariants, global
** coefficients, move weights and counters, and the activity's parameters
** and state. Nothing here computes physics beyond what it calls.
*/
#include "activity.h"
#include "geometry.h"
#include "mesh.h"
#include "sim.h"
#include "status.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <string.h>

#define API_PI 3.14159265358979323846

/* ---------------------------------------------------------------- */
/* sizes, views, per-vertex queries                                  */

int tt_sim_nv(const tt_sim *s) { return s->m->nv; }
int tt_sim_ne(const tt_sim *s) { return s->m->ne; }
int tt_sim_nf(const tt_sim *s) { return s->m->nf; }
const tt_mesh *tt_sim_mesh(const tt_sim *s) { return s->m; }
const double *tt_sim_positions(const tt_sim *s) { return s->m->x; }
const double *tt_sim_directors(const tt_sim *s) { return s->dir; }
const double *tt_sim_frozen(const tt_sim *s) { return s->dir ? s->pin_dir : NULL; }

void tt_sim_faces(const tt_sim *s, int *faces) { tt_mesh_faces(s->m, faces); }

int tt_sim_neighbours(const tt_sim *s, int v, int *nb) { return tt_mesh_ring(s->m, v, nb); }

int tt_sim_check(const tt_sim *s, char *msg, size_t msglen) {
  return tt_mesh_check(s->m, 1, msg, msglen);
}

int tt_sim_tag(const tt_sim *s, int v) { return s->m->tag[v]; }
int tt_sim_label(const tt_sim *s, int v) { return s->label[v]; }
int tt_sim_degree(const tt_sim *s, int v) { return s->m->deg[v]; }
int tt_sim_pinned(const tt_sim *s, int v) { return s->pinned[v]; }
int tt_sim_held(const tt_sim *s, int v) { return s->held[v]; }

double tt_sim_normal(const tt_sim *s, int v, double n[3]) {
  const double *r = s->g.vn + TT_VN * TT_IX(v);
  n[0] = r[0];
  n[1] = r[1];
  n[2] = r[2];
  return r[3];
}

double tt_sim_mean_curvature(const tt_sim *s, int v) { return 0.5 * tt_geom_2h(&s->g, s->m, v); }

void tt_sim_curvatures(const tt_sim *s, int v, double *c1, double *c2, double *h, double *k) {
  double a, b, c, d;
  tt_geom_principal(&s->g, s->m, v, &a, &b, NULL, NULL, &c, &d);
  if (c1) *c1 = a;
  if (c2) *c2 = b;
  if (h) *h = c;
  if (k) *k = d;
}

void tt_sim_curvature_along(const tt_sim *s, int v, const double d[3], double *h2, double *hpar) {
  tt_geom_2h_par(&s->g, s->m, v, d, h2, hpar);
}

unsigned tt_sim_terms(const tt_sim *s) { return s->terms; }

long long tt_sim_sweep_count(const tt_sim *s) { return s->sweeps; }

void tt_sim_energies(const tt_sim *s, double e[TT_NENERGY]) { memcpy(e, s->e, sizeof s->e); }

double tt_sim_area_now(const tt_sim *s) { return tt_geom_area(&s->g, s->m); }
double tt_sim_volume_now(const tt_sim *s) { return tt_geom_volume(s->m); }

/* ---------------------------------------------------------------- */
/* global coefficients, weights, counters                            */

void tt_sim_get_globals(const tt_sim *s, tt_sim_globals *g) {
  g->eps_ll = s->eps_ll;
  g->beta = s->beta;
  g->kv = s->kv;
  g->v0 = s->v0;
  g->dp = s->dp;
  g->sigma = s->sigma;
  g->sigma_phi = s->sigma_phi;
}

int tt_sim_set_globals(tt_sim *s, const tt_sim_globals *g) {
  if (!isfinite(g->eps_ll))
    return tt_sim_refuse(s, TT_EINVAL, "eps_ll must be finite, got %g", g->eps_ll);
  if (!(g->beta > 0) || !isfinite(g->beta)) /* beta = inf: 0 x inf in the acceptance */
    return tt_sim_refuse(s, TT_EINVAL, "beta must be in (0, inf), got %g", g->beta);
  if (!(g->kv >= 0) || !isfinite(g->kv))
    return tt_sim_refuse(s, TT_EINVAL, "kv must be in [0, inf), got %g", g->kv);
  /* a target volume is positive (the term divides by it); 0 leaves it
  ** unset while the volume term is off */
  if (!(g->v0 > 0 || (g->v0 == 0 && !(s->terms & TT_TERM_VOLUME))) || !isfinite(g->v0))
    return tt_sim_refuse(s, TT_EINVAL,
                         "v0 must be in (0, inf) (or 0: unset, without the volume term), got %g",
                         g->v0);
  if (!isfinite(g->dp)) return tt_sim_refuse(s, TT_EINVAL, "dp must be finite, got %g", g->dp);
  if (!(g->sigma > 0 && g->sigma <= TT_SIGMA_MAX))
    return tt_sim_refuse(s, TT_EINVAL, "sigma must be in (0, %g], got %g", TT_SIGMA_MAX, g->sigma);
  if (!(g->sigma_phi > 0 && g->sigma_phi <= API_PI))
    return tt_sim_refuse(s, TT_EINVAL, "sigma_phi must be in (0, pi], got %g", g->sigma_phi);
  s->eps_ll = g->eps_ll;
  s->beta = g->beta;
  s->kv = g->kv;
  s->v0 = g->v0;
  s->dp = g->dp;
  s->sigma = g->sigma;
  s->sigma_phi = g->sigma_phi;
  tt_sim_refresh(s);
  return TT_OK;
}

void tt_sim_get_weights(const tt_sim *s, double w[TT_NMOVE]) {
  memcpy(w, s->weight, sizeof s->weight);
}

int tt_sim_set_weights(tt_sim *s, const double w[TT_NMOVE]) {
  static const char *const name[TT_NMOVE] = {"shift", "rotate", "flip"};
  for (int k = 0; k < TT_NMOVE; k++)
    if (!(w[k] >= 0 && w[k] <= TT_WEIGHT_MAX))
      return tt_sim_refuse(s, TT_EINVAL, "the %s weight must be in [0, %d], got %g", name[k],
                           TT_WEIGHT_MAX, w[k]);
  memcpy(s->weight, w, sizeof s->weight);
  return TT_OK;
}

void tt_sim_counters(const tt_sim *s, long long attempts[TT_NMOVE], long long accepted[TT_NMOVE]) {
  memcpy(attempts, s->att, sizeof s->att);
  memcpy(accepted, s->acc, sizeof s->acc);
}

void tt_sim_reset_counters(tt_sim *s) {
  for (int k = 0; k < TT_NMOVE; k++) s->att[k] = s->acc[k] = 0;
}

/* ---------------------------------------------------------------- */
/* per-vertex parameters                                             */

/* the array of parameter p, NULL when it does not exist now */
static double *param_array(const tt_sim *s, int p) {
  switch (p) {
    case TT_PARAM_KAPPA: return s->kappa;
    case TT_PARAM_KPAR: return s->kpar;
    case TT_PARAM_KPERP: return s->kperp;
    case TT_PARAM_CPAR: return s->c_par;
    case TT_PARAM_CPERP: return s->c_perp;
    default: return NULL;
  }
}

int tt_sim_has_param(const tt_sim *s, int p) { return param_array(s, p) != NULL; }

double tt_sim_param(const tt_sim *s, int p, int v) {
  const double *a = param_array(s, p);
  return a ? a[v] : NAN;
}

int tt_sim_set_vertices(tt_sim *s, const unsigned char *in, const tt_vertex_values *p) {
  const unsigned all = TT_SET_PARAM(TT_NPARAM) - 1u;
  const unsigned known = all | TT_SET_LABEL | TT_SET_C_PERP_ON;
  const unsigned aniso = all & ~TT_SET_PARAM(TT_PARAM_KAPPA);
  static const char *const name[TT_NPARAM] = {"kappa", "kpar", "kperp", "c_par", "c_perp"};
  int nv = s->m->nv;
  const tt_activity *a = s->act;
  if (!in || !p) return tt_sim_refuse(s, TT_EINVAL, "no selection or no values");
  if (p->has & ~known)
    return tt_sim_refuse(s, TT_EINVAL, "unknown value bits 0x%x", p->has & ~known);
  for (int i = 0; i < TT_NPARAM; i++) {
    if (!(p->has & TT_SET_PARAM(i))) continue;
    double x = p->value[i];
    if ((TT_SET_PARAM(i) & aniso) && !s->kpar)
      return tt_sim_refuse(s, TT_EINVAL, "%s needs the anisotropic term", name[i]);
    if (i <= TT_PARAM_KPERP && !(x >= 0 && isfinite(x)))
      return tt_sim_refuse(s, TT_EINVAL, "%s must be in [0, inf), got %g", name[i], x);
    if (!isfinite(x)) return tt_sim_refuse(s, TT_EINVAL, "%s must be finite, got %g", name[i], x);
  }
  if (p->has & TT_SET_C_PERP_ON) {
    if (!a) return tt_sim_refuse(s, TT_EINVAL, "c_perp_on needs an activity");
    if (!isfinite(p->c_perp_on))
      return tt_sim_refuse(s, TT_EINVAL, "c_perp_on must be finite, got %g", p->c_perp_on);
  }
  /* an activity-zone vertex's c_perp belongs to the activity */
  if (a && (p->has & TT_SET_PARAM(TT_PARAM_CPERP)))
    for (int v = 0; v < nv; v++)
      if (in[v] && a->member[v])
        return tt_sim_refuse(s, TT_EOWNED, "c_perp of vertex %d belongs to the activity", v);
  double *arr[TT_NPARAM];
  for (int i = 0; i < TT_NPARAM; i++) arr[i] = param_array(s, i);
  for (int v = 0; v < nv; v++) {
    if (!in[v]) continue;
    for (int i = 0; i < TT_NPARAM; i++)
      if (p->has & TT_SET_PARAM(i)) arr[i][v] = p->value[i];
    if (p->has & TT_SET_LABEL) s->label[v] = p->label;
    if (p->has & TT_SET_C_PERP_ON) tt_activity_set_c_perp(s, v, p->c_perp_on);
  }
  tt_sim_refresh(s);
  return TT_OK;
}

/* ---------------------------------------------------------------- */
/* directions                                                        */

int tt_sim_tangent(const tt_sim *s, int v, const double d[3], double out[3]) {
  const double *n = s->g.vn + TT_VN * v;
  double p = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
  double r[3] = {d[0] - p * n[0], d[1] - p * n[1], d[2] - p * n[2]};
  double l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  double dl = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(l > 1e-6 * dl) || !(l > 1e-12)) return TT_EINVAL;
  for (int k = 0; k < 3; k++) out[k] = r[k] / l;
  return TT_OK;
}

void tt_sim_random_tangent(tt_sim *s, int v, double out[3]) {
  for (;;) {
    double r[3];
    gsl_ran_dir_3d(s->rng, &r[0], &r[1], &r[2]);
    if (tt_sim_tangent(s, v, r, out) == TT_OK) return;
  }
}

/* ---------------------------------------------------------------- */
/* activity                                                          */

void tt_activity_get_params(const tt_sim *s, tt_activity_params *p) {
  const tt_activity *a = s->act;
  p->n0plus = a ? a->n0plus : 0;
  p->mu = a ? a->mu : 0;
  p->f_switch = a ? a->f_switch : 0;
  p->local = a ? a->local : 0;
}

/* the refusal of a call that needs an activity on a sim without one */
static int no_activity(tt_sim *s) { return tt_sim_refuse(s, TT_EINVAL, "the sim has no activity"); }

int tt_activity_set_params(tt_sim *s, const tt_activity_params *p) {
  tt_activity *a = s->act;
  if (!a) return no_activity(s);
  return tt_activity_put_params(s, a, p);
}

int tt_activity_size(const tt_sim *s) { return s->act ? s->act->n : 0; }
int tt_activity_nplus(const tt_sim *s) { return s->act ? s->act->nplus : 0; }
int tt_activity_member(const tt_sim *s, int v) { return s->act ? s->act->member[v] : 0; }
int tt_activity_active(const tt_sim *s, int v) { return s->act ? s->act->state[v] : 0; }
const unsigned char *tt_activity_states(const tt_sim *s) { return s->act ? s->act->state : NULL; }
double tt_activity_c_perp(const tt_sim *s, int v) { return s->act ? s->act->c_perp[v] : 0; }

int tt_activity_set_c_perp(tt_sim *s, int v, double c) {
  tt_activity *a = s->act;
  if (!a) return no_activity(s);
  if (v < 0 || v >= a->nv)
    return tt_sim_refuse(s, TT_EINVAL, "vertex %d must be in [0, %d]", v, a->nv - 1);
  if (!isfinite(c)) return tt_sim_refuse(s, TT_EINVAL, "c_perp_on must be finite, got %g", c);
  a->c_perp[v] = c;
  if (a->state[v]) tt_activity_set(s, v, 1);
  return TT_OK;
}

void tt_activity_counters(const tt_sim *s, long long *tries, long long *on, long long *off) {
  const tt_activity *a = s->act;
  *tries = a ? a->tries : 0;
  *on = a ? a->on : 0;
  *off = a ? a->off : 0;
}

void tt_activity_reset_counters(tt_sim *s) {
  if (s->act) s->act->tries = s->act->on = s->act->off = 0;
}

int tt_activity_activate(tt_sim *s, int *pool, int npool, int k) {
  tt_activity *a = s->act;
  if (!a) return no_activity(s);
  if (npool < 0) return tt_sim_refuse(s, TT_EINVAL, "a pool of %d vertices", npool);
  if (k < 0 || k > npool)
    return tt_sim_refuse(
        s, TT_EINVAL, "the vertices to activate must be in [0, %d] (the pool), got %d", npool, k);
  for (int i = 0; i < npool; i++)
    if (pool[i] < 0 || pool[i] >= a->nv || !a->member[pool[i]])
      return tt_sim_refuse(s, TT_EINVAL, "vertex %d of the pool is not in the zone", pool[i]);
  for (int i = 0; i < k; i++) { /* partial Fisher-Yates: a uniform k-subset */
    int j = i + (int)gsl_rng_uniform_int(s->rng, (unsigned long)(npool - i));
    int t = pool[i];
    pool[i] = pool[j];
    pool[j] = t;
    tt_activity_set(s, pool[i], 1);
  }
  return TT_OK;
}
