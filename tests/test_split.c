/*
** test_split.c: split sweeps (two threads, moves.c) keep every invariant,
** keep the running energy equal to a full recomputation and both cell
** lists true, give the same trajectory for the same seed, and sample the
** same equilibrium as serial sweeps.
*/
#include "test.h"
#include "energy.h"
#include "fixtures.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const fx_coef paper = {10.0, 20.0, 30.0, 1.0, 6.0};

/* brute force: some vertex other than skip closer than 1 to p */
static int clash_brute(const double *x, int n, const double p[3], int skip) {
  for (int w = 0; w < n; w++) {
    double dx = x[3 * w] - p[0], dy = x[3 * w + 1] - p[1], dz = x[3 * w + 2] - p[2];
    if (w != skip && dx * dx + dy * dy + dz * dz < 1.0) return 1;
  }
  return 0;
}

/* both cell lists answer 4000 queries near the surface as brute force
** does (about a third of them within 1 of no vertex); returns the
** mismatches (or 1 if all queries or none clash) */
static int cells_true(tt_sim *s, unsigned long seed) {
  gsl_rng *r = gsl_rng_alloc(gsl_rng_taus2);
  gsl_rng_set(r, seed);
  int bad = 0, n = s->m->nv, hits = 0;
  const tt_cells *lists[2] = {&s->cells, tt_split_cells(s->split)};
  for (int q = 0; q < 4000; q++) {
    int v = (int)gsl_rng_uniform_int(r, (unsigned long)n);
    double p[3];
    for (int k = 0; k < 3; k++) p[k] = s->m->x[3 * v + k] + 3.0 * (gsl_rng_uniform(r) - 0.5);
    int skip = q % 2 ? v : -1, want = clash_brute(s->m->x, n, p, skip);
    hits += want;
    for (int l = 0; l < 2; l++) bad += tt_cells_clash(lists[l], s->m->x, p, skip) != want;
  }
  gsl_rng_free(r);
  printf("cell lists: %d of 4000 queries clash, %d wrong answers\n", hits, bad);
  return bad + (hits == 0 || hits == 4000);
}

/* Split sweeps with every nematic term on (N = 1002) and Helfrich alone
** (N = 1962): all invariants by brute force, running energy equal to a
** full recomputation to 1e-9, both cell lists true, the quotas of a
** sweep made in full, and moves accepted at about the serial rates. */
int test_split_invariants(void) {
  for (int c = 0; c < 2; c++) {
    tt_sim *s;
    if (c == 0) ASSERT_OK(fx_sphere(10, 5, TT_TERM_ANISO | TT_TERM_LL, paper, &s));
    else ASSERT_OK(fx_sphere(14, 6, 0, (fx_coef){20.0, 0, 0, 0, 0}, &s));
    ASSERT_OK(tt_sim_set_threads(s, 2));
    ASSERT(tt_sim_threads(s) == 2);
    int n = s->m->nv, ne = s->m->ne;
    long sweeps = c == 0 ? 300 : 90;
    for (int block = 0; block < 3; block++) {
      tt_sim_run(s, sweeps / 3, 0, NULL);
      ASSERT(fx_brute_check(s->m) == 0);
      ASSERT(fx_energy_drift(s) < 1e-9);
      ASSERT(cells_true(s, 100 + (unsigned long)block) == 0);
    }
    char msg[256];
    ASSERT_OK(tt_mesh_check(s->m, 1, msg, sizeof msg));
    ASSERT(s->att[TT_MOVE_SHIFT] == sweeps * n);
    ASSERT(s->att[TT_MOVE_FLIP] == sweeps * ne);
    if (c == 0) ASSERT(s->att[TT_MOVE_ROTATE] == sweeps * n);
    double as = (double)s->acc[TT_MOVE_SHIFT] / (double)s->att[TT_MOVE_SHIFT];
    double af = (double)s->acc[TT_MOVE_FLIP] / (double)s->att[TT_MOVE_FLIP];
    printf("%s N=%d: acceptance shift %.3f flip %.3f, drift %.2g\n", c ? "helfrich" : "full", n, as,
           af, fx_energy_drift(s));
    ASSERT(as > 0.2 && as < 0.95 && af > 0.005);
    tt_sim_free(s);
  }
  return 0;
}

/* tt_sim_reseed: the generator continues as a fresh one of that seed;
** split sweeps after the same reseed repeat bit for bit, after another
** seed they differ */
int test_split_reseed(void) {
  tt_sim *s[3];
  for (int i = 0; i < 3; i++) {
    ASSERT_OK(fx_sphere(8, 21, TT_TERM_ANISO | TT_TERM_LL, paper, &s[i]));
    ASSERT_OK(tt_sim_set_threads(s[i], 2));
    tt_sim_run(s[i], 20, 0, NULL);
    tt_sim_reseed(s[i], i < 2 ? 5 : 6);
  }
  gsl_rng *r = gsl_rng_alloc(gsl_rng_taus2);
  ASSERT(r != NULL);
  gsl_rng_set(r, 6);
  for (int k = 0; k < 4; k++) ASSERT(gsl_rng_get(s[2]->rng) == gsl_rng_get(r));
  gsl_rng_free(r);
  for (int i = 0; i < 3; i++) tt_sim_run(s[i], 20, 0, NULL);
  fx_snap snap;
  ASSERT_OK(fx_snapshot(s[0], &snap));
  ASSERT(fx_snap_diff(s[1], &snap) == -1);
  ASSERT(fx_snap_diff(s[2], &snap) != -1);
  fx_snap_free(&snap);
  ASSERT(fx_energy_drift(s[0]) < 1e-9);
  for (int i = 0; i < 3; i++) tt_sim_free(s[i]);
  return 0;
}

/* the same seed gives the same trajectory bit for bit (whatever the
** threads' timing); a serial run from the same start differs; switching
** back to one thread and on again works, 3 threads are refused, and
** serial sweeps under a volume term keep both cell lists true */
int test_split_seed(void) {
  fx_snap snap;
  tt_sim *s[3];
  for (int i = 0; i < 3; i++) {
    ASSERT_OK(fx_sphere(10, 21, TT_TERM_ANISO | TT_TERM_LL, paper, &s[i]));
    if (i < 2) ASSERT_OK(tt_sim_set_threads(s[i], 2));
    tt_sim_run(s[i], 40, 0, NULL);
  }
  ASSERT_OK(fx_snapshot(s[0], &snap));
  ASSERT(fx_snap_diff(s[1], &snap) == -1);
  ASSERT(fx_snap_diff(s[2], &snap) != -1);
  fx_snap_free(&snap);
  ASSERT(tt_sim_set_threads(s[0], 3) == TT_EINVAL);
  ASSERT(tt_sim_set_threads(s[0], 0) == TT_EINVAL);
  ASSERT_OK(tt_sim_set_threads(s[0], 1));
  ASSERT(tt_sim_threads(s[0]) == 1);
  tt_sim_run(s[0], 10, 0, NULL);
  ASSERT_OK(tt_sim_set_threads(s[0], 2));
  tt_sim_run(s[0], 10, 0, NULL);
  ASSERT(fx_brute_check(s[0]->m) == 0);
  ASSERT(fx_energy_drift(s[0]) < 1e-9);
  ASSERT(cells_true(s[0], 7) == 0);
  /* a volume term keeps the sweeps serial; they keep the second cell list
  ** in step, and split sweeps take over from it when the term goes */
  ASSERT_OK(tt_sim_set_terms(s[0], TT_TERM_ANISO | TT_TERM_LL | TT_TERM_VOLUME));
  s[0]->kv = 100.0;
  tt_sim_refresh(s[0]);
  tt_sim_run(s[0], 20, 0, NULL);
  ASSERT(fx_energy_drift(s[0]) < 1e-9);
  ASSERT(cells_true(s[0], 8) == 0);
  ASSERT_OK(tt_sim_set_terms(s[0], TT_TERM_ANISO | TT_TERM_LL));
  tt_sim_run(s[0], 20, 0, NULL);
  ASSERT(fx_brute_check(s[0]->m) == 0);
  ASSERT(fx_energy_drift(s[0]) < 1e-9);
  ASSERT(cells_true(s[0], 9) == 0);
  for (int i = 0; i < 3; i++) tt_sim_free(s[i]);
  return 0;
}

/* mean and standard error (from nb batch means) of x[0..n-1] */
static void batch_stats(const double *x, long n, int nb, double *mean, double *se) {
  long len = n / nb;
  double m = 0, m2 = 0;
  for (int b = 0; b < nb; b++) {
    double a = 0;
    for (long i = 0; i < len; i++) a += x[b * len + i];
    a /= (double)len;
    m += a;
    m2 += a * a;
  }
  m /= nb;
  *mean = m;
  *se = sqrt((m2 / nb - m * m) / (nb - 1));
}

/*
** The equilibrium of split sweeps is the serial one: on N = 642 with the
** bending (kappa 10) and Lebwohl-Lasher (eps 2) terms, 4000 sweeps each
** after 500 of warm-up, the means of the bending energy, the LL energy
** and the area agree within 4 combined standard errors (25 batch means
** of 160 sweeps each; an error in the split sweep's balance, such as
** Metropolis thresholds 1.2 times too lenient in the halves, moves the
** bending energy by 31 errors and the LL energy by 50). At this size the
** halves split their quotas evenly in about a quarter of the sweeps and
** in proportion to their targets in the rest (moves.c), so both rules
** are in the comparison.
*/
int test_split_equilibrium(void) {
  enum { WARM = 500, RUN = 4000, NB = 25, NQ = 3 };
  double *x = malloc(sizeof(double) * 2 * NQ * RUN);
  ASSERT(x != NULL);
  double mean[2][NQ], se[2][NQ];
  for (int t = 0; t < 2; t++) {
    tt_sim *s;
    ASSERT_OK(fx_sphere(8, 31 + (unsigned long)t, TT_TERM_LL, (fx_coef){10.0, 0, 0, 0, 2.0}, &s));
    s->sigma = 0.12;
    ASSERT_OK(tt_sim_set_threads(s, t + 1));
    tt_sim_run(s, WARM, 0, NULL);
    double *q = x + (size_t)t * NQ * RUN;
    for (long i = 0; i < RUN; i++) {
      tt_sweep(s);
      q[i] = s->e[TT_E_BEND];
      q[RUN + i] = s->e[TT_E_LL];
      q[2 * RUN + i] = s->area;
    }
    ASSERT(fx_energy_drift(s) < 1e-9);
    for (int k = 0; k < NQ; k++) batch_stats(q + (size_t)k * RUN, RUN, NB, &mean[t][k], &se[t][k]);
    tt_sim_free(s);
  }
  free(x);
  static const char *name[NQ] = {"bending", "LL", "area"};
  int bad = 0;
  for (int k = 0; k < NQ; k++) {
    double d = mean[1][k] - mean[0][k], e = sqrt(se[0][k] * se[0][k] + se[1][k] * se[1][k]);
    printf("%-8s serial %.3f +- %.3f  split %.3f +- %.3f  (%.1f errors)\n", name[k], mean[0][k],
           se[0][k], mean[1][k], se[1][k], fabs(d) / e);
    bad += !(fabs(d) <= 4 * e);
  }
  ASSERT(bad == 0);
  return 0;
}
