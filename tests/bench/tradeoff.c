/*
** tradeoff.c: what a choice of mesh size N and move steps buys and costs.
** Not a test: it measures and writes tables (run by scripts/tradeoff).
**
**   geom    curvature against exact values for N from a few hundred to
**           ~30000: H on spheres, H on an ellipsoid, c1 and c2 on the body
**           plan's cylinder; on regular meshes, on "disordered" ones (a
**           thermal triangulation, after sweeps at kappa 20, put back onto
**           the exact surface by radial projection, so the exact value is
**           known at every vertex) and on raw "fluctuated" ones (averages
**           only: <H R_V> with R_V the radius of the enclosed volume, the
**           per-vertex scatter, and the vertex sum of A_v H_v against the
**           polyhedron's exact total mean curvature (1/2) sum_e l_e theta_e);
**   energy  sphere bending energy against 8 pi kappa; anisotropic energy
**           of a tube with axial directors against kperp/2 (1/r - c_perp)^2
**           times its area (c_perp 0 and 1/(2r));
**   cost    CPU nanoseconds per vertex per sweep and sweeps per second,
**           Helfrich and the full model, median of 5 blocks;
**   tau     integrated autocorrelation time of the energy and of N+
**           against the shift step sigma and the rotation step sigma_phi
**           (Sokal's automatic windowing, c = 6; batch means as a check),
**           in sweeps and CPU seconds, and effective samples per second;
**   slow    the extreme-value checks too slow for the unit tests (49002
**           vertices, 100 sweeps, every invariant by brute force).
**
**   tt_tradeoff [--quick] [--out DIR] [--parts geom,energy,cost,tau,slow]
**
** The studies are compilation units of their own (tradeoff.h); this file
** has the shared scenes and tables and main.
**
** Writes DIR/{geometry,energy,cost,tau,slow}.csv, DIR/tradeoff.md (every
** table), DIR/summary.md (one row per N) and DIR/plot.dat (errors against
** cost, for gnuplot). Times are process CPU time (CLOCK_PROCESS_CPUTIME_ID),
** so other load on a shared machine inflates them less than wall time.
*/
#define _POSIX_C_SOURCE 200809L
#include "tradeoff.h"

#include <errno.h>
#include <gsl/gsl_errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

void progress(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "tradeoff: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
  va_end(ap);
}

_Noreturn void die(const char *what, int st) {
  fprintf(stderr, "tt_tradeoff: %s: %s\n", what, tt_strerror(st));
  exit(1);
}

geo_row geo[MAXROWS];
en_row en[MAXROWS];
cost_row cost[MAXROWS];
tau_row tau[MAXROWS];
slow_row slow[MAXROWS];
int ngeo, nen, ncost, ntau, nslow;

void add_geo(const char *shape, const char *mesh, const char *qty, int n, const errs *e,
             double defects, double steiner) {
  if (ngeo < MAXROWS)
    geo[ngeo++] =
        (geo_row){shape,     mesh,           qty,     n,      (int)e->n, err_mean(e), err_rms(e),
                  e->maxabs, err_rms_abs(e), defects, steiner};
}

void add_en(const char *what, const char *mesh, int n, double value, double exact) {
  if (nen < MAXROWS) en[nen++] = (en_row){what, mesh, n, value, exact, value / exact - 1};
}

tt_sim *icosphere_sim(int nu, unsigned long seed, double *radius) {
  tt_mesh *m;
  tt_sim *s;
  int st = tt_build_icosphere(nu, &m, radius);
  if (st || (st = tt_sim_new(m, seed, &s))) die("icosphere", st);
  return s;
}

void set_kappa(tt_sim *s, double kappa) {
  for (int v = 0; v < s->m->nv; v++) s->kappa[v] = kappa;
  tt_sim_refresh(s);
}

void set_full(tt_sim *s, double c_perp) {
  int st = tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL);
  if (st) die("terms", st);
  for (int v = 0; v < s->m->nv; v++) {
    s->kappa[v] = 10;
    s->kpar[v] = 20;
    s->kperp[v] = 30;
    s->c_perp[v] = c_perp;
    s->c_par[v] = 0;
  }
  s->eps_ll = 6;
  tt_sim_refresh(s);
}

int degree_defect(const tt_mesh *m, int v) { return m->deg[v] != 6; }

/* ---------------------------------------------------------------- */
/* main                                                              */

static int parse_parts(const char *s) {
  static const struct {
    const char *name;
    int bit;
  } names[] = {{"geom", P_GEOM}, {"energy", P_ENERGY}, {"cost", P_COST},
               {"tau", P_TAU},   {"slow", P_SLOW},     {"all", P_ALL}};
  int bits = 0;
  char buf[256];
  snprintf(buf, sizeof buf, "%s", s);
  for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    int found = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
      if (!strcmp(tok, names[i].name)) {
        bits |= names[i].bit;
        found = 1;
      }
    if (!found) {
      fprintf(stderr,
              "tt_tradeoff: unknown part '%s' (parts: geom, energy, cost, tau, slow, all)\n", tok);
      exit(2);
    }
  }
  return bits;
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  cfg c = {0};
  c.out = "out/tradeoff";
  c.parts = P_ALL;
  for (int a = 1; a < argc; a++) {
    if (!strcmp(argv[a], "--quick")) c.quick = 1;
    else if (!strcmp(argv[a], "--out") && a + 1 < argc) c.out = argv[++a];
    else if (!strcmp(argv[a], "--parts") && a + 1 < argc) c.parts = parse_parts(argv[++a]);
    else {
      fprintf(stderr,
              "usage: tt_tradeoff [--quick] [--out DIR] [--parts geom,energy,cost,tau,slow]\n");
      return 2;
    }
  }
  if (mkdir(c.out, 0777) && errno != EEXIST) {
    fprintf(stderr, "tt_tradeoff: cannot create %s: %s\n", c.out, strerror(errno));
    return 1;
  }
  static const int nu_full[] = {6, 10, 16, 24, 36, 54}, nu_quick[] = {6, 10, 16};
  c.nnu = c.quick ? 3 : 6;
  memcpy(c.nu, c.quick ? nu_quick : nu_full, sizeof(int) * (size_t)c.nnu);
  c.eq_sweeps = c.quick ? 60 : 200;
  c.samples = c.quick ? 3 : 10;
  c.tau_nu = c.quick ? 4 : 8;
  c.tau_eq = c.quick ? 500 : 5000;
  c.tau_burn = c.quick ? 100 : 1000;
  c.tau_n = c.quick ? 2000 : 20000;
  c.slow_sweeps = c.quick ? 5 : 100;

  int gp = c.parts & (P_GEOM | P_ENERGY | P_COST);
  for (int i = 0; i < c.nnu && gp; i++) {
    int n = 10 * c.nu[i] * c.nu[i] + 2;
    progress("sphere and ellipsoid N = %d", n);
    sphere_part(&c, c.nu[i], c.parts);
    if (c.parts & (P_GEOM | P_ENERGY)) {
      progress("cylinder N ~ %d", n);
      cylinder_part(&c, n, c.parts);
    }
    if (c.parts & P_COST) {
      progress("full model cost N = %d", n);
      full_cost(&c, c.nu[i]);
    }
  }
  if (c.parts & P_TAU) tau_part(&c);
  if (c.parts & P_SLOW) {
    slow_case(&c, "Helfrich, kappa 20", 0, 0);
    slow_case(&c, "full model", 1, 0);
    slow_case(&c, "full model + activity (zone: all)", 1, 1);
  }
  write_all(&c);
  int bad = 0;
  for (int i = 0; i < nslow; i++) bad |= strncmp(slow[i].result, "ok", 2) != 0;
  progress("tables in %s", c.out);
  return bad;
}
