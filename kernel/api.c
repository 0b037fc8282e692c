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

long long tt_sim_sweeps(const tt_sim *s) { return s->sweeps; }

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
  if (!isfinite(g->eps_ll) || !(g->beta > 0) || !(g->kv >= 0) || !isfinite(g->kv) ||
      !(g->v0 >= 0) || !isfinite(g->v0) || !isfinite(g->dp) || !(g->sigma > 0 && g->sigma <= 1) ||
      !(g->sigma_phi > 0 && g->sigma_phi <= API_PI))
    return TT_EINVAL;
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
  for (int k = 0; k < TT_NMOVE; k++)
    if (!(w[k] >= 0 && w[k] <= 100)) return TT_EINVAL;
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

int tt_sim_set_vertices(tt_sim *s, tt_activity *a, const unsigned char *in,
                        const tt_vertex_values *p) {
  const unsigned all = TT_SET_PARAM(TT_NPARAM) - 1u;
  const unsigned known = all | TT_SET_LABEL | TT_SET_C_PERP_ON;
  const unsigned aniso = all & ~TT_SET_PARAM(TT_PARAM_KAPPA);
  int nv = s->m->nv;
  if (!in || !p || (p->has & ~known)) return TT_EINVAL;
  if ((p->has & aniso) && !s->kpar) return TT_EINVAL;
  if (a && a->nv != nv) return TT_EINVAL;
  for (int i = 0; i < TT_NPARAM; i++) {
    if (!(p->has & TT_SET_PARAM(i))) continue;
    double x = p->value[i];
    if (!isfinite(x) || (i <= TT_PARAM_KPERP && x < 0)) return TT_EINVAL;
  }
  if (p->has & TT_SET_C_PERP_ON)
    if (!a || !isfinite(p->c_perp_on)) return TT_EINVAL;
  /* an activity-zone vertex's c_perp belongs to the activity */
  if (a && (p->has & TT_SET_PARAM(TT_PARAM_CPERP)))
    for (int v = 0; v < nv; v++)
      if (in[v] && a->member[v]) return TT_EOWNED;
  double *arr[TT_NPARAM];
  for (int i = 0; i < TT_NPARAM; i++) arr[i] = param_array(s, i);
  for (int v = 0; v < nv; v++) {
    if (!in[v]) continue;
    for (int i = 0; i < TT_NPARAM; i++)
      if (p->has & TT_SET_PARAM(i)) arr[i][v] = p->value[i];
    if (p->has & TT_SET_LABEL) s->label[v] = p->label;
    if (p->has & TT_SET_C_PERP_ON) tt_activity_set_c_perp(a, s, v, p->c_perp_on);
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

void tt_activity_get_params(const tt_activity *a, tt_activity_params *p) {
  p->n0plus = a->n0plus;
  p->mu = a->mu;
  p->f_switch = a->f_switch;
  p->local = a->local;
}

int tt_activity_set_params(tt_activity *a, const tt_activity_params *p) {
  if (!(p->n0plus >= 0 && p->n0plus <= a->n) || !(p->mu >= 0) || !isfinite(p->mu) ||
      !(p->f_switch >= 0 && p->f_switch <= 1) || (p->local != 0 && p->local != 1))
    return TT_EINVAL;
  a->n0plus = p->n0plus;
  a->mu = p->mu;
  a->f_switch = p->f_switch;
  a->local = p->local;
  return TT_OK;
}

int tt_activity_size(const tt_activity *a) { return a->n; }
int tt_activity_nplus(const tt_activity *a) { return a->nplus; }
int tt_activity_member(const tt_activity *a, int v) { return a->member[v]; }
int tt_activity_active(const tt_activity *a, int v) { return a->state[v]; }
const unsigned char *tt_activity_states(const tt_activity *a) { return a->state; }
double tt_activity_c_perp(const tt_activity *a, int v) { return a->c_perp[v]; }

int tt_activity_set_c_perp(tt_activity *a, tt_sim *s, int v, double c) {
  if (v < 0 || v >= a->nv || !isfinite(c)) return TT_EINVAL;
  a->c_perp[v] = c;
  if (a->state[v]) tt_activity_set(a, s, v, 1);
  return TT_OK;
}

void tt_activity_counters(const tt_activity *a, long long *tries, long long *on, long long *off) {
  *tries = a->tries;
  *on = a->on;
  *off = a->off;
}

void tt_activity_reset_counters(tt_activity *a) { a->tries = a->on = a->off = 0; }

void tt_activity_handover(tt_activity *old, tt_sim *s, const tt_activity *next) {
  for (int i = 0; i < old->n; i++) {
    int v = old->zone[i];
    if (!next->member[v]) tt_activity_set(old, s, v, 0);
  }
}

int tt_activity_activate(tt_activity *a, tt_sim *s, int *pool, int npool, int k) {
  if (npool < 0 || k < 0 || k > npool) return TT_EINVAL;
  for (int i = 0; i < npool; i++)
    if (pool[i] < 0 || pool[i] >= a->nv || !a->member[pool[i]]) return TT_EINVAL;
  for (int i = 0; i < k; i++) { /* partial Fisher-Yates: a uniform k-subset */
    int j = i + (int)gsl_rng_uniform_int(s->rng, (unsigned long)(npool - i));
    int t = pool[i];
    pool[i] = pool[j];
    pool[j] = t;
    tt_activity_set(a, s, pool[i], 1);
  }
  return TT_OK;
}
