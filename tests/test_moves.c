/*
** test_moves.c: the Monte Carlo moves keep every invariant, keep the
** running energy equal to a full recomputation, undo bit for bit, are
** reversible, and make runs reproducible from a seed.
*/
#include "test.h"
#include "build.h"
#include "energy.h"
#include "fixtures.h"
#include "moves.h"
#include "rng.h"
#include "sim.h"
#include "status.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int sphere_sim(int nu, unsigned long seed, double kappa, tt_sim **out) {
  return fx_sphere(nu, seed, 0, (fx_coef){kappa, 0, 0, 0, 0}, out);
}

/* 10^5 sweeps at kappa = 10 (N = 162, sigma 0.1): every invariant holds by
** brute force, and the kernel's own checker agrees. */
int test_moves_invariants_sweeps(void) {
  tt_sim *s;
  ASSERT_OK(sphere_sim(4, 7, 10.0, &s));
  for (int block = 0; block < 10; block++) {
    tt_sim_run(s, 10000, 0, NULL);
    ASSERT(fx_brute_check(s->m) == 0);
  }
  char msg[256];
  ASSERT_OK(tt_mesh_check(s->m, 1, msg, sizeof msg));
  double as = (double)s->acc[TT_MOVE_SHIFT] / s->att[TT_MOVE_SHIFT];
  double af = (double)s->acc[TT_MOVE_FLIP] / s->att[TT_MOVE_FLIP];
  printf("acceptance: shift %.3f flip %.3f; drift %.3g\n", as, af, fx_energy_drift(s));
  ASSERT(s->att[TT_MOVE_SHIFT] == 100000LL * 162);
  ASSERT(s->att[TT_MOVE_FLIP] == 100000LL * 480);
  ASSERT(as > 0.05 && as < 0.99 && af > 0.01);
  ASSERT(fx_energy_drift(s) < 1e-9);
  tt_sim_free(s);
  return 0;
}

/* 10^6 flip attempts on N = 362: in 100 blocks, one sweep of shifts to
** keep the surface fluctuating (a regular icosphere admits no flip), then
** 10^4 flip attempts. Invariants hold by brute force. */
int test_moves_invariants_flips(void) {
  tt_sim *s;
  ASSERT_OK(sphere_sim(6, 11, 10.0, &s));
  s->weight[TT_MOVE_FLIP] = 0;
  long acc = 0;
  for (int block = 0; block < 100; block++) {
    tt_sweep(s);
    for (long i = 0; i < 10000; i++) {
      int e = (int)gsl_rng_uniform_int(s->rng, (unsigned long)s->m->ne);
      acc += tt_move_flip(s, e, 0, NULL) == TT_ACCEPT;
    }
  }
  printf("flip attempts: %ld of 10^6 accepted\n", acc);
  ASSERT(acc > 1000);
  ASSERT(fx_brute_check(s->m) == 0);
  ASSERT(fx_energy_drift(s) < 1e-9);
  tt_sim_free(s);
  return 0;
}

/* Running energy against full recomputation after 10^4 sweeps, with the
** volume and pressure terms on too (N = 642). */
int test_moves_energy_running(void) {
  tt_sim *s;
  ASSERT_OK(sphere_sim(8, 3, 20.0, &s));
  s->kv = 50;
  s->v0 = 0.9 * tt_geom_volume(s->m);
  s->dp = 0.01;
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_VOLUME | TT_TERM_PRESSURE));
  tt_sim_run(s, 10000, 0, NULL);
  double e[TT_NENERGY];
  ASSERT_OK(tt_energy_full(s, e));
  for (int k = 0; k < TT_NENERGY; k++)
    ASSERT_NEAR(s->e[k], e[k], 1e-9 * (fabs(e[k]) + 1e-300) + 1e-12);
  ASSERT(fx_energy_drift(s) < 1e-9);
  ASSERT_REL(s->volume, tt_geom_volume(s->m), 1e-9);
  ASSERT_REL(s->area, tt_geom_area(&s->g, s->m), 1e-9);
  tt_sim_free(s);
  return 0;
}

/* A rejected proposal of any kind leaves every array bit for bit as it
** was; an accepted move followed by its exact inverse restores positions
** and topology, and the two energy changes cancel to 1e-12. */
int test_moves_reversible(void) {
  tt_sim *s;
  ASSERT_OK(sphere_sim(6, 5, 20.0, &s));
  s->kv = 10;
  s->v0 = tt_geom_volume(s->m);
  s->dp = 0.1;
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_VOLUME | TT_TERM_PRESSURE));
  tt_sim_run(s, 200, 0, NULL); /* a fluctuating start */
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 99);
  int nv = s->m->nv, nf = s->m->nf, rejected = 0, shifts = 0, flips = 0;
  int *f0 = malloc(sizeof(int) * 3 * (size_t)nf), *f1 = malloc(sizeof(int) * 3 * (size_t)nf);
  ASSERT(f0 && f1);
  for (int it = 0; it < 6000; it++) {
    fx_snap snap;
    ASSERT_OK(fx_snapshot(s, &snap));
    double d1 = 0, d2 = 0;
    if (it % 2 == 0) {
      int v = (int)gsl_rng_uniform_int(r, (unsigned long)nv);
      double *x = s->m->x + 3 * v, x0[3] = {x[0], x[1], x[2]}, y[3];
      for (int k = 0; k < 3; k++) y[k] = x0[k] + 0.15 * (2 * gsl_rng_uniform(r) - 1);
      if (tt_move_shift(s, v, y, it % 4 == 0, &d1) == TT_ACCEPT) {
        ASSERT(tt_move_shift(s, v, x0, 1, &d2) == TT_ACCEPT);
        ASSERT_NEAR(d1 + d2, 0.0, 1e-12 * (1 + fabs(d1)));
        ASSERT(memcmp(s->m->x, snap.bytes, sizeof(double) * 3 * (size_t)nv) == 0);
        shifts++;
      } else {
        ASSERT(fx_snap_diff(s, &snap) == -1);
        rejected++;
      }
    } else {
      int e = (int)gsl_rng_uniform_int(r, (unsigned long)s->m->ne);
      fx_canonical_faces(s->m, f0);
      if (tt_move_flip(s, e, it % 4 == 1, &d1) == TT_ACCEPT) {
        ASSERT(tt_move_flip(s, e, 1, &d2) == TT_ACCEPT); /* flips back */
        ASSERT_NEAR(d1 + d2, 0.0, 1e-12 * (1 + fabs(d1)));
        fx_canonical_faces(s->m, f1);
        ASSERT(memcmp(f0, f1, sizeof(int) * 3 * (size_t)nf) == 0);
        ASSERT(memcmp(s->m->x, snap.bytes, sizeof(double) * 3 * (size_t)nv) == 0);
        flips++;
      } else {
        ASSERT(fx_snap_diff(s, &snap) == -1);
        rejected++;
      }
    }
    fx_snap_free(&snap);
  }
  printf("reversible: %d shifts, %d flips undone by their inverse, %d rejections restored\n",
         shifts, flips, rejected);
  ASSERT(shifts > 100 && flips > 50 && rejected > 100);
  ASSERT(fx_energy_drift(s) < 1e-9);
  free(f0);
  free(f1);
  gsl_rng_free(r);
  tt_sim_free(s);
  return 0;
}

/* Same seed, same build: identical final positions and topology after 300
** sweeps; another seed: different positions. */
int test_moves_seed(void) {
  tt_sim *a, *b, *c;
  ASSERT_OK(sphere_sim(6, 42, 10.0, &a));
  ASSERT_OK(sphere_sim(6, 42, 10.0, &b));
  ASSERT_OK(sphere_sim(6, 43, 10.0, &c));
  tt_sim_run(a, 300, 0, NULL);
  tt_sim_run(b, 300, 0, NULL);
  tt_sim_run(c, 300, 0, NULL);
  size_t nx = sizeof(double) * 3 * (size_t)a->m->nv;
  ASSERT(memcmp(a->m->x, b->m->x, nx) == 0);
  ASSERT(memcmp(a->m->he_to, b->m->he_to, sizeof(int) * 2 * (size_t)a->m->ne) == 0);
  ASSERT(a->e[TT_E_BEND] == b->e[TT_E_BEND]);
  ASSERT(memcmp(a->m->x, c->m->x, nx) != 0);
  tt_sim_free(a);
  tt_sim_free(b);
  tt_sim_free(c);
  return 0;
}

/* The in-line taus2 draws of the moves are GSL's own: the same words,
** uniforms and bounded integers as gsl_rng_get / _uniform / _uniform_int
** from the same seed (10^6 of each, n also near the generator's range);
** another generator type goes through GSL. */
int test_moves_rng(void) {
  const gsl_rng_type *types[2] = {gsl_rng_taus2, gsl_rng_mt19937};
  for (int t = 0; t < 2; t++) {
    gsl_rng *a = gsl_rng_alloc(types[t]), *b = gsl_rng_alloc(types[t]);
    ASSERT(a && b);
    gsl_rng_set(a, 12345);
    gsl_rng_set(b, 12345);
    static const unsigned long ns[] = {
        1, 2, 3, 7, 1962, 5886, 23526, 1000003, 0x7fffffffUL, 0xfffffff0UL};
    long same = 0, n = 0;
    for (int i = 0; i < 1000000; i++) {
      unsigned long bound = ns[i % 10];
      same += tt_rng_get(a) == gsl_rng_get(b);
      same += tt_rng_uniform(a) == gsl_rng_uniform(b);
      same += tt_rng_int(a, bound) == gsl_rng_uniform_int(b, bound);
      n += 3;
    }
    printf("rng %s: %ld of %ld draws equal to GSL's\n", gsl_rng_name(a), same, n);
    ASSERT(same == n);
    gsl_rng_free(a);
    gsl_rng_free(b);
  }
  return 0;
}

/* A steep drop in temperature (beta = 1e6) with flips only relaxes
** without breaking anything; beta near zero accepts almost every shift
** that the hard constraints allow. */
int test_moves_temperature(void) {
  tt_sim *s;
  ASSERT_OK(sphere_sim(4, 9, 10.0, &s));
  s->beta = 1e6;
  double e0 = tt_sim_energy(s);
  tt_sim_run(s, 200, 0, NULL);
  ASSERT(tt_sim_energy(s) <= e0 + 1e-9);
  s->beta = 1e-9;
  long a0 = s->acc[TT_MOVE_SHIFT], t0 = s->att[TT_MOVE_SHIFT];
  tt_sim_run(s, 200, 0, NULL);
  double acc = (double)(s->acc[TT_MOVE_SHIFT] - a0) / (double)(s->att[TT_MOVE_SHIFT] - t0);
  printf("beta 1e-9: shift acceptance %.3f\n", acc);
  ASSERT(acc > 0.5);
  ASSERT(fx_brute_check(s->m) == 0);
  ASSERT(fx_energy_drift(s) < 1e-9);
  tt_sim_free(s);
  return 0;
}

/* brute force: some vertex other than skip closer than 1 to p */
static int clash_brute(const double *x, int n, const double p[3], int skip) {
  for (int w = 0; w < n; w++) {
    double dx = x[3 * w] - p[0], dy = x[3 * w + 1] - p[1], dz = x[3 * w + 2] - p[2];
    if (w != skip && dx * dx + dy * dy + dz * dz < 1.0) return 1;
  }
  return 0;
}

/* the cell list answers every query as brute force does: on a
** fluctuated vesicle (cells kept by the moves); on a dense cloud that
** overflows the buckets' slots, while points move between buckets, slots
** and overflow lists; and far from the origin (where the float filter's
** margin matters) with points at 1 -+ 1e-9 from the query */
int test_moves_cells(void) {
  tt_sim *s;
  ASSERT_OK(sphere_sim(10, 5, 10.0, &s));
  tt_sim_run(s, 100, 0, NULL);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_taus2);
  ASSERT(r);
  gsl_rng_set(r, 3);
  int nv = s->m->nv, bad = 0, hits = 0;
  for (int i = 0; i < 100000; i++) {
    int v = (int)gsl_rng_uniform_int(r, (unsigned long)nv);
    int skip = i % 3 ? v : -1;
    double p[3];
    for (int k = 0; k < 3; k++) p[k] = s->m->x[3 * v + k] + 1.5 * (2 * gsl_rng_uniform(r) - 1);
    int a = tt_cells_clash(&s->cells, s->m->x, p, skip), b = clash_brute(s->m->x, nv, p, skip);
    bad += a != b;
    hits += b;
  }
  printf("cells: vesicle, 100000 queries (%d clashes), %d disagree with brute force\n", hits, bad);
  ASSERT(bad == 0 && hits > 1000 && hits < 99000);
  tt_sim_free(s);

  /* a dense cloud in a few cubes (slots overflow), points moving between
  ** buckets, slots and overflow lists, queries in and around it */
  int n = 400;
  double *x = malloc(sizeof(double) * 3 * (size_t)n);
  ASSERT(x);
  for (int w = 0; w < n; w++)
    for (int k = 0; k < 3; k++) x[3 * w + k] = 3.0 * gsl_rng_uniform(r);
  tt_cells c;
  ASSERT_OK(tt_cells_init(&c, n, x));
  int over = 0;
  for (int w = 0; w < n; w++) over += c.slot[w] < 0;
  bad = hits = 0;
  for (int i = 0; i < 20000; i++) {
    int w = (int)gsl_rng_uniform_int(r, (unsigned long)n);
    if (i % 2) {
      double y[3];
      for (int k = 0; k < 3; k++) y[k] = 3.0 * gsl_rng_uniform(r);
      memcpy(x + 3 * w, y, sizeof y);
      tt_cells_move(&c, w, y);
      continue;
    }
    double p[3];
    for (int k = 0; k < 3; k++) p[k] = -2 + 7 * gsl_rng_uniform(r);
    int a = tt_cells_clash(&c, x, p, w), b = clash_brute(x, n, p, w);
    bad += a != b;
    hits += b;
  }
  printf(
      "cells: cloud, %d of %d points on overflow lists, 10000 queries (%d clashes), "
      "%d disagree with brute force\n",
      over, n, hits, bad);
  ASSERT(bad == 0 && over > 0 && hits > 1000 && hits < 9000);
  tt_cells_destroy(&c);
  free(x);

  /* lattices (spacing 2.5) at the origin and at 1e5: a query at 1 - 1e-9
  ** from a point clashes, one at 1 + 1e-9 does not */
  for (int far = 0; far < 2; far++) {
    double off = far ? 1e5 : 0;
    n = 512;
    x = malloc(sizeof(double) * 3 * (size_t)n);
    ASSERT(x);
    for (int w = 0; w < n; w++) {
      x[3 * w] = off + 2.5 * (w % 8);
      x[3 * w + 1] = off + 2.5 * (w / 8 % 8);
      x[3 * w + 2] = off + 2.5 * (w / 64);
    }
    ASSERT_OK(tt_cells_init(&c, n, x));
    bad = 0;
    for (int i = 0; i < 20000; i++) {
      int w = (int)gsl_rng_uniform_int(r, (unsigned long)n);
      double d[3], l = 0, p[3];
      for (int k = 0; k < 3; k++) {
        d[k] = 2 * gsl_rng_uniform(r) - 1;
        l += d[k] * d[k];
      }
      l = sqrt(l);
      double t = i % 2 ? 1 - 1e-9 : 1 + 1e-9;
      for (int k = 0; k < 3; k++) p[k] = x[3 * w + k] + t * d[k] / l;
      int want = i % 2;
      bad += tt_cells_clash(&c, x, p, -1) != want || clash_brute(x, n, p, -1) != want;
    }
    printf("cells: lattice at %g, 20000 queries at 1 -+ 1e-9 from a point, %d wrong\n", off, bad);
    ASSERT(bad == 0);
    tt_cells_destroy(&c);
    free(x);
  }
  gsl_rng_free(r);
  return 0;
}
