/*
** sim.c: life cycle of the simulation state, term switching (directors
** and anisotropic arrays exist only while a nematic term is on), pinning
** and director setting, and the model's step: a sweep, then the
** activity's switching round.
*/
#include "sim.h"
#include "activity.h"
#include "energy.h"
#include "moves.h"
#include "status.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void tt_sim_free(tt_sim *s) {
  if (!s) return;
  tt_activity_free(s->act);
  tt_split_free(s->split);
  tt_mesh_free(s->m);
  tt_geom_destroy(&s->g);
  tt_cells_destroy(&s->cells);
  if (s->rng) gsl_rng_free(s->rng);
  free(s->kappa);
  free(s->kpar);
  free(s->kperp);
  free(s->c_par);
  free(s->c_perp);
  free(s->dir);
  free(s->mdir);
  free(s->pin_dir);
  free(s->pinned);
  free(s->held);
  free(s->label);
  free(s->eb);
  free(s->ea);
  free(s->ell);
  free(s->emark);
  free(s->movable);
  free(s->plan);
  free(s);
}

int tt_sim_new(tt_mesh *m, unsigned long seed, tt_sim **out) {
  *out = NULL;
  if (!m) return TT_EINVAL;
  int st = tt_mesh_check(m, 1, NULL, 0);
  if (st != TT_OK) {
    tt_mesh_free(m);
    return st;
  }
  tt_sim *s = calloc(1, sizeof *s);
  if (!s) {
    tt_mesh_free(m);
    return TT_ENOMEM;
  }
  s->m = m;
  int nv = m->nv;
  s->kappa = malloc(sizeof(double) * (size_t)nv);
  s->pinned = calloc((size_t)nv, 1);
  s->held = calloc((size_t)nv, 1);
  s->label = malloc(sizeof(int) * (size_t)nv);
  s->eb = malloc(sizeof(double) * (size_t)nv);
  s->emark = calloc((size_t)m->ne, sizeof(unsigned));
  s->movable = malloc(sizeof(int) * (size_t)nv);
  s->rng = gsl_rng_alloc(gsl_rng_taus2);
  if (!s->kappa || !s->pinned || !s->held || !s->label || !s->eb || !s->emark || !s->movable ||
      !s->rng || tt_geom_init(&s->g, m) != TT_OK || tt_cells_init(&s->cells, nv, m->x) != TT_OK) {
    tt_sim_free(s);
    return TT_ENOMEM;
  }
  gsl_rng_set(s->rng, seed);
  for (int v = 0; v < nv; v++) {
    s->kappa[v] = 10.0;
    s->movable[v] = v;
    s->label[v] = m->tag[v];
  }
  s->nmovable = nv;
  s->beta = 1.0;
  s->sigma = 0.1;
  s->sigma_phi = 0.5;
  for (int k = 0; k < TT_NMOVE; k++) s->weight[k] = 1.0;
  s->vertex_energy = tt_energy_vertex_fn(0);
  tt_energy_refresh(s);
  *out = s;
  return TT_OK;
}

size_t tt_sim_bytes(const tt_sim *s) {
  size_t nv = (size_t)s->m->nv, ne = (size_t)s->m->ne, nf = (size_t)s->m->nf;
  size_t b = sizeof *s + tt_mesh_bytes(s->m) + tt_cells_bytes(&s->cells);
  b += sizeof(double) * (TT_FN * nf + TT_ED * ne + TT_VN * nv);
  b += nv * (2 * sizeof(double) + 2 + 2 * sizeof(int)) + ne * sizeof(unsigned);
  if (s->dir) b += nv * sizeof(double) * (3 + 3 + 4 + 2);
  if (s->ell) b += ne * sizeof(double);
  if (s->plan) b += (size_t)(s->plan_want[0] + s->plan_want[1] + s->plan_want[2]);
  if (s->split) b += tt_split_bytes(s->split);
  return b;
}

int tt_sim_set_threads(tt_sim *s, int threads) {
  if (threads != 1 && threads != 2)
    return tt_sim_refuse(s, TT_EINVAL, "threads must be 1 or 2, got %d", threads);
  if (threads == 1) {
    tt_split_free(s->split);
    s->split = NULL;
    return TT_OK;
  }
  if (s->split) return TT_OK;
  int st = tt_split_new(s, &s->split);
  return st ? tt_sim_refuse(s, st, "cannot start the second thread: %s", tt_strerror(st)) : TT_OK;
}

int tt_sim_threads(const tt_sim *s) { return s->split ? 2 : 1; }

/* the split sweep's side-1 generator is set from s->rng at each sweep
** (split_sweep in moves.c): no other state to reseed */
void tt_sim_reseed(tt_sim *s, unsigned long seed) { gsl_rng_set(s->rng, seed); }

long tt_sim_run(tt_sim *s, long n, unsigned flags, const volatile int *cancel) {
  long i = 0;
  for (; i < n; i++) {
    if (cancel && *cancel) break;
    tt_sweep(s);
    if (!(flags & TT_RUN_NO_SWITCH)) tt_activity_step(s);
  }
  return i;
}

/* a random unit vector in the tangent plane of v */
static void random_tangent(tt_sim *s, int v, double d[3]) {
  const double *n = s->g.vn + TT_VN * v;
  for (;;) {
    double r[3];
    gsl_ran_dir_3d(s->rng, &r[0], &r[1], &r[2]);
    double p = r[0] * n[0] + r[1] * n[1] + r[2] * n[2];
    for (int k = 0; k < 3; k++) r[k] -= p * n[k];
    double l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (l > 1e-3) {
      for (int k = 0; k < 3; k++) d[k] = r[k] / l;
      return;
    }
  }
}

int tt_sim_set_terms(tt_sim *s, unsigned terms) {
  if (terms & ~TT_TERM_ALL)
    return tt_sim_refuse(s, TT_EINVAL, "unknown term bits 0x%x", terms & ~TT_TERM_ALL);
  if (s->act && !(terms & TT_TERM_ANISO))
    return tt_sim_refuse(s, TT_EINVAL, "the activity needs the anisotropic term");
  size_t nv = (size_t)s->m->nv, ne = (size_t)s->m->ne;
  int nem = (terms & TT_TERM_NEMATIC) != 0;
  if (nem && !s->dir) {
    double *dir = malloc(sizeof(double) * 3 * nv);
    double *kpar = calloc(nv, sizeof(double)), *kperp = calloc(nv, sizeof(double));
    double *c_par = calloc(nv, sizeof(double)), *c_perp = calloc(nv, sizeof(double));
    double *ea = calloc(2 * nv, sizeof(double)), *ell = calloc(ne, sizeof(double));
    double *pin = malloc(sizeof(double) * 3 * nv), *md = calloc(3 * nv, sizeof(double));
    if (!dir || !kpar || !kperp || !c_par || !c_perp || !ea || !ell || !pin || !md) {
      free(dir);
      free(kpar);
      free(kperp);
      free(c_par);
      free(c_perp);
      free(ea);
      free(ell);
      free(pin);
      free(md);
      return tt_sim_refuse(s, TT_ENOMEM, "no memory for the directors");
    }
    s->dir = dir;
    s->mdir = md;
    s->kpar = kpar;
    s->kperp = kperp;
    s->c_par = c_par;
    s->c_perp = c_perp;
    s->ea = ea;
    s->ell = ell;
    s->pin_dir = pin;
    for (size_t v = 0; v < nv; v++) {
      random_tangent(s, (int)v, s->dir + 3 * v);
      memcpy(pin + 3 * v, s->dir + 3 * v, sizeof(double) * 3);
    }
  } else if (!nem && s->dir) {
    free(s->dir);
    free(s->kpar);
    free(s->kperp);
    free(s->c_par);
    free(s->c_perp);
    free(s->ea);
    free(s->ell);
    free(s->pin_dir);
    free(s->mdir);
    s->dir = s->mdir = s->kpar = s->kperp = s->c_par = s->c_perp = s->ea = s->ell = NULL;
    s->pin_dir = NULL;
    memset(s->held, 0, (size_t)nv);
  }
  s->terms = terms;
  s->vertex_energy = tt_energy_vertex_fn(terms);
  tt_energy_refresh(s);
  if ((terms & TT_TERM_VOLUME) && !(s->v0 > 0)) { /* unset: the volume now */
    s->v0 = s->volume;
    tt_energy_refresh(s);
  }
  return TT_OK;
}

/* TT_OK if v is a vertex of s, else the refusal naming it */
static int check_vertex(tt_sim *s, int v) {
  if (v >= 0 && v < s->m->nv) return TT_OK;
  return tt_sim_refuse(s, TT_EINVAL, "vertex %d must be in [0, %d]", v, s->m->nv - 1);
}

int tt_sim_pin(tt_sim *s, int v, int pinned) {
  if (check_vertex(s, v)) return TT_EINVAL;
  s->pinned[v] = pinned != 0;
  if (pinned && s->dir) memcpy(s->pin_dir + 3 * v, s->dir + 3 * v, sizeof(double) * 3);
  s->movable_stale = 1;
  return TT_OK;
}

int tt_sim_set_director(tt_sim *s, int v, const double d[3]) {
  if (!s->dir) return tt_sim_refuse(s, TT_EINVAL, "directors need a nematic term");
  if (check_vertex(s, v)) return TT_EINVAL;
  const double *n = s->g.vn + TT_VN * v;
  double p = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
  double r[3] = {d[0] - p * n[0], d[1] - p * n[1], d[2] - p * n[2]};
  double l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  if (!(l > 1e-9))
    return tt_sim_refuse(s, TT_EINVAL, "the director of vertex %d lies along its normal", v);
  for (int k = 0; k < 3; k++) s->dir[3 * v + k] = r[k] / l;
  if (s->pinned[v] || s->held[v]) memcpy(s->pin_dir + 3 * v, s->dir + 3 * v, sizeof(double) * 3);
  return TT_OK;
}

int tt_sim_hold(tt_sim *s, int v, const double p[3]) {
  if (!s->dir) return tt_sim_refuse(s, TT_EINVAL, "directors need a nematic term");
  if (check_vertex(s, v)) return TT_EINVAL;
  if (!p) {
    s->held[v] = 0;
    return TT_OK;
  }
  const double *N = s->g.vn + TT_VN * v;
  double c = p[0] * N[0] + p[1] * N[1] + p[2] * N[2];
  double t[3] = {p[0] - c * N[0], p[1] - c * N[1], p[2] - c * N[2]};
  double lt = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  double l = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  if (!(lt > 1e-6 * l) || !(lt > 1e-12)) /* as tt_sim_tangent */
    return tt_sim_refuse(s, TT_EINVAL, "the held direction of vertex %d lies along its normal", v);
  for (int k = 0; k < 3; k++) {
    s->pin_dir[3 * v + k] = p[k] / l;
    s->dir[3 * v + k] = t[k] / lt;
  }
  s->held[v] = 1;
  /* the director snaps to the projection: v's anisotropic energies and
  ** bonds change, as in a rotation (docs/model.md section 3) */
  tt_energy_axis(N, s->dir + 3 * v, s->mdir + 3 * v);
  if (s->terms & TT_TERM_ANISO) {
    double e[2];
    tt_energy_aniso(s, v, e);
    s->e[TT_E_PAR] += e[0] - s->ea[2 * v];
    s->e[TT_E_PERP] += e[1] - s->ea[2 * v + 1];
    s->ea[2 * v] = e[0];
    s->ea[2 * v + 1] = e[1];
  }
  if (s->terms & TT_TERM_LL) {
    const tt_mesh *m = s->m;
    const int *r = TT_RING(m, v);
    int b[TT_DEG_MAX], bj[TT_DEG_MAX], d = m->deg[v];
    double out[TT_DEG_MAX];
    for (int k = 0; k < d; k++) {
      b[k] = r[k] >> 1;
      bj[k] = m->he_to[r[k]];
    }
    s->e[TT_E_LL] += tt_energy_bonds_at(s, v, b, bj, d, out);
    for (int k = 0; k < d; k++) s->ell[b[k]] = out[k];
  }
  return TT_OK;
}

void tt_sim_refresh(tt_sim *s) { tt_energy_refresh(s); }
