/*
** test_activity.c: the activity switching of docs/model.md section 5. The
** logistic is exact at its limits, the rates match the formula on
** constructed neighbourhoods, the mean-field limit keeps <N+> at N0+, and
** switching keeps the running energy equal to a full recomputation.
*/
#include "test.h"
#include "activity.h"
#include "build.h"
#include "fixtures.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>

/* icosphere sim with the anisotropic (and optionally LL) term on */
static int nematic_sphere(int nu, unsigned long seed, unsigned terms, tt_sim **out) {
  return fx_sphere(nu, seed, terms, (fx_coef){10, 20, 30, 0, 6}, out);
}

static double L(double x) { return 1.0 / (1.0 + exp(x)); }

int test_activity_logistic(void) {
  ASSERT(tt_activity_logistic(0.0) == 0.5);
  ASSERT(tt_activity_logistic(1e4) == 0.0);
  ASSERT(tt_activity_logistic(-1e4) == 1.0);
  ASSERT(tt_activity_logistic(INFINITY) == 0.0);
  ASSERT(tt_activity_logistic(-INFINITY) == 1.0);
  ASSERT(tt_activity_logistic(800.0) == 0.0);
  ASSERT(tt_activity_logistic(-800.0) == 1.0);
  ASSERT(isnan(tt_activity_logistic(NAN)));
  for (double x = -40; x <= 40; x += 0.37) {
    double l = tt_activity_logistic(x);
    ASSERT(!isnan(l) && l >= 0 && l <= 1);
    ASSERT_REL(l, L(x), 1e-14);
    ASSERT_NEAR(l + tt_activity_logistic(-x), 1.0, 1e-15);
  }
  /* far tail: e^-x / (1 + e^-x), no cancellation */
  ASSERT_REL(tt_activity_logistic(600.0), exp(-600.0), 1e-14);
  return 0;
}

/* rates on a constructed neighbourhood: vertex 0 of the icosphere (an
** icosahedron corner, degree 5) with chosen neighbours active, and a zone
** that leaves one neighbour out (non-members are never active) */
int test_activity_rates(void) {
  tt_sim *s;
  ASSERT_OK(nematic_sphere(3, 3, TT_TERM_ANISO, &s));
  int nv = s->m->nv, nb[TT_DEG_MAX];
  int d = tt_mesh_ring(s->m, 0, nb);
  ASSERT(d == 5);
  /* zone: every vertex except nb[4] */
  int *zone = malloc(sizeof(int) * (size_t)nv), n = 0;
  for (int v = 0; v < nv; v++)
    if (v != nb[4]) zone[n++] = v;
  tt_activity *a;
  ASSERT_OK(tt_activity_new(s, zone, n, NULL, &a));
  ASSERT_OK(tt_sim_set_activity(s, a));
  ASSERT(a->n == nv - 1 && a->nplus == 0 && a->local == 1);
  ASSERT_REL(a->mu, 10.0 / n, 1e-15);
  ASSERT(tt_activity_set(s, nb[4], 1) == TT_EINVAL);
  ASSERT_OK(tt_activity_set(s, nb[0], 1));
  ASSERT_OK(tt_activity_set(s, nb[2], 1));
  /* 10 more active vertices far from vertex 0 */
  int extra = 0;
  for (int i = 0; i < n && extra < 10; i++) {
    int v = zone[i], near = v == 0;
    for (int k = 0; k < d; k++) near |= v == nb[k];
    if (!near) {
      ASSERT_OK(tt_activity_set(s, v, 1));
      extra++;
    }
  }
  ASSERT(a->nplus == 12);
  double mus[3] = {10.0 / n, 0.3, 50.0};
  double n0s[3] = {0.9 * n, 5.0, 12.0};
  for (int im = 0; im < 3; im++)
    for (int in = 0; in < 3; in++) {
      a->mu = mus[im];
      a->n0plus = n0s[in];
      double A = 12.0 - (n - 12.0), A0 = 2 * n0s[in] - n;
      double x = mus[im] * (A - A0);
      double pon = 12.0 / n * L(x) * 2.0 / 5.0;
      double poff = (n - 12.0) / n * L(-x) * 3.0 / 5.0;
      ASSERT_REL(tt_activity_p_on(s, 0), pon, 1e-12);
      ASSERT_REL(tt_activity_p_off(s, 0), poff, 1e-12);
      /* nb[1] has vertex 0 and nb[0], nb[2] around it: count its own ring */
      int r[TT_DEG_MAX], dr = tt_mesh_ring(s->m, nb[1], r), np = 0;
      for (int k = 0; k < dr; k++) np += a->state[r[k]];
      ASSERT_REL(tt_activity_p_on(s, nb[1]), 12.0 / n * L(x) * np / dr, 1e-12);
      a->local = 0;
      ASSERT_REL(tt_activity_p_on(s, 0), 12.0 / n * L(x), 1e-12);
      ASSERT_REL(tt_activity_p_off(s, 0), (n - 12.0) / n * L(-x), 1e-12);
      a->local = 1;
    }
  /* a vertex with no active neighbour never turns on, one outside the
  ** zone has zero rates */
  ASSERT(tt_activity_p_on(s, nb[4]) == 0.0 && tt_activity_p_off(s, nb[4]) == 0.0);
  /* saturated logistic: mu (A - A0) = +-1e4 gives exact 0 and full rates */
  a->n0plus = 0;
  a->mu = 1e4 / (12.0 - (n - 12.0) + n); /* mu (A - A0) = 1e4 */
  ASSERT(tt_activity_p_on(s, 0) == 0.0);
  ASSERT_REL(tt_activity_p_off(s, 0), (n - 12.0) / n * 3.0 / 5.0, 1e-15);
  a->mu = -a->mu;
  ASSERT_REL(tt_activity_p_on(s, 0), 12.0 / n * 2.0 / 5.0, 1e-15);
  ASSERT(tt_activity_p_off(s, 0) == 0.0);
  a->mu = INFINITY;
  ASSERT(tt_activity_p_on(s, 0) == 0.0 && !isnan(tt_activity_p_off(s, 0)));
  /* c_perp follows the state */
  a->c_perp[nb[0]] = 1.5;
  ASSERT_OK(tt_activity_set(s, nb[0], 1));
  ASSERT(s->c_perp[nb[0]] == 1.5 && s->c_perp[nb[1]] == 0.0);
  ASSERT_OK(tt_activity_set(s, nb[0], 0));
  ASSERT(s->c_perp[nb[0]] == 0.0 && a->nplus == 11);
  free(zone);
  tt_sim_free(s);
  return 0;
}

/* local = 0: the global factor alone holds <N+> at N0+ (within 2%) */
int test_activity_mean_field(void) {
  tt_sim *s;
  ASSERT_OK(nematic_sphere(4, 5, TT_TERM_ANISO, &s));
  int nv = s->m->nv;
  int *zone = malloc(sizeof(int) * (size_t)nv);
  for (int v = 0; v < nv; v++) zone[v] = v;
  tt_activity *a;
  ASSERT_OK(tt_activity_new(s, zone, nv, NULL, &a));
  ASSERT_OK(tt_sim_set_activity(s, a));
  double targets[2] = {0.3 * nv, 0.75 * nv};
  for (int t = 0; t < 2; t++) {
    a->local = 0;
    a->n0plus = targets[t];
    ASSERT_OK(tt_activity_randomize(s, (int)lround(targets[t])));
    double sum = 0;
    long count = 0;
    for (int step = 0; step < 40000; step++) {
      if (step % 2000 == 0) tt_sweep(s); /* the surface moves a little too */
      tt_activity_step(s);
      if (step >= 1000) {
        sum += a->nplus;
        count++;
      }
    }
    double mean = sum / count;
    printf("N0+ = %.2f, <N+> = %.3f\n", targets[t], mean);
    ASSERT_REL(mean, targets[t], 0.02);
  }
  ASSERT(a->tries == 2 * 40000LL * (long)lround(0.1 * nv));
  free(zone);
  tt_sim_free(s);
  return 0;
}

/* after many switches interleaved with sweeps the running totals equal a
** full recomputation, N+ equals the count of active states and c_perp
** follows the states; re-zoning keeps the same invariants */
int test_activity_energy(void) {
  tt_sim *s;
  ASSERT_OK(nematic_sphere(4, 9, TT_TERM_ANISO | TT_TERM_LL, &s));
  int nv = s->m->nv, *zone = malloc(sizeof(int) * (size_t)nv), n = 0;
  for (int v = 0; v < nv; v++)
    if (s->m->x[3 * v + 2] > -1.0) zone[n++] = v;
  tt_activity *a;
  ASSERT_OK(tt_activity_new(s, zone, n, NULL, &a));
  ASSERT_OK(tt_sim_set_activity(s, a));
  for (int v = 0; v < nv; v++) a->c_perp[v] = 1.0 + 0.001 * v;
  a->n0plus = 0.6 * n;
  a->f_switch = 0.5;
  ASSERT_OK(tt_activity_randomize(s, n / 2));
  ASSERT(a->nplus == n / 2);
  for (int it = 0; it < 400; it++) {
    ASSERT(tt_sim_run(s, 1, 0, NULL) == 1); /* a sweep, then a switching round */
    if (it == 200) {                        /* a geometric zone re-applied: z > 0 */
      n = 0;
      for (int v = 0; v < nv; v++)
        if (s->m->x[3 * v + 2] > 0) zone[n++] = v;
      ASSERT_OK(tt_activity_set_zone(s, zone, n));
      ASSERT(a->n == n);
    }
  }
  ASSERT(a->on > 100 && a->off > 100);
  int count = 0;
  for (int v = 0; v < nv; v++) {
    count += a->state[v];
    ASSERT(!a->state[v] || a->member[v]);
    ASSERT(s->c_perp[v] == (a->state[v] ? a->c_perp[v] : 0.0));
  }
  ASSERT(count == a->nplus);
  double drift = fx_energy_drift(s);
  printf("on %lld off %lld drift %.3g\n", a->on, a->off, drift);
  ASSERT(drift < 1e-9);
  free(zone);
  tt_sim_free(s);
  return 0;
}

int test_activity_rejects(void) {
  tt_sim *s;
  tt_activity *a = (tt_activity *)1;
  ASSERT_OK(nematic_sphere(2, 1, 0, &s)); /* no anisotropic term */
  int zone[3] = {0, 1, 2}, dup[3] = {0, 1, 1}, bad[2] = {0, 100000};
  ASSERT(tt_activity_new(s, zone, 3, NULL, &a) == TT_EINVAL && a == NULL);
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO));
  ASSERT(tt_activity_new(s, zone, 0, NULL, &a) == TT_EINVAL);
  ASSERT(tt_activity_new(s, dup, 3, NULL, &a) == TT_EINVAL);
  ASSERT(tt_activity_new(s, bad, 2, NULL, &a) == TT_EINVAL);
  ASSERT(tt_activity_set(s, 0, 1) == TT_EINVAL && tt_activity_size(s) == 0); /* none yet */
  ASSERT_OK(tt_activity_new(s, zone, 3, NULL, &a));
  ASSERT_OK(tt_sim_set_activity(s, a));
  ASSERT(tt_sim_set_terms(s, 0) == TT_EINVAL); /* the activity needs the term */
  ASSERT(tt_activity_randomize(s, 4) == TT_EINVAL);
  ASSERT(tt_activity_randomize(s, -1) == TT_EINVAL);
  ASSERT(tt_activity_set_zone(s, dup, 3) == TT_EINVAL);
  ASSERT(a->n == 3);
  ASSERT_OK(tt_activity_randomize(s, 3));
  ASSERT(a->nplus == 3);
  ASSERT_OK(tt_activity_set_zone(s, zone + 1, 2)); /* 0 leaves */
  ASSERT(a->nplus == 2 && a->state[0] == 0 && s->c_perp[0] == 0.0);
  tt_activity_free(NULL);
  tt_sim_free(s); /* frees its activity */
  return 0;
}

/* tt_sim_set_activity: the new zone starts at c_perp 0, the old zone's
** vertices outside it go to c_perp 0 as inactive, and the energy stays
** equal to a full recomputation; an activity of another mesh is refused
** (and freed); NULL removes the activity */
int test_activity_owned(void) {
  tt_sim *s, *t;
  ASSERT_OK(nematic_sphere(3, 4, TT_TERM_ANISO, &s));
  ASSERT_OK(nematic_sphere(2, 4, TT_TERM_ANISO, &t));
  int nv = s->m->nv;
  for (int v = 0; v < nv; v++) s->c_perp[v] = 0.5;
  tt_sim_refresh(s);
  int z1[4] = {0, 1, 2, 3}, z2[3] = {2, 3, 4};
  tt_activity *a, *b, *c;
  ASSERT_OK(tt_activity_new(s, z1, 4, NULL, &a));
  ASSERT(s->c_perp[0] == 0.5); /* making it changes nothing */
  ASSERT_OK(tt_sim_set_activity(s, a));
  for (int i = 0; i < 4; i++) ASSERT(s->c_perp[z1[i]] == 0.0);
  ASSERT(s->c_perp[4] == 0.5);
  ASSERT_OK(tt_activity_set_c_perp(s, 1, 2.0));
  ASSERT_OK(tt_activity_set_c_perp(s, 2, 3.0));
  ASSERT_OK(tt_activity_set(s, 1, 1));
  ASSERT_OK(tt_activity_set(s, 2, 1));
  ASSERT(s->c_perp[1] == 2.0 && s->c_perp[2] == 3.0 && tt_activity_nplus(s) == 2);
  ASSERT_OK(tt_activity_new(s, z2, 3, NULL, &b));
  ASSERT_OK(tt_sim_set_activity(s, b)); /* a is freed: 0, 1 leave, 2, 3 stay */
  ASSERT(s->c_perp[1] == 0.0 && s->c_perp[2] == 0.0 && s->c_perp[4] == 0.0);
  ASSERT(s->c_perp[5] == 0.5 && tt_activity_nplus(s) == 0 && tt_activity_size(s) == 3);
  ASSERT(!tt_activity_member(s, 0) && tt_activity_member(s, 4));
  ASSERT(fx_energy_drift(s) < 1e-12);
  ASSERT_OK(tt_activity_new(t, z1, 4, NULL, &c));
  ASSERT(tt_sim_set_activity(s, c) == TT_EINVAL); /* t's mesh: freed */
  ASSERT(tt_activity_size(s) == 3);
  ASSERT_OK(tt_activity_set(s, 3, 1));
  ASSERT(s->c_perp[3] == 1.0);
  ASSERT_OK(tt_sim_set_activity(s, NULL));
  ASSERT(s->c_perp[3] == 0.0 && tt_activity_size(s) == 0 && tt_activity_states(s) == NULL);
  ASSERT(fx_energy_drift(s) < 1e-12);
  ASSERT_OK(tt_sim_set_terms(s, 0)); /* no activity holds the term now */
  tt_sim_free(s);
  tt_sim_free(t);
  return 0;
}
