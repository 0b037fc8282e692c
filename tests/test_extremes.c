/*
** test_extremes.c: the kernel stays sound at the edges of parameter space.
** Each test runs a few hundred sweeps at an extreme value (stiffness 0 and
** 1e4, anisotropic moduli 0 and 1e3, preferred curvature up to 1.5 / a0,
** alignment 0 and 100, activity steepness 0 and 1e6 far from its target,
** temperature near zero and very large, the smallest closed mesh and one of
** 49002 vertices, a flat slab and a sphere) and then checks, through
** soak() and state_ok() below:
**   - no NaN or inf in positions, geometry caches, energy caches, running
**     totals, parameters or directors; directors unit and tangent to 1e-9;
**   - every invariant: tt_mesh_check with geometry and the brute-force
**     fx_brute_check (all pairs);
**   - the geometry caches equal a fresh recomputation (1e-9 per entry), the
**     per-vertex energy caches equal their kernel (1e-9 relative), every
**     running total equals a full recomputation (fx_energy_drift < 1e-9,
**     and term by term);
**   - acceptance rates finite and in [0, 1] for every kind attempted.
** The 49002-vertex mesh runs 3 sweeps here; longer runs at that size are in
** scripts/tradeoff (part "slow").
*/
#include "test.h"
#include "activity.h"
#include "build.h"
#include "energy.h"
#include "fixtures.h"
#include "geometry.h"
#include "mesh.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- */
/* checks                                                            */

/* index of the first non-finite of n doubles, or -1 */
static long first_bad(const double *p, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(p[i])) return (long)i;
  return -1;
}

#define FINITE(name, p, n)                                                          \
  do {                                                                              \
    long i_ = first_bad((p), (n));                                                  \
    if (i_ >= 0) {                                                                  \
      fprintf(stderr, "%s: %s[%ld] = %g is not finite\n", what, name, i_, (p)[i_]); \
      return 1;                                                                     \
    }                                                                               \
  } while (0)

/* every number of the state is finite; directors are unit tangents */
static int all_finite(const tt_sim *s, const char *what) {
  const tt_mesh *m = s->m;
  size_t nv = (size_t)m->nv, ne = (size_t)m->ne, nf = (size_t)m->nf;
  FINITE("x", m->x, 3 * nv);
  FINITE("face cache", s->g.fn, TT_FN * nf);
  FINITE("edge cache", s->g.ed, TT_ED * ne);
  FINITE("vertex cache", s->g.vn, TT_VN * nv);
  FINITE("eb", s->eb, nv);
  FINITE("kappa", s->kappa, nv);
  FINITE("running totals", s->e, TT_NENERGY);
  FINITE("area", &s->area, 1);
  FINITE("volume", &s->volume, 1);
  if (s->dir) {
    FINITE("dir", s->dir, 3 * nv);
    FINITE("ea", s->ea, 2 * nv);
    FINITE("kpar", s->kpar, nv);
    FINITE("kperp", s->kperp, nv);
    FINITE("cpar", s->c_par, nv);
    FINITE("cperp", s->c_perp, nv);
    if (s->ell) FINITE("ell", s->ell, ne);
    for (size_t v = 0; v < nv; v++) {
      const double *n = s->dir + 3 * v, *N = s->g.vn + TT_VN * v;
      double u = fabs(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] - 1);
      double t = fabs(n[0] * N[0] + n[1] * N[1] + n[2] * N[2]);
      if (!(u < 1e-9 && t < 1e-9)) {
        fprintf(stderr, "%s: director %zu off unit by %.3g, off tangent by %.3g\n", what, v, u, t);
        return 1;
      }
    }
  }
  return 0;
}

/* geometry and per-vertex energy caches against a fresh recomputation,
** running totals against tt_energy_full term by term */
static int caches_fresh(const tt_sim *s, const char *what) {
  const tt_mesh *m = s->m;
  tt_geom g;
  if (tt_geom_init(&g, m) != TT_OK) {
    fprintf(stderr, "%s: no memory\n", what);
    return 1;
  }
  struct {
    const char *name;
    const double *a, *b;
    size_t n;
  } rows[3] = {{"face", s->g.fn, g.fn, TT_FN * (size_t)m->nf},
               {"edge", s->g.ed, g.ed, TT_ED * (size_t)m->ne},
               {"vertex", s->g.vn, g.vn, TT_VN * (size_t)m->nv}};
  int bad = 0;
  for (int k = 0; k < 3 && !bad; k++)
    for (size_t i = 0; i < rows[k].n; i++)
      if (!(fabs(rows[k].a[i] - rows[k].b[i]) <= 1e-9 * (1 + fabs(rows[k].b[i])))) {
        fprintf(stderr, "%s: %s cache entry %zu is %.17g, fresh %.17g\n", what, rows[k].name, i,
                rows[k].a[i], rows[k].b[i]);
        bad = 1;
        break;
      }
  tt_geom_destroy(&g);
  if (bad) return 1;
  for (int v = 0; v < m->nv; v++) {
    double e[3];
    tt_energy_vertex(s, v, e);
    double c[3] = {s->eb[v], s->ea ? s->ea[2 * v] : 0, s->ea ? s->ea[2 * v + 1] : 0};
    for (int k = 0; k < 3; k++)
      if (!(fabs(e[k] - c[k]) <= 1e-9 * (1 + fabs(e[k])))) {
        fprintf(stderr, "%s: vertex %d energy cache %d is %.17g, kernel gives %.17g\n", what, v, k,
                c[k], e[k]);
        return 1;
      }
  }
  if (s->ell)
    for (int e = 0; e < m->ne; e++) {
      double b = tt_energy_bond(s, e);
      if (!(fabs(b - s->ell[e]) <= 1e-9 * (1 + fabs(b)))) {
        fprintf(stderr, "%s: bond %d cache %.17g, fresh %.17g\n", what, e, s->ell[e], b);
        return 1;
      }
    }
  double full[TT_NENERGY], scale = 0;
  if (tt_energy_full(s, full) != TT_OK) {
    fprintf(stderr, "%s: no memory\n", what);
    return 1;
  }
  for (int k = 0; k < TT_NENERGY; k++) scale += fabs(full[k]);
  for (int k = 0; k < TT_NENERGY; k++)
    if (!(fabs(s->e[k] - full[k]) <= 1e-9 * (scale > 0 ? scale : 1))) {
      fprintf(stderr, "%s: running total %d is %.17g, full recomputation %.17g\n", what, k, s->e[k],
              full[k]);
      return 1;
    }
  double drift = fx_energy_drift(s);
  if (!(drift < 1e-9)) {
    fprintf(stderr, "%s: energy drift %.3g\n", what, drift);
    return 1;
  }
  return 0;
}

/* activity bookkeeping: N+ is the count of states, c_perp follows them */
static int activity_ok(const tt_activity *a, const tt_sim *s, const char *what) {
  int count = 0;
  for (int v = 0; v < s->m->nv; v++) {
    count += a->state[v];
    if (a->state[v] && !a->member[v]) {
      fprintf(stderr, "%s: vertex %d active outside the zone\n", what, v);
      return 1;
    }
    if (a->member[v] && s->c_perp[v] != (a->state[v] ? a->c_perp[v] : 0.0)) {
      fprintf(stderr, "%s: vertex %d cperp %g does not follow its state %d\n", what, v,
              s->c_perp[v], a->state[v]);
      return 1;
    }
  }
  if (count != a->nplus) {
    fprintf(stderr, "%s: N+ = %d but %d states are active\n", what, a->nplus, count);
    return 1;
  }
  return 0;
}

/* everything above, plus both invariant checkers */
static int state_ok(const tt_sim *s, const tt_activity *a, const char *what, int brute) {
  char msg[256];
  if (all_finite(s, what)) return 1;
  if (tt_mesh_check(s->m, 1, msg, sizeof msg) != TT_OK) {
    fprintf(stderr, "%s: tt_mesh_check: %s\n", what, msg);
    return 1;
  }
  if (brute && fx_brute_check(s->m)) {
    fprintf(stderr, "%s: brute-force check failed\n", what);
    return 1;
  }
  if (caches_fresh(s, what)) return 1;
  if (a && activity_ok(a, s, what)) return 1;
  return 0;
}

static const char *move_name[TT_NMOVE] = {"shift", "rotate", "flip"};

/*
** Run n sweeps (and an activity step after each, with a), checking the
** state before, every 50 sweeps and at the end (the all-pairs brute force
** at the end only);
** acceptance since the start must be finite and in [0, 1] for every kind
** that was attempted. acc_out (may be NULL) gets the acceptance per kind
** (-1 for kinds not attempted).
*/
static int soak(tt_sim *s, tt_activity *a, long n, const char *what, double *acc_out) {
  long long att0[TT_NMOVE], acc0[TT_NMOVE];
  memcpy(att0, s->att, sizeof att0);
  memcpy(acc0, s->acc, sizeof acc0);
  if (state_ok(s, a, what, 0)) return 1;
  for (long i = 1; i <= n; i++) {
    tt_sim_run(s, 1, 0, NULL); /* a sweep, then a with its switching round */
    if (i % 50 == 0 || i == n) {
      if (state_ok(s, a, what, i == n)) {
        fprintf(stderr, "%s: failed after %ld sweeps\n", what, i);
        return 1;
      }
    }
  }
  printf("%-34s N=%-5d %4ld sweeps  E %12.5g  acc", what, s->m->nv, n, tt_sim_energy(s));
  for (int k = 0; k < TT_NMOVE; k++) {
    long long t = s->att[k] - att0[k], c = s->acc[k] - acc0[k];
    double r = t ? (double)c / (double)t : -1;
    if (acc_out) acc_out[k] = r;
    if (!t) {
      printf(" %s -", move_name[k]);
      continue;
    }
    printf(" %s %.4f", move_name[k], r);
    if (!(isfinite(r) && r >= 0 && r <= 1)) {
      printf("\n");
      fprintf(stderr, "%s: %s acceptance %g\n", what, move_name[k], r);
      return 1;
    }
  }
  if (a) printf("  N+ %d/%d (on %lld off %lld)", a->nplus, a->n, a->on, a->off);
  printf("  drift %.2g\n", fx_energy_drift(s));
  return 0;
}

/* ---------------------------------------------------------------- */
/* scenes                                                            */

/* icosphere of frequency nu, kappa everywhere; full adds the paper's
** nematic terms (kpar 20, kperp 30, c_perp 1, eps_LL 6) */
static int sphere(int nu, unsigned long seed, double kappa, int full, tt_sim **out) {
  return fx_sphere(nu, seed, full ? TT_TERM_ANISO | TT_TERM_LL : 0,
                   (fx_coef){kappa, 20, 30, 1.0, full ? 6 : 0}, out);
}

static void set_aniso(tt_sim *s, double kpar, double kperp, double c_perp) {
  for (int v = 0; v < s->m->nv; v++) {
    s->kpar[v] = kpar;
    s->kperp[v] = kperp;
    s->c_perp[v] = c_perp;
  }
  tt_sim_refresh(s);
}

/* ---------------------------------------------------------------- */
/* tests                                                             */

/* Bending stiffness 0 (a pure tethered surface: energy exactly zero,
** every constrained move accepted) and 1e4 (shifts almost always refused),
** 300 sweeps each on N = 252. */
int test_extreme_kappa(void) {
  static const double kap[2] = {0.0, 1e4};
  for (int i = 0; i < 2; i++) {
    tt_sim *s;
    char what[64];
    double acc[TT_NMOVE];
    ASSERT_OK(sphere(5, 11 + i, kap[i], 0, &s));
    snprintf(what, sizeof what, "kappa %g", kap[i]);
    ASSERT(soak(s, NULL, 300, what, acc) == 0);
    if (kap[i] == 0) {
      ASSERT(tt_sim_energy(s) == 0.0);
      ASSERT(acc[TT_MOVE_SHIFT] > 0.5);
    }
    /* and the same with the nematic terms on */
    ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL));
    set_aniso(s, 20, 30, 1.0);
    s->eps_ll = 6;
    tt_sim_refresh(s);
    snprintf(what, sizeof what, "kappa %g, nematic on", kap[i]);
    ASSERT(soak(s, NULL, 200, what, NULL) == 0);
    tt_sim_free(s);
  }
  return 0;
}

/* kpar and kperp each 0 and 1e3 (all four pairs), c_perp 1, kappa 10,
** eps_LL 6, 200 sweeps each on N = 252. */
int test_extreme_aniso(void) {
  static const double k[2] = {0.0, 1e3};
  for (int i = 0; i < 4; i++) {
    tt_sim *s;
    char what[64];
    ASSERT_OK(sphere(5, 21 + i, 10.0, 1, &s));
    set_aniso(s, k[i & 1], k[i >> 1], 1.0);
    snprintf(what, sizeof what, "kpar %g kperp %g", k[i & 1], k[i >> 1]);
    ASSERT(soak(s, NULL, 200, what, NULL) == 0);
    tt_sim_free(s);
  }
  return 0;
}

/* c_perp 0, 1 and 1.5 (a preferred tube of radius 2/3, narrower than the
** tethers allow) with kperp 30 and kpar 20, kappa 10, eps_LL 6, 300 sweeps
** each on N = 252; and c_perp 1.5 with kperp 1e3, where the hard
** constraints alone hold the surface. */
int test_extreme_c_perp(void) {
  static const double c[4] = {0.0, 1.0, 1.5, 1.5}, kp[4] = {30, 30, 30, 1e3};
  for (int i = 0; i < 4; i++) {
    tt_sim *s;
    char what[64];
    ASSERT_OK(sphere(5, 31 + i, 10.0, 1, &s));
    set_aniso(s, 20, kp[i], c[i]);
    snprintf(what, sizeof what, "cperp %g kperp %g", c[i], kp[i]);
    ASSERT(soak(s, NULL, 300, what, NULL) == 0);
    tt_sim_free(s);
  }
  return 0;
}

/* eps_LL 0 and 100, with and without the anisotropic term, 300 sweeps
** each on N = 252; at eps 100 directors order (mean cos^2 phi > 0.9). */
int test_extreme_ll(void) {
  static const double eps[2] = {0.0, 100.0};
  for (int i = 0; i < 4; i++) {
    tt_sim *s;
    char what[64];
    ASSERT_OK(sphere(5, 41 + i, 10.0, 1, &s));
    if (i >= 2) { ASSERT_OK(tt_sim_set_terms(s, TT_TERM_LL)); }
    s->eps_ll = eps[i & 1];
    tt_sim_refresh(s);
    snprintf(what, sizeof what, "eps_LL %g%s", eps[i & 1], i >= 2 ? " (LL only)" : "");
    ASSERT(soak(s, NULL, 300, what, NULL) == 0);
    if (eps[i & 1] > 0) {
      double order = -s->e[TT_E_LL] / (s->eps_ll * s->m->ne);
      printf("  mean cos^2 phi = %.4f\n", order);
      ASSERT(order > 0.9);
    } else {
      ASSERT(s->e[TT_E_LL] == 0.0);
    }
    tt_sim_free(s);
  }
  return 0;
}

/* Activity with mu 0 and 1e6 (the logistic saturates to exactly 0 or 1)
** with A far from A0 both ways: 95% of the zone active against a target
** of none, and 5% active against a target of all; the zone is every
** vertex, f_switch 0.5, 300 sweeps each on N = 252. N+ stays the count
** of active states and c_perp follows them. */
int test_extreme_activity(void) {
  static const double mu[2] = {0.0, 1e6};
  for (int i = 0; i < 4; i++) {
    tt_sim *s;
    char what[80];
    ASSERT_OK(sphere(5, 51 + i, 10.0, 1, &s));
    int nv = s->m->nv, *zone = malloc(sizeof(int) * (size_t)nv);
    ASSERT(zone);
    for (int v = 0; v < nv; v++) zone[v] = v;
    tt_activity *a;
    ASSERT_OK(tt_activity_new(s, zone, nv, NULL, &a));
    ASSERT_OK(tt_sim_set_activity(s, a));
    free(zone);
    a->mu = mu[i & 1];
    a->f_switch = 0.5;
    int high = i < 2; /* start all active, target none; else the reverse */
    a->n0plus = high ? 0 : nv;
    ASSERT_OK(tt_activity_randomize(s, high ? nv - nv / 20 : nv / 20));
    double p = tt_activity_p_on(s, 0) + tt_activity_p_off(s, 0);
    ASSERT(isfinite(p) && p >= 0 && p <= 2);
    snprintf(what, sizeof what, "mu %g, N+ %d, N0+ %g", a->mu, a->nplus, a->n0plus);
    ASSERT(soak(s, a, 300, what, NULL) == 0);
    if (mu[i & 1] > 0) {
      /* saturated: only switches towards the target happen */
      ASSERT(high ? a->on == 0 : a->off == 0);
    }
    tt_sim_free(s);
  }
  return 0;
}

/*
** Temperature near zero, beta = 1e9: steepest descent. From a state
** fluctuated at beta = 1, 200 sweeps at beta 1e9 never raise the energy
** by more than 1e-6 in a sweep (an uphill move of dE is accepted with
** probability exp(-1e9 dE), so a sweep of ~1500 moves can gain at most
** ~1500 / (e 1e9) < 1e-6 on average), and the energy falls overall; then
** 30000 single proposals of every kind: every accepted one has
** dE <= 40 / beta (a larger one is accepted with probability < e^-40).
** Helfrich (N = 252) and the full model.
*/
int test_extreme_cold(void) {
  for (int full = 0; full < 2; full++) {
    tt_sim *s;
    char what[64];
    ASSERT_OK(sphere(5, 61 + full, 10.0, full, &s));
    tt_sim_run(s, 100, 0, NULL);
    s->beta = 1e9;
    double e0 = tt_sim_energy(s), prev = e0, worst = 0;
    for (int i = 0; i < 200; i++) {
      tt_sweep(s);
      double e = tt_sim_energy(s);
      worst = fmax(worst, e - prev);
      ASSERT(e <= prev + 1e-6);
      prev = e;
    }
    printf("beta 1e9 (%s): E %.6g -> %.6g in 200 sweeps, largest rise in a sweep %.3g\n",
           full ? "full" : "Helfrich", e0, prev, worst);
    ASSERT(prev < e0);
    long uphill = 0, accepted = 0;
    for (int it = 0; it < 30000; it++) {
      double de = 0;
      int kind = it % 3, res;
      if (kind == 0) {
        int v = (int)gsl_rng_uniform_int(s->rng, (unsigned long)s->m->nv);
        double y[3];
        for (int c = 0; c < 3; c++)
          y[c] = s->m->x[3 * v + c] + s->sigma * (2 * gsl_rng_uniform(s->rng) - 1);
        res = tt_move_shift(s, v, y, 0, &de);
      } else if (kind == 1 && s->dir) {
        int v = (int)gsl_rng_uniform_int(s->rng, (unsigned long)s->m->nv);
        res = tt_move_rotate(s, v, s->sigma_phi * (2 * gsl_rng_uniform(s->rng) - 1), 0, &de);
      } else {
        res = tt_move_flip(s, (int)gsl_rng_uniform_int(s->rng, (unsigned long)s->m->ne), 0, &de);
      }
      if (res != TT_ACCEPT) continue;
      accepted++;
      uphill += de > 0;
      ASSERT(de <= 40.0 / s->beta);
    }
    printf("  30000 proposals: %ld accepted, %ld of them uphill (each by <= 4e-8)\n", accepted,
           uphill);
    snprintf(what, sizeof what, "beta 1e9 (%s)", full ? "full" : "Helfrich");
    ASSERT(soak(s, NULL, 50, what, NULL) == 0);
    tt_sim_free(s);
  }
  return 0;
}

/* Temperature very large, beta = 1e-6: almost every move the hard
** constraints allow is accepted (shift acceptance > 0.5); the surface
** crumples, energies grow large, nothing breaks. Helfrich and the full
** model, N = 252, 300 sweeps each, then 100 more at shift step 0.5. */
int test_extreme_hot(void) {
  for (int full = 0; full < 2; full++) {
    tt_sim *s;
    char what[64];
    double acc[TT_NMOVE];
    ASSERT_OK(sphere(5, 71 + full, 10.0, full, &s));
    s->beta = 1e-6;
    snprintf(what, sizeof what, "beta 1e-6 (%s)", full ? "full" : "Helfrich");
    ASSERT(soak(s, NULL, 300, what, acc) == 0);
    ASSERT(acc[TT_MOVE_SHIFT] > 0.5);
    if (full) ASSERT(acc[TT_MOVE_ROTATE] > 0.99);
    s->sigma = 0.5;
    snprintf(what, sizeof what, "beta 1e-6 (%s), sigma 0.5", full ? "full" : "Helfrich");
    ASSERT(soak(s, NULL, 100, what, NULL) == 0);
    tt_sim_free(s);
  }
  return 0;
}

/* The smallest closed mesh, the icosahedron (N = 12): 500 sweeps of
** Helfrich, then of the full model, then with activity on every vertex. */
int test_extreme_icosahedron(void) {
  tt_sim *s;
  ASSERT_OK(sphere(1, 81, 10.0, 0, &s));
  ASSERT(s->m->nv == 12);
  ASSERT(soak(s, NULL, 500, "icosahedron (Helfrich)", NULL) == 0);
  tt_sim_free(s);
  ASSERT_OK(sphere(1, 82, 10.0, 1, &s));
  ASSERT(soak(s, NULL, 500, "icosahedron (full)", NULL) == 0);
  int zone[12];
  for (int v = 0; v < 12; v++) zone[v] = v;
  tt_activity *a;
  ASSERT_OK(tt_activity_new(s, zone, 12, NULL, &a));
  ASSERT_OK(tt_sim_set_activity(s, a));
  a->n0plus = 9;
  a->f_switch = 1.0;
  ASSERT_OK(tt_activity_randomize(s, 6));
  ASSERT(soak(s, a, 500, "icosahedron (full, activity)", NULL) == 0);
  tt_sim_free(s);
  return 0;
}

/* A mesh of 49002 vertices (frequency 70): 3 sweeps of the full model with
** every check, brute force included. */
int test_extreme_large_mesh(void) {
  tt_sim *s;
  ASSERT_OK(sphere(70, 91, 10.0, 1, &s));
  ASSERT(s->m->nv == 49002);
  ASSERT(soak(s, NULL, 3, "N 49002 (full)", NULL) == 0);
  tt_sim_free(s);
  return 0;
}

/* A nearly flat surface: the slab of fixtures.h (two flat hexagonal
** patches, 6 rings, N = 254), Helfrich then full model with c_perp 1,
** 300 sweeps each; at the start every inner vertex has H = 0 exactly. */
int test_extreme_flat(void) {
  for (int full = 0; full < 2; full++) {
    tt_mesh *m;
    int ninner;
    ASSERT_OK(fx_slab(6, &m, &ninner));
    tt_sim *s;
    ASSERT_OK(tt_sim_new(m, 101 + full, &s));
    int flat = 0;
    for (int v = 0; v < s->m->nv; v++) flat += tt_geom_2h(&s->g, s->m, v) == 0.0;
    ASSERT(flat >= 2 * ninner);
    if (full) {
      ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL));
      set_aniso(s, 20, 30, 1.0);
      s->eps_ll = 6;
      tt_sim_refresh(s);
    }
    ASSERT(soak(s, NULL, 300, full ? "flat slab (full)" : "flat slab (Helfrich)", NULL) == 0);
    tt_sim_free(s);
  }
  return 0;
}

/* Umbilic points everywhere: a sphere (N = 642) with random directors,
** the full model. Before and after 300 sweeps the principal curvatures
** and directions are finite at every vertex (the principal frame is
** undefined at an umbilic; nothing may divide by c1 - c2). */
int test_extreme_umbilic(void) {
  tt_sim *s;
  ASSERT_OK(sphere(8, 111, 10.0, 1, &s));
  for (int pass = 0; pass < 2; pass++) {
    if (pass) ASSERT(soak(s, NULL, 300, "sphere, umbilic (full)", NULL) == 0);
    for (int v = 0; v < s->m->nv; v++) {
      double c1, c2, t1[3], t2[3], h, k;
      tt_geom_principal(&s->g, s->m, v, &c1, &c2, t1, t2, &h, &k);
      ASSERT(isfinite(c1) && isfinite(c2) && isfinite(h) && isfinite(k));
      ASSERT(c1 >= c2);
      for (int i = 0; i < 3; i++) ASSERT(isfinite(t1[i]) && isfinite(t2[i]));
      ASSERT_NEAR(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2], 1.0, 1e-9);
    }
  }
  tt_sim_free(s);
  return 0;
}
