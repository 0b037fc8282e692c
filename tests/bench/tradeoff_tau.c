/*
** tradeoff_tau.c: integrated autocorrelation times against the move steps
** (tt_tradeoff; tradeoff.c has the overview).
*/
#define _POSIX_C_SOURCE 200809L
#include "tradeoff.h"

#include <stdlib.h>
#include <string.h>

typedef struct tau_est {
  double mean, tau, err, tau_bm, drift_z;
  long window;
  int ok; /* window found before n / 4 */
} tau_est;

/*
** Sokal's automatic windowing: rho(t) = C(t) / C(0), C(t) the mean of
** (x_i - m)(x_{i+t} - m) over the n - t pairs; tau(M) = 1/2 + sum_{t=1}^M
** rho(t); M the least window with M >= 6 tau(M). Error (Madras & Sokal)
** tau sqrt(2 (2M + 1) / n). Batch means with 32 batches as a check:
** tau_bm = b var(batch means) / (2 var(x)). drift_z: the difference of
** the two halves' means in units of its standard error (with tau), a
** stationarity check.
*/
static tau_est autocorr(const double *x, long n) {
  tau_est r = {0, 0.5, 0, 0.5, 0, 0, 1};
  double m = 0;
  for (long i = 0; i < n; i++) m += x[i];
  m /= (double)n;
  r.mean = m;
  double c0 = 0;
  for (long i = 0; i < n; i++) c0 += (x[i] - m) * (x[i] - m);
  c0 /= (double)n;
  if (!(c0 > 0)) return r; /* constant series */
  double t = 0.5;
  long M = 0;
  r.ok = 0;
  for (long lag = 1; lag < n / 4; lag++) {
    double ct = 0;
    for (long i = 0; i + lag < n; i++) ct += (x[i] - m) * (x[i + lag] - m);
    ct /= (double)(n - lag);
    t += ct / c0;
    if ((double)lag >= 6.0 * t) {
      M = lag;
      r.ok = 1;
      break;
    }
    M = lag;
  }
  r.tau = t;
  r.window = M;
  r.err = t * sqrt(2.0 * (2.0 * (double)M + 1) / (double)n);
  long nb = 32, b = n / nb;
  if (b > 0) {
    double s2 = 0;
    for (long k = 0; k < nb; k++) {
      double bm = 0;
      for (long i = k * b; i < (k + 1) * b; i++) bm += x[i];
      bm /= (double)b;
      s2 += (bm - m) * (bm - m);
    }
    s2 /= (double)(nb - 1);
    r.tau_bm = (double)b * s2 / (2 * c0);
  }
  double m1 = 0, m2 = 0;
  long h = n / 2;
  for (long i = 0; i < h; i++) m1 += x[i];
  for (long i = h; i < 2 * h; i++) m2 += x[i];
  m1 /= (double)h;
  m2 /= (double)h;
  double se = sqrt(2 * c0 * 2 * (t > 0.5 ? t : 0.5) / (double)h);
  r.drift_z = se > 0 ? (m2 - m1) / se : 0;
  return r;
}

/* run burn + n sweeps at the sim's current steps, recording E (and N+
** with a) per sweep; add the rows */
static void tau_point(const cfg *c, tt_sim *s, tt_activity *a, const char *model) {
  long n = s->dir ? c->tau_n : 2 * c->tau_n; /* Helfrich sweeps are cheaper */
  double *xe = malloc(sizeof(double) * (size_t)n),
         *xp = a ? malloc(sizeof(double) * (size_t)n) : NULL;
  if (!xe || (a && !xp)) die("tau", TT_ENOMEM);
  tt_sim_run(s, c->tau_burn, 0, NULL);
  long long a0[TT_NMOVE], t0[TT_NMOVE];
  memcpy(a0, s->acc, sizeof a0);
  memcpy(t0, s->att, sizeof t0);
  double t1 = bu_cpu();
  for (long i = 0; i < n; i++) {
    tt_sim_run(s, 1, 0, NULL);
    if (a) xp[i] = a->nplus;
    xe[i] = tt_sim_energy(s);
  }
  double ts = (bu_cpu() - t1) / (double)n;
  for (int o = 0; o < (a ? 2 : 1); o++) {
    tau_est t = autocorr(o ? xp : xe, n);
    if (ntau >= MAXROWS) break;
    tau_row *r = &tau[ntau++];
    *r = (tau_row){model,     o ? "N+" : "E",
                   s->m->nv,  n,
                   s->sigma,  s->dir ? s->sigma_phi : NAN,
                   {0, 0, 0}, ts,
                   t.mean,    t.tau,
                   t.err,     t.tau_bm,
                   t.drift_z, t.window,
                   t.ok};
    for (int k = 0; k < TT_NMOVE; k++) r->acc[k] = bu_rate(s, k, a0, t0);
    progress(
        "tau %s sigma %.3f sigma_phi %.2f %s: tau %.1f +- %.1f (bm %.1f) sweeps, %.3g ms/sweep, "
        "drift_z %.1f",
        model, s->sigma, s->dir ? s->sigma_phi : 0.0, r->obs, t.tau, t.err, t.tau_bm, ts * 1e3,
        t.drift_z);
  }
  free(xe);
  free(xp);
}

void tau_part(const cfg *c) {
  static const double sig_full[] = {0.025, 0.05, 0.1, 0.15, 0.2, 0.3};
  static const double sig_quick[] = {0.05, 0.1, 0.2};
  static const double phi_full[] = {0.1, 0.25, 0.5, 1.0, 1.5708};
  static const double phi_quick[] = {0.2, 0.5, 1.5708};
  const double *sig = c->quick ? sig_quick : sig_full, *phi = c->quick ? phi_quick : phi_full;
  int nsig = c->quick ? 3 : 6, nphi = c->quick ? 3 : 5;
  double R;
  /* Helfrich, kappa 20 */
  tt_sim *s = icosphere_sim(c->tau_nu, 4000, &R);
  set_kappa(s, 20.0);
  tt_sim_run(s, c->tau_eq, 0, NULL);
  for (int i = 0; i < nsig; i++) {
    s->sigma = sig[i];
    tau_point(c, s, NULL, "Helfrich");
  }
  tt_sim_free(s);
  /* nematic vesicle with activity: the paper's moduli, every vertex in the
  ** zone, active ones preferring the sphere's own curvature (c_perp = 1/R:
  ** a stationary state, no tubes), N0+/N = 0.6 */
  s = icosphere_sim(c->tau_nu, 4001, &R);
  set_full(s, 0.0);
  int nv = s->m->nv, *zone = malloc(sizeof(int) * (size_t)nv);
  if (!zone) die("tau", TT_ENOMEM);
  for (int v = 0; v < nv; v++) zone[v] = v;
  tt_activity *a;
  int st = tt_activity_new(s, zone, nv, NULL, &a);
  free(zone);
  if (st || (st = tt_sim_set_activity(s, a))) die("activity", st);
  for (int v = 0; v < nv; v++) a->c_perp[v] = 1.0 / R;
  a->n0plus = 0.6 * nv;
  if ((st = tt_activity_randomize(s, (int)lround(0.6 * nv)))) die("activity", st);
  tt_sim_run(s, c->tau_eq, 0, NULL);
  s->sigma_phi = 0.5;
  for (int i = 0; i < nsig; i++) {
    s->sigma = sig[i];
    tau_point(c, s, a, "full+activity");
  }
  s->sigma = 0.1;
  for (int i = 0; i < nphi; i++) {
    s->sigma_phi = phi[i];
    tau_point(c, s, a, "full+activity");
  }
  tt_sim_free(s);
}
