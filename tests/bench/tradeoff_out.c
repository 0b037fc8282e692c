/*
** tradeoff_out.c: the tables: CSV files, tradeoff.md, summary.md and
** plot.dat (tt_tradeoff; tradeoff.c has the overview).
*/
#define _POSIX_C_SOURCE 200809L
#include "tradeoff.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

static FILE *open_out(const cfg *c, const char *name) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s", c->out, name);
  FILE *f = fopen(path, "w");
  if (!f) {
    fprintf(stderr, "tt_tradeoff: cannot write %s: %s\n", path, strerror(errno));
    exit(1);
  }
  return f;
}

static void fmt_g(char *b, size_t n, double x) {
  if (isnan(x)) snprintf(b, n, "-");
  else snprintf(b, n, "%.3g", x);
}

/* x as a signed percentage with 3 significant digits */
static const char *pct(char *b, size_t n, double x) {
  if (isnan(x)) snprintf(b, n, "-");
  else snprintf(b, n, "%+.3g%%", 100 * x);
  return b;
}
static const char *upct(char *b, size_t n, double x) {
  if (isnan(x)) snprintf(b, n, "-");
  else snprintf(b, n, "%.3g%%", 100 * x);
  return b;
}

static double cost_at(const char *model, int n) {
  /* ns/vertex of the model at the icosphere size nearest in log N, times N */
  double best = NAN, bd = 1e300;
  for (int i = 0; i < ncost; i++) {
    if (strcmp(cost[i].model, model)) continue;
    double d = fabs(log((double)cost[i].n / n));
    if (d < bd) {
      bd = d;
      best = cost[i].med;
    }
  }
  return best * n * 1e-9; /* CPU seconds per sweep */
}

static const geo_row *find_geo(const char *shape, const char *mesh, const char *qty, int k) {
  int seen = 0;
  for (int i = 0; i < ngeo; i++)
    if (!strcmp(geo[i].shape, shape) && !strcmp(geo[i].mesh, mesh) && !strcmp(geo[i].qty, qty))
      if (seen++ == k) return &geo[i];
  return NULL;
}

static const en_row *find_en(const char *what, const char *mesh, int k) {
  int seen = 0;
  for (int i = 0; i < nen; i++)
    if (!strcmp(en[i].what, what) && !strcmp(en[i].mesh, mesh))
      if (seen++ == k) return &en[i];
  return NULL;
}

void write_all(const cfg *c) {
  char b1[32], b2[32], b3[32], b4[32];
  FILE *md = open_out(c, "tradeoff.md");
  fprintf(md, "# tentacle: speed against accuracy (%s run)\n\n", c->quick ? "quick" : "full");
  if (ngeo) {
    FILE *f = open_out(c, "geometry.csv");
    fprintf(f,
            "shape,mesh,quantity,N,measured,mean_err,rms_err,max_abs_err,rms_err_per_a0,defect_"
            "frac,steiner_err\n");
    fprintf(
        md,
        "## Curvature errors\n\n"
        "Errors are relative: sphere H R - 1; ellipsoid H / H_exact - 1 (semi-axes %.3g R, %.3g R, "
        "%.3g R, a valid state; and 2R, 1.5R, R, geometry only: its scaled tethers reach ~3); "
        "cylinder (middle half of the body plan's tube, L = 3R): c1 r - 1, c2 r, and the "
        "curvatures along the axis, H_ax r (exact 0), and around it, H_az r - 1 (exact 1/r), "
        "H_ax = n.S n for the axial tangent n, H_az = 2H - H_ax. 'RMS /a0' is the RMS error "
        "in 1/a0. Meshes: regular = the builder's; disordered = the triangulation after "
        "sweeps at kappa 20, every vertex projected back onto the exact surface (so the exact "
        "value is known at each vertex); fluctuated = the raw thermal surface (%d snapshots "
        "10 sweeps apart), against R_V = (3V/4pi)^(1/3) (sphere) or the mean distance from the "
        "axis (cylinder): only the averages are meaningful, the scatter is mostly real thermal "
        "roughness (c1 >= c2 ordering biases c1 up and c2 down under noise; H_ax and H_az are "
        "unbiased). defects: fraction of measured vertices of degree != 6. Steiner: sum A_v H_v "
        "over the polyhedron's exact total mean curvature (1/2) sum_e l_e theta_e, minus 1.\n\n",
        ELL_AX[0], ELL_AX[1], ELL_AX[2], c->samples);
    fprintf(md,
            "| shape | mesh | qty | N | measured | mean err | RMS err | max err | RMS /a0 | "
            "defects | Steiner |\n");
    fprintf(md, "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    for (int i = 0; i < ngeo; i++) {
      const geo_row *g = &geo[i];
      fprintf(f, "%s,%s,%s,%d,%d,%.6g,%.6g,%.6g,%.6g,%.4g,%.6g\n", g->shape, g->mesh, g->qty, g->n,
              g->count, g->mean, g->rms, g->max, g->rms_abs, g->defects, g->steiner);
      fprintf(md, "| %s | %s | %s | %d | %d | %s | %s | %s | %.3g | %.2f | %s |\n", g->shape,
              g->mesh, g->qty, g->n, g->count, pct(b1, 32, g->mean), upct(b2, 32, g->rms),
              upct(b3, 32, g->max), g->rms_abs, g->defects, pct(b4, 32, g->steiner));
    }
    fclose(f);
    fprintf(md, "\n");
  }
  if (nen) {
    FILE *f = open_out(c, "energy.csv");
    fprintf(f, "quantity,mesh,N,value,exact,rel_err\n");
    fprintf(md,
            "## Energy errors\n\nsphere: bending energy over 8 pi kappa; tube: the middle half "
            "of the body plan's cylinder (L = 3R) with axial directors, kperp 30, against "
            "kperp/2 (1/r - cperp)^2 times the measured vertices' area; the par/perp row is "
            "the ratio itself (exact 0).\n\n");
    fprintf(md,
            "| quantity | mesh | N | value | exact | error |\n| --- | --- | ---: | ---: | ---: | "
            "---: |\n");
    for (int i = 0; i < nen; i++) {
      const en_row *e = &en[i];
      fprintf(f, "%s,%s,%d,%.9g,%.9g,%.6g\n", e->what, e->mesh, e->n, e->value, e->exact, e->rel);
      fprintf(md, "| %s | %s | %d | %.6g | %.6g | %s |\n", e->what, e->mesh, e->n, e->value,
              e->exact, pct(b1, 32, e->rel));
    }
    fclose(f);
    fprintf(md, "\n");
  }
  if (ncost) {
    FILE *f = open_out(c, "cost.csv");
    fprintf(f,
            "model,N,ns_per_vertex_sweep,min,max,sweeps_per_s,acc_shift,acc_rotate,acc_flip,sigma,"
            "sigma_phi\n");
    fprintf(md,
            "## Cost\n\nCPU ns per vertex per sweep (median of 5 blocks, min-max), sweeps per "
            "CPU second; steps tuned to ~50%% shift and ~40%% rotation acceptance. Helfrich: "
            "kappa 20; full: kappa 10, kpar 20, kperp 30, cperp 1, eps_LL 6.\n\n");
    fprintf(md,
            "| model | N | ns/vertex/sweep | min-max | sweeps/s | acc shift | acc rot | acc flip | "
            "sigma | sigma_phi |\n");
    fprintf(md, "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    for (int i = 0; i < ncost; i++) {
      const cost_row *r = &cost[i];
      double sps = 1e9 / (r->med * r->n);
      fprintf(f, "%s,%d,%.1f,%.1f,%.1f,%.4g,%.4f,%.4f,%.4f,%.4f,%.4f\n", r->model, r->n, r->med,
              r->lo, r->hi, sps, r->acc[0], r->acc[1], r->acc[2], r->sigma, r->sigma_phi);
      fmt_g(b1, 32, r->sigma_phi);
      fprintf(md, "| %s | %d | %.0f | %.0f-%.0f | %.4g | %.3f | %s | %.4f | %.3f | %s |\n",
              r->model, r->n, r->med, r->lo, r->hi, sps, r->acc[0],
              isnan(r->acc[1]) ? "-" : (snprintf(b2, 32, "%.3f", r->acc[1]), b2), r->acc[2],
              r->sigma, b1);
    }
    fclose(f);
    fprintf(md, "\n");
  }
  if (ntau) {
    FILE *f = open_out(c, "tau.csv");
    fprintf(
        f,
        "model,observable,N,sweeps,sigma,sigma_phi,acc_shift,acc_rotate,acc_flip,cpu_s_per_sweep,"
        "mean,tau_sweeps,tau_err,window,tau_batch_means,tau_cpu_s,eff_samples_per_cpu_s,"
        "eff_samples_per_cpu_s_batch_means,drift_z,window_ok\n");
    fprintf(md,
            "## Statistical efficiency\n\nIntegrated autocorrelation time tau (Sokal's automatic "
            "windowing, c = 6, error tau sqrt(2(2M+1)/n); batch means with 32 batches as a "
            "check), in sweeps and in CPU seconds (tau times the CPU time of a sweep), and "
            "effective samples per CPU second, 1 / (2 tau t_sweep), from either estimate. The "
            "energy's autocorrelation has a small slow tail (shape and area modes: rho ~ 0.05 "
            "at 300 sweeps), which the window cuts off and long batches partly catch, so the two "
            "estimates differ; compare steps with one estimator at a time. drift z: difference "
            "of the two halves' means over its standard error (stationarity; |z| up to ~3 "
            "reflects the same slow tail). Helfrich: kappa 20; "
            "full+activity: kappa 10, kpar 20, kperp 30, eps_LL 6, every vertex in the zone, "
            "c_on = 1/R (stationary, no tubes), N0+/N = 0.6, mu = 10/N, f_switch 0.1, an "
            "activity step after every sweep.\n\n");
    fprintf(md,
            "| model | obs | N | sigma | sigma_phi | acc shift | acc rot | tau (sweeps) | tau "
            "(batch) | ms/sweep | tau (CPU s) | eff. samples/s | (batch) | drift z |\n");
    fprintf(md,
            "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
            "---: | ---: |\n");
    for (int i = 0; i < ntau; i++) {
      const tau_row *r = &tau[i];
      double tc = r->tau * r->t_sweep, ess = 1.0 / (2 * tc),
             essb = 1.0 / (2 * r->tau_bm * r->t_sweep);
      fprintf(f,
              "%s,%s,%d,%ld,%.4f,%.4f,%.4f,%.4f,%.4f,%.6g,%.9g,%.4g,%.3g,%ld,%.4g,%.4g,%.4g,%.4g,%."
              "3g,%d\n",
              r->model, r->obs, r->n, r->sweeps, r->sigma, r->sigma_phi, r->acc[0], r->acc[1],
              r->acc[2], r->t_sweep, r->mean, r->tau, r->tau_err, r->window, r->tau_bm, tc, ess,
              essb, r->drift_z, r->ok);
      fmt_g(b1, 32, r->sigma_phi);
      fprintf(md,
              "| %s | %s | %d | %.3g | %s | %.3f | %s | %.1f ± %.1f%s | %.1f | %.3g | %.3g | %.0f "
              "| %.0f | %+.1f |\n",
              r->model, r->obs, r->n, r->sigma, b1, r->acc[0],
              isnan(r->acc[1]) ? "-" : (snprintf(b2, 32, "%.3f", r->acc[1]), b2), r->tau,
              r->tau_err, r->ok ? "" : " (no window)", r->tau_bm, r->t_sweep * 1e3, tc, ess, essb,
              r->drift_z);
    }
    fclose(f);
    fprintf(md, "\n");
  }
  if (nslow) {
    FILE *f = open_out(c, "slow.csv");
    fprintf(f, "case,N,sweeps,cpu_s,drift,acc_shift,acc_rotate,acc_flip,result\n");
    fprintf(md,
            "## Extremes too slow for the unit tests\n\nAfter the sweeps: every number "
            "finite, tt_mesh_check with geometry, the all-pairs brute-force check, running "
            "energy against a full recomputation (< 1e-9), acceptance in [0, 1].\n\n");
    fprintf(md,
            "| case | N | sweeps | CPU s | drift | acc shift | acc rot | acc flip | result |\n");
    fprintf(md, "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n");
    for (int i = 0; i < nslow; i++) {
      const slow_row *r = &slow[i];
      fprintf(f, "%s,%d,%ld,%.3f,%.3g,%.4f,%.4f,%.4f,%s\n", r->what, r->n, r->sweeps, r->seconds,
              r->drift, r->acc[0], r->acc[1], r->acc[2], r->result);
      fprintf(md, "| %s | %d | %ld | %.1f | %.2g | %.3f | %s | %.4f | %s |\n", r->what, r->n,
              r->sweeps, r->seconds, r->drift, r->acc[0],
              isnan(r->acc[1]) ? "-" : (snprintf(b2, 32, "%.3f", r->acc[1]), b2), r->acc[2],
              r->result);
    }
    fclose(f);
    fprintf(md, "\n");
  }
  fclose(md);

  /* summary (one row per sphere size) and the plot data */
  if (!ngeo && !nen) return;
  FILE *sm = open_out(c, "summary.md"), *pd = open_out(c, "plot.dat");
  fprintf(sm,
          "| N | ms/sweep Helfrich | ms/sweep full | sphere H RMS reg / dis | sphere <H R_V> - 1 "
          "fluct (scatter /a0) "
          "| ellipsoid H RMS reg / dis | cyl. c1 RMS reg / dis | cyl. c2 r RMS reg / dis | sphere "
          "E reg / dis "
          "| tube E reg / dis |\n");
  fprintf(sm, "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  fprintf(pd,
          "# N_sphere cpu_s_per_sweep_helfrich sphereH_rms_reg sphereH_rms_dis ellH_rms_reg "
          "ellH_rms_dis "
          "N_cyl cpu_s_cyl c1_rms_reg c1_rms_dis sphereE_reg sphereE_dis tubeE_reg tubeE_dis "
          "sphereH_fluct_mean cpu_s_per_sweep_full sphereH_mean_reg sphereH_mean_dis\n");
  for (int k = 0;; k++) {
    const geo_row *sr = find_geo("sphere", "regular", "H", k),
                  *sd = find_geo("sphere", "disordered", "H", k),
                  *sf = find_geo("sphere", "fluctuated", "H", k),
                  *er = find_geo("ellipsoid", "regular", "H", k),
                  *ed = find_geo("ellipsoid", "disordered", "H", k),
                  *cr = find_geo("cylinder", "regular", "c1", k),
                  *cd = find_geo("cylinder", "disordered", "c1", k),
                  *qr = find_geo("cylinder", "regular", "c2", k),
                  *qd = find_geo("cylinder", "disordered", "c2", k);
    const en_row *esr = find_en("sphere bending E/(8 pi kappa)", "regular", k),
                 *esd = find_en("sphere bending E/(8 pi kappa)", "disordered", k),
                 *etr = find_en("tube perp E, cperp 0", "regular", k),
                 *etd = find_en("tube perp E, cperp 0", "disordered", k);
    if (!sr && !esr && !cr && !etr) break;
    int n = sr ? sr->n : esr ? esr->n : 0, nc = cr ? cr->n : etr ? etr->n : 0;
    double ch = n ? cost_at("Helfrich", n) : NAN, cf = n ? cost_at("full", n) : NAN;
    char c1[32], c2[32], c3[32], c5[32], c6[32], c7[32], c8[32], c9[32], c10[32], c11[32], c12[32],
        c13[32];
    fprintf(sm,
            "| %d (cyl. %d) | %.3g | %.3g | %s / %s | %s (%.3g) | %s / %s | %s / %s | %s / %s | %s "
            "/ %s | %s / %s |\n",
            n, nc, ch * 1e3, cf * 1e3, upct(c1, 32, sr ? sr->rms : NAN),
            upct(c2, 32, sd ? sd->rms : NAN), pct(c3, 32, sf ? sf->mean : NAN),
            sf ? sf->rms_abs : NAN, upct(c5, 32, er ? er->rms : NAN),
            upct(c6, 32, ed ? ed->rms : NAN), upct(c7, 32, cr ? cr->rms : NAN),
            upct(c8, 32, cd ? cd->rms : NAN), upct(c9, 32, qr ? qr->rms : NAN),
            upct(c10, 32, qd ? qd->rms : NAN), pct(c11, 32, esr ? esr->rel : NAN),
            pct(c12, 32, esd ? esd->rel : NAN), pct(c13, 32, etr ? etr->rel : NAN),
            pct(b1, 32, etd ? etd->rel : NAN));
    fprintf(
        pd,
        "%d %.6g %.6g %.6g %.6g %.6g %d %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g\n",
        n, ch, sr ? sr->rms : NAN, sd ? sd->rms : NAN, er ? er->rms : NAN, ed ? ed->rms : NAN, nc,
        nc ? cost_at("Helfrich", nc) : NAN, cr ? cr->rms : NAN, cd ? cd->rms : NAN,
        esr ? fabs(esr->rel) : NAN, esd ? fabs(esd->rel) : NAN, etr ? fabs(etr->rel) : NAN,
        etd ? fabs(etd->rel) : NAN, sf ? fabs(sf->mean) : NAN, cf, sr ? fabs(sr->mean) : NAN,
        sd ? fabs(sd->mean) : NAN);
  }
  fclose(sm);
  fclose(pd);
}
