/*
** pay.c: a scene pays only for what it uses. Times one sweep (CPU ns per
** vertex) with each energy term and move switched on alone and in
** combination, on one icosphere, all cases built up front and timed
** interleaved: each round times one block of every case in turn (the
** order rotating from round to round), so slow drifts of a shared,
** noisy machine hit every case alike. Reports per case the median over
** rounds, the spread (quartiles), and the median over rounds of the
** ratio to the Helfrich case timed in the same round (paired ratios).
** Steps are the defaults for every case (sigma 0.1, sigma_phi 0.5), so
** the cases differ only in the work the terms and moves ask for. Not a
** test: it prints figures (run by scripts/tradeoff).
**
**   tt_pay [--quick] [--nu F] [--rounds R] [--out DIR]
*/
#define _POSIX_C_SOURCE 200809L
#include "benchutil.h"
#include "activity.h"
#include "build.h"
#include "energy.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <errno.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct pcase {
  const char *name;
  const char *what;
  /* 0 terms, 1 nematic on with zero coefficients, 2 the paper's values */
  unsigned terms;
  int coeffs;
  int toggled; /* nematic terms switched on, then off again */
  double w_shift, w_rot, w_flip;
  int activity;
} pcase;

#define NEM (TT_TERM_ANISO | TT_TERM_LL)

static const pcase cases[] = {
    {"helfrich", "isotropic bending only (no directors): N shifts + N_L flips", 0, 0, 0, 1, 1, 1,
     0},
    {"helfrich-toggled", "the same after switching the nematic terms on and off again", 0, 0, 1, 1,
     1, 1, 0},
    {"helfrich-noflip", "isotropic only, flips off", 0, 0, 0, 1, 1, 0, 0},
    {"helfrich-flips", "isotropic only, shifts off (flips alone)", 0, 0, 0, 0, 1, 1, 0},
    {"helfrich+volume", "isotropic + volume term (K_V 10, V0 = V)", TT_TERM_VOLUME, 0, 0, 1, 1, 1,
     0},
    {"dirs-zero", "directors carried, aniso + LL on with kpar = kperp = eps = 0", NEM, 1, 0, 1, 1,
     1, 0},
    {"dirs-zero-norot", "the same, rotations off", NEM, 1, 0, 1, 0, 1, 0},
    {"+aniso", "isotropic + anisotropic (kpar 20, kperp 30, cperp 1)", TT_TERM_ANISO, 2, 0, 1, 1, 1,
     0},
    {"+LL", "isotropic + LL (eps 6), no anisotropic term", TT_TERM_LL, 2, 0, 1, 1, 1, 0},
    {"full", "isotropic + anisotropic + LL (the paper's values)", NEM, 2, 0, 1, 1, 1, 0},
    {"full-noflip", "full, flips off", NEM, 2, 0, 1, 1, 0, 0},
    {"full+activity", "full + activity (zone: every vertex, step after every sweep)", NEM, 2, 0, 1,
     1, 1, 1},
};
#define NCASE ((int)(sizeof cases / sizeof cases[0]))

typedef struct run {
  tt_sim *s;
  tt_activity *a;
  double *t; /* ns per vertex per sweep, one per round */
  long long a0[TT_NMOVE], t0[TT_NMOVE];
} run;

/* the q-quantile of n values (sorted copy, linear interpolation) */
static double quantile(const double *x, int n, double q) {
  double *y = malloc(sizeof(double) * (size_t)n);
  if (!y) return NAN;
  memcpy(y, x, sizeof(double) * (size_t)n);
  qsort(y, (size_t)n, sizeof *y, bu_cmp_d);
  double p = q * (n - 1);
  int i = (int)p;
  double r = i + 1 < n ? y[i] + (p - i) * (y[i + 1] - y[i]) : y[i];
  free(y);
  return r;
}

static int setup(const pcase *c, int nu, unsigned long seed, run *r) {
  tt_mesh *m;
  int st = tt_build_icosphere(nu, &m, NULL);
  if (st || (st = tt_sim_new(m, seed, &r->s))) return st;
  tt_sim *s = r->s;
  if (c->toggled) {
    if ((st = tt_sim_set_terms(s, NEM)) || (st = tt_sim_set_terms(s, 0))) return st;
  }
  if ((st = tt_sim_set_terms(s, c->terms))) return st;
  for (int v = 0; v < s->m->nv; v++) {
    s->kappa[v] = 10;
    if (s->dir && c->coeffs == 2) {
      s->kpar[v] = 20;
      s->kperp[v] = 30;
      s->c_perp[v] = 1;
    }
  }
  if (c->terms & TT_TERM_LL) s->eps_ll = c->coeffs == 2 ? 6 : 0;
  if (c->terms & TT_TERM_VOLUME) {
    s->kv = 10;
    s->v0 = tt_geom_volume(s->m);
  }
  tt_sim_refresh(s);
  if (c->activity) {
    int nv = s->m->nv, *zone = malloc(sizeof(int) * (size_t)nv);
    if (!zone) return TT_ENOMEM;
    for (int v = 0; v < nv; v++) zone[v] = v;
    st = tt_activity_new(s, zone, nv, NULL, &r->a);
    free(zone);
    if (st || (st = tt_sim_set_activity(s, r->a))) return st;
    r->a->n0plus = 0.9 * nv; /* the paper's N0+/N */
    if ((st = tt_activity_randomize(s, (int)lround(0.9 * nv)))) return st;
  }
  return TT_OK;
}

static void sweeps(run *r, long n) { tt_sim_run(r->s, n, 0, NULL); }

int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  int quick = 0, nu = 16, rounds = 15;
  const char *out = NULL;
  for (int a = 1; a < argc; a++) {
    if (!strcmp(argv[a], "--quick")) quick = 1;
    else if (!strcmp(argv[a], "--nu") && a + 1 < argc) nu = atoi(argv[++a]);
    else if (!strcmp(argv[a], "--rounds") && a + 1 < argc) rounds = atoi(argv[++a]);
    else if (!strcmp(argv[a], "--out") && a + 1 < argc) out = argv[++a];
    else {
      fprintf(stderr, "usage: tt_pay [--quick] [--nu F] [--rounds R] [--out DIR]\n");
      return 2;
    }
  }
  if (quick) {
    nu = nu == 16 ? 8 : nu;
    rounds = rounds == 15 ? 5 : rounds;
  }
  if (nu < 2 || nu > 200 || rounds < 3 || rounds > 1000) {
    fprintf(stderr, "tt_pay: --nu in [2, 200], --rounds in [3, 1000]\n");
    return 2;
  }
  run r[NCASE];
  memset(r, 0, sizeof r);
  for (int i = 0; i < NCASE; i++) {
    int st = setup(&cases[i], nu, 7000 + (unsigned long)i, &r[i]);
    r[i].t = malloc(sizeof(double) * (size_t)rounds);
    if (st || !r[i].t) {
      fprintf(stderr, "tt_pay: case %s: %s\n", cases[i].name, tt_strerror(st ? st : TT_ENOMEM));
      return 1;
    }
  }
  int n = r[0].s->m->nv;
  /* warm up with every move on (the regular icosphere admits no flip
  ** until shifts roughen it), then size the block to ~0.1 s of the Helfrich case */
  long warm = quick ? 30 : 100;
  for (int i = 0; i < NCASE; i++) {
    sweeps(&r[i], warm); /* every move on */
    r[i].s->weight[TT_MOVE_SHIFT] = cases[i].w_shift;
    r[i].s->weight[TT_MOVE_ROTATE] = cases[i].w_rot;
    r[i].s->weight[TT_MOVE_FLIP] = cases[i].w_flip;
  }
  double t1 = bu_cpu();
  sweeps(&r[0], 10);
  double per = (bu_cpu() - t1) / 10;
  long blk = (long)ceil((quick ? 0.03 : 0.1) / per);
  if (blk < 2) blk = 2;
  for (int i = 0; i < NCASE; i++) {
    memcpy(r[i].a0, r[i].s->acc, sizeof r[i].a0);
    memcpy(r[i].t0, r[i].s->att, sizeof r[i].t0);
  }
  for (int k = 0; k < rounds; k++)
    for (int j = 0; j < NCASE; j++) {
      int i = (j + k) % NCASE;
      double t0 = bu_cpu();
      sweeps(&r[i], blk);
      r[i].t[k] = (bu_cpu() - t0) / (double)blk / n * 1e9;
    }

  FILE *csv = NULL;
  if (out) {
    char path[4096];
    snprintf(path, sizeof path, "%s/pay.csv", out);
    if (!(csv = fopen(path, "w"))) {
      fprintf(stderr, "tt_pay: cannot write %s: %s\n", path, strerror(errno));
      return 1;
    }
    fprintf(csv,
            "case,N,ns_per_vertex_sweep_median,q25,q75,ratio_median,ratio_q25,ratio_q75,"
            "acc_shift,acc_rotate,acc_flip,bytes_per_vertex,directors,rotations_attempted\n");
  }
  printf(
      "N = %d, %d rounds of %ld sweeps per case, interleaved; CPU ns per vertex per sweep; "
      "ratio: median over rounds of (case / helfrich in the same round), quartiles in brackets\n\n",
      n, rounds, blk);
  printf(
      "| case | what | ns/vertex/sweep (q25-q75) | ratio to helfrich (q25-q75) | acc shift / rot / "
      "flip | bytes/vertex |\n");
  printf("| --- | --- | ---: | ---: | ---: | ---: |\n");
  double *ratio = malloc(sizeof(double) * (size_t)rounds);
  if (!ratio) return 1;
  for (int i = 0; i < NCASE; i++) {
    const tt_sim *s = r[i].s;
    double acc[TT_NMOVE];
    for (int k = 0; k < TT_NMOVE; k++) {
      long long t = s->att[k] - r[i].t0[k];
      acc[k] = t ? (double)(s->acc[k] - r[i].a0[k]) / (double)t : NAN;
    }
    for (int k = 0; k < rounds; k++) ratio[k] = r[i].t[k] / r[0].t[k];
    double med = quantile(r[i].t, rounds, 0.5), q1 = quantile(r[i].t, rounds, 0.25),
           q3 = quantile(r[i].t, rounds, 0.75);
    double rm = quantile(ratio, rounds, 0.5), r1 = quantile(ratio, rounds, 0.25),
           r3 = quantile(ratio, rounds, 0.75);
    double bpv = (double)tt_sim_bytes(s) / n;
    char ar[16];
    if (isnan(acc[1])) snprintf(ar, sizeof ar, "-");
    else snprintf(ar, sizeof ar, "%.2f", acc[1]);
    printf("| %s | %s | %.0f (%.0f-%.0f) | %.3f (%.3f-%.3f) | %.2f / %s / %.3f | %.0f |\n",
           cases[i].name, cases[i].what, med, q1, q3, rm, r1, r3, isnan(acc[0]) ? 0.0 : acc[0], ar,
           isnan(acc[2]) ? 0.0 : acc[2], bpv);
    if (csv)
      fprintf(csv, "%s,%d,%.1f,%.1f,%.1f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.0f,%d,%lld\n",
              cases[i].name, n, med, q1, q3, rm, r1, r3, acc[0], acc[1], acc[2], bpv,
              s->dir != NULL, s->att[TT_MOVE_ROTATE]);
  }
  printf("\nwithout directors: %s; rotations attempted in the Helfrich cases: %lld\n",
         r[0].s->dir || r[1].s->dir ? "directors allocated (BUG)" : "no director arrays allocated",
         r[0].s->att[TT_MOVE_ROTATE] + r[1].s->att[TT_MOVE_ROTATE]);
  if (csv) fclose(csv);
  free(ratio);
  for (int i = 0; i < NCASE; i++) {
    tt_sim_free(r[i].s);
    free(r[i].t);
  }
  return 0;
}
