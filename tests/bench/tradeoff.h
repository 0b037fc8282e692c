/*
** tradeoff.h: what the parts of tt_tradeoff share (tradeoff.c has the
** overview and main): the settings, the error statistics, the result
** tables every study adds rows to, the scenes, and each study's entry
** point. One compilation unit per study: tradeoff_sphere.c and
** tradeoff_cylinder.c (curvature and energy errors, the geom and energy
** parts; the sphere also times Helfrich sweeps for the cost part),
** tradeoff_cost.c (cost), tradeoff_tau.c (tau), tradeoff_slow.c (slow);
** tradeoff_out.c writes the tables.
*/
#ifndef TT_TRADEOFF_H
#define TT_TRADEOFF_H

#include "benchutil.h"
#include "activity.h"
#include "build.h"
#include "energy.h"
#include "fixtures.h"
#include "geometry.h"
#include "mesh.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <math.h>
#include <stdio.h>

#define PI 3.14159265358979323846

/* ---------------------------------------------------------------- */
/* settings                                                          */

typedef struct cfg {
  int quick;
  const char *out;
  int parts; /* P_* bits */
  int nnu;   /* icosphere frequencies (N = 10 nu^2 + 2) */
  int nu[8];
  long eq_sweeps;               /* sweeps at kappa 20 before a thermal mesh is used */
  int samples;                  /* fluctuated snapshots, 10 sweeps apart */
  int tau_nu;                   /* mesh of the autocorrelation study */
  long tau_eq, tau_burn, tau_n; /* tau_n: measured sweeps (Helfrich: twice) */
  long slow_sweeps;
} cfg;

enum { P_GEOM = 1, P_ENERGY = 2, P_COST = 4, P_TAU = 8, P_SLOW = 16, P_ALL = 31 };

void progress(const char *fmt, ...);
_Noreturn void die(const char *what, int st);

/* ---------------------------------------------------------------- */
/* error statistics                                                  */

/* relative errors d (mean, RMS, largest) and the same errors in 1/a0 (a,
** RMS only) */
typedef struct errs {
  double sum, sum2, maxabs, abs2;
  long n;
} errs;

static inline void err_add(errs *e, double d, double a) {
  e->sum += d;
  e->sum2 += d * d;
  e->abs2 += a * a;
  e->n++;
  if (fabs(d) > e->maxabs) e->maxabs = fabs(d);
}
static inline double err_mean(const errs *e) { return e->n ? e->sum / (double)e->n : NAN; }
static inline double err_rms(const errs *e) { return e->n ? sqrt(e->sum2 / (double)e->n) : NAN; }
static inline double err_rms_abs(const errs *e) {
  return e->n ? sqrt(e->abs2 / (double)e->n) : NAN;
}

/* ---------------------------------------------------------------- */
/* result rows                                                       */

#define MAXROWS 256

typedef struct geo_row {
  const char *shape, *mesh, *qty;
  int n, count;          /* mesh vertices, vertices measured */
  double mean, rms, max; /* of the relative error */
  double rms_abs;        /* RMS of the error in 1/a0 */
  double defects;        /* fraction of measured vertices of degree != 6 */
  double steiner;        /* fluctuated: sum A_v H_v / Steiner - 1 */
} geo_row;

typedef struct en_row {
  const char *what, *mesh;
  int n;
  double value, exact, rel;
} en_row;

typedef struct cost_row {
  const char *model;
  int n;
  double med, lo, hi; /* ns per vertex per sweep */
  double acc[TT_NMOVE], sigma, sigma_phi;
} cost_row;

typedef struct tau_row {
  const char *model, *obs;
  int n;
  long sweeps;
  double sigma, sigma_phi, acc[TT_NMOVE], t_sweep;
  double mean, tau, tau_err, tau_bm, drift_z;
  long window;
  int ok;
} tau_row;

typedef struct slow_row {
  const char *what;
  int n;
  long sweeps;
  double seconds, drift, acc[TT_NMOVE];
  const char *result;
} slow_row;

extern geo_row geo[MAXROWS];
extern en_row en[MAXROWS];
extern cost_row cost[MAXROWS];
extern tau_row tau[MAXROWS];
extern slow_row slow[MAXROWS];
extern int ngeo, nen, ncost, ntau, nslow;

void add_geo(const char *shape, const char *mesh, const char *qty, int n, const errs *e,
             double defects, double steiner);
void add_en(const char *what, const char *mesh, int n, double value, double exact);

/* scenes (tradeoff.c) */
tt_sim *icosphere_sim(int nu, unsigned long seed, double *radius);
void set_kappa(tt_sim *s, double kappa);
/* the paper's values on every vertex: kappa 10, kpar 20, kperp 30, c_perp
** as given, eps_LL 6 */
void set_full(tt_sim *s, double c_perp);
int degree_defect(const tt_mesh *m, int v);

/* the studies */
/* semi-axes over R of the valid ellipsoid (tradeoff_sphere.c) */
extern const double ELL_AX[3];
void sphere_part(const cfg *c, int nu, int parts);
void cylinder_part(const cfg *c, int n_want, int parts);
/* Helfrich cost: 5 timed blocks of blk sweeps, median; a cost row when
** add is nonzero (tradeoff_cost.c) */
void time_blocks(tt_sim *s, long blk, const char *model, int add);
void full_cost(const cfg *c, int nu);
void tau_part(const cfg *c);
void slow_case(const cfg *c, const char *what, int full, int activity);
/* every table, into c->out (tradeoff_out.c) */
void write_all(const cfg *c);

#endif
