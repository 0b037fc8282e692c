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
**           of a tube with axial directors against kperp/2 (1/r - cperp)^2
**           times its area (cperp 0 and 1/(2r));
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
** Writes DIR/{geometry,energy,cost,tau,slow}.csv, DIR/tradeoff.md (every
** table), DIR/summary.md (one row per N) and DIR/plot.dat (errors against
** cost, for gnuplot). Times are process CPU time (CLOCK_PROCESS_CPUTIME_ID),
** so other load on a shared machine inflates them less than wall time.
*/
#define _POSIX_C_SOURCE 200809L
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

#include <errno.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#define PI 3.14159265358979323846

/* ---------------------------------------------------------------- */
/* settings                                                          */

typedef struct cfg {
  int quick;
  const char *out;
  int parts;             /* P_* bits */
  int nnu;               /* icosphere frequencies (N = 10 nu^2 + 2) */
  int nu[8];
  long eq_sweeps;        /* sweeps at kappa 20 before a thermal mesh is used */
  int samples;           /* fluctuated snapshots, 10 sweeps apart */
  int tau_nu;            /* mesh of the autocorrelation study */
  long tau_eq, tau_burn, tau_n;  /* tau_n: measured sweeps (Helfrich: twice) */
  long slow_sweeps;
} cfg;

enum { P_GEOM = 1, P_ENERGY = 2, P_COST = 4, P_TAU = 8, P_SLOW = 16, P_ALL = 31 };

static void progress(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "tradeoff: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
  va_end(ap);
}

static _Noreturn void die(const char *what, int st) {
  fprintf(stderr, "tt_tradeoff: %s: %s\n", what, tt_strerror(st));
  exit(1);
}

/* ---------------------------------------------------------------- */
/* error statistics                                                  */

/* relative errors d (mean, RMS, largest) and the same errors in 1/a0 (a,
** RMS only) */
typedef struct errs { double sum, sum2, maxabs, abs2; long n; } errs;

static void err_add(errs *e, double d, double a) {
  e->sum += d; e->sum2 += d * d; e->abs2 += a * a; e->n++;
  if (fabs(d) > e->maxabs) e->maxabs = fabs(d);
}
static double err_mean(const errs *e) { return e->n ? e->sum / (double)e->n : NAN; }
static double err_rms(const errs *e) { return e->n ? sqrt(e->sum2 / (double)e->n) : NAN; }
static double err_rms_abs(const errs *e) { return e->n ? sqrt(e->abs2 / (double)e->n) : NAN; }

/* ---------------------------------------------------------------- */
/* result rows                                                       */

#define MAXROWS 256

typedef struct geo_row {
  const char *shape, *mesh, *qty;
  int n, count;           /* mesh vertices, vertices measured */
  double mean, rms, max;  /* of the relative error */
  double rms_abs;         /* RMS of the error in 1/a0 */
  double defects;         /* fraction of measured vertices of degree != 6 */
  double steiner;         /* fluctuated: sum A_v H_v / Steiner - 1 */
} geo_row;

typedef struct en_row {
  const char *what, *mesh;
  int n;
  double value, exact, rel;
} en_row;

typedef struct cost_row {
  const char *model;
  int n;
  double med, lo, hi;     /* ns per vertex per sweep */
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

static geo_row geo[MAXROWS];
static en_row en[MAXROWS];
static cost_row cost[MAXROWS];
static tau_row tau[MAXROWS];
static slow_row slow[MAXROWS];
static int ngeo, nen, ncost, ntau, nslow;

static void add_geo(const char *shape, const char *mesh, const char *qty, int n,
                    const errs *e, double defects, double steiner) {
  if (ngeo < MAXROWS)
    geo[ngeo++] = (geo_row){shape, mesh, qty, n, (int)e->n, err_mean(e), err_rms(e),
                            e->maxabs, err_rms_abs(e), defects, steiner};
}

static void add_en(const char *what, const char *mesh, int n, double value, double exact) {
  if (nen < MAXROWS) en[nen++] = (en_row){what, mesh, n, value, exact, value / exact - 1};
}

/* ---------------------------------------------------------------- */
/* scenes                                                            */

static tt_sim *icosphere_sim(int nu, unsigned long seed, double *radius) {
  tt_mesh *m;
  tt_sim *s;
  int st = tt_build_icosphere(nu, &m, radius);
  if (st || (st = tt_sim_new(m, seed, &s))) die("icosphere", st);
  return s;
}

static void set_kappa(tt_sim *s, double kappa) {
  for (int v = 0; v < s->m->nv; v++) s->kappa[v] = kappa;
  tt_sim_refresh(s);
}

/* the paper's values on every vertex: kappa 10, kpar 20, kperp 30, cperp
** cperp, eps_LL 6 */
static void set_full(tt_sim *s, double cperp) {
  int st = tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL);
  if (st) die("terms", st);
  for (int v = 0; v < s->m->nv; v++) {
    s->kappa[v] = 10; s->kpar[v] = 20; s->kperp[v] = 30; s->cperp[v] = cperp; s->cpar[v] = 0;
  }
  s->eps_ll = 6;
  tt_sim_refresh(s);
}

static int degree_defect(const tt_mesh *m, int v) { return m->deg[v] != 6; }

static void centroid(const tt_mesh *m, double c[3]) {
  c[0] = c[1] = c[2] = 0;
  for (int v = 0; v < m->nv; v++)
    for (int k = 0; k < 3; k++) c[k] += m->x[3 * v + k];
  for (int k = 0; k < 3; k++) c[k] /= m->nv;
}

/* exact mean curvature of the ellipsoid x^2/A^2 + y^2/B^2 + z^2/C^2 = 1 at
** p: with g = (x/A^2, y/B^2, z/C^2) and D = diag(1/A^2, 1/B^2, 1/C^2),
** H = (|g|^2 tr D - g.D g) / (2 |g|^3) (outward normal; 1/R on a sphere) */
static double ellipsoid_h(const double ax[3], const double *p) {
  double g[3], d[3], gg = 0, gdg = 0, tr = 0;
  for (int k = 0; k < 3; k++) {
    d[k] = 1.0 / (ax[k] * ax[k]);
    g[k] = p[k] * d[k];
    gg += g[k] * g[k]; gdg += g[k] * d[k] * g[k]; tr += d[k];
  }
  return (gg * tr - gdg) / (2 * gg * sqrt(gg));
}

/* the polyhedron's total mean curvature (1/2) sum_e l_e theta_e, theta_e
** the signed exterior dihedral angle, from a fresh geometry */
static double steiner(const tt_geom *g, const tt_mesh *m) {
  double t = 0;
  for (int e = 0; e < m->ne; e++) {
    const double *q = g->ed + TT_ED * e;
    const double *n1 = g->fn + TT_FN * m->he_face[2 * e], *n2 = g->fn + TT_FN * m->he_face[2 * e + 1];
    double cx = n1[1] * n2[2] - n1[2] * n2[1], cy = n1[2] * n2[0] - n1[0] * n2[2],
           cz = n1[0] * n2[1] - n1[1] * n2[0];
    double th = atan2(sqrt(cx * cx + cy * cy + cz * cz), q[7]);
    const double *xa = m->x + 3 * m->he_to[2 * e + 1], *xb = m->x + 3 * m->he_to[2 * e];
    double l = sqrt((xa[0] - xb[0]) * (xa[0] - xb[0]) + (xa[1] - xb[1]) * (xa[1] - xb[1]) +
                    (xa[2] - xb[2]) * (xa[2] - xb[2]));
    t += 0.5 * l * (q[6] < 0 ? -th : th);
  }
  return t;
}

/* ---------------------------------------------------------------- */
/* geometry and energy on spheres and ellipsoids                     */

/* semi-axes over R of the ellipsoids: a valid simulation mesh (every
** tether of the scaled icosphere stays below sqrt 3; the builder's edges
** span 1.02 to 1.50, and 1.50 * 1.15 < sqrt 3), and a strongly anisotropic
** one whose scaled tethers reach ~3 (geometry only, not a valid state) */
static const double ELL_AX[3] = {1.15, 1.075, 1.0};
static const double ELL2_AX[3] = {2.0, 1.5, 1.0};

/* H errors (H R - 1 on spheres, H / H_exact - 1 on ellipsoids; in 1/a0
** H - H_exact) of a mesh whose vertices lie on the sphere of radius R (ax
** == NULL) or on the ellipsoid with semi-axes R ax, both about the
** origin; the bending energy at kappa 1 into *ebend (may be NULL) */
static void surface_errors(const tt_mesh *m, const tt_geom *g, double R, const double *ax,
                           errs *e, double *defects, double *ebend) {
  double A[3] = {R, R, R};
  if (ax) for (int k = 0; k < 3; k++) A[k] = R * ax[k];
  long nd = 0;
  double eb = 0;
  for (int v = 0; v < m->nv; v++) {
    double h2 = tt_geom_2h(g, m, v);
    eb += 0.5 * h2 * h2 * g->vn[TT_VN * v + 3];
    double h = 0.5 * h2, hx = ax ? ellipsoid_h(A, m->x + 3 * v) : 1.0 / R;
    err_add(e, h / hx - 1, h - hx);
    nd += degree_defect(m, v);
  }
  *defects = (double)nd / m->nv;
  if (ebend) *ebend = eb;
}

/* H errors of the mesh m scaled by ax (a copy); check: the copy must be a
** valid state */
static void ellipsoid_row(const tt_mesh *m, double R, const double *ax, const char *shape,
                          const char *mesh, int check) {
  tt_mesh *me;
  int st = tt_mesh_clone(m, &me);
  if (st) die("clone", st);
  for (int v = 0; v < me->nv; v++)
    for (int k = 0; k < 3; k++) me->x[3 * v + k] *= ax[k];
  char msg[200];
  if (check && (st = tt_mesh_check(me, 1, msg, sizeof msg))) {
    fprintf(stderr, "tt_tradeoff: ellipsoid N=%d is not a valid state: %s\n", me->nv, msg);
    exit(1);
  }
  tt_geom g;
  if ((st = tt_geom_init(&g, me))) die("geometry", st);
  errs e = {0, 0, 0, 0, 0};
  double def;
  surface_errors(me, &g, R, ax, &e, &def, NULL);
  add_geo(shape, mesh, "H", me->nv, &e, def, NAN);
  tt_geom_destroy(&g);
  tt_mesh_free(me);
}

/* Helfrich cost: 5 timed blocks of blk sweeps, median */
static void time_blocks(tt_sim *s, long blk, const char *model, int add) {
  int n = s->m->nv;
  double t[5];
  long long a0[TT_NMOVE], t0[TT_NMOVE];
  bu_time_blocks(s, 5, blk, bu_cpu, t, a0, t0);
  if (add && ncost < MAXROWS) {
    cost_row *r = &cost[ncost++];
    *r = (cost_row){model, n, t[2], t[0], t[4], {0, 0, 0}, s->sigma,
                    s->dir ? s->sigma_phi : NAN};
    for (int k = 0; k < TT_NMOVE; k++) r->acc[k] = bu_rate(s, k, a0, t0);
  }
}

/* sphere of frequency nu: regular sphere and ellipsoids, then at kappa
** 20: the Helfrich cost, raw fluctuated snapshots, and the thermal
** triangulation projected back onto the sphere and the ellipsoids */
static void sphere_part(const cfg *c, int nu, int parts) {
  double R;
  tt_sim *s = icosphere_sim(nu, 1000 + (unsigned long)nu, &R);
  int n = s->m->nv;
  set_kappa(s, 20.0);
  errs e = {0, 0, 0, 0, 0};
  double def, eb;
  surface_errors(s->m, &s->g, R, NULL, &e, &def, &eb);
  if (parts & P_GEOM) {
    add_geo("sphere", "regular", "H", n, &e, def, NAN);
    ellipsoid_row(s->m, R, ELL_AX, "ellipsoid", "regular", 1);
    ellipsoid_row(s->m, R, ELL2_AX, "ellipsoid 2:1.5:1", "regular", 0);
  }
  if (parts & P_ENERGY)
    add_en("sphere bending E/(8 pi kappa)", "regular", n, s->e[TT_E_BEND] / 20.0, 8 * PI);

  bu_tune(s, c->quick ? 3 : 5, 20);
  tt_sweeps(s, c->eq_sweeps / 2, NULL);
  long blk = c->eq_sweeps / 10 > 0 ? c->eq_sweeps / 10 : 1;
  time_blocks(s, blk, "Helfrich", parts & P_COST);
  if (!(parts & (P_GEOM | P_ENERGY))) { tt_sim_free(s); return; }

  /* fluctuated: H R_V - 1, R_V the radius of the enclosed volume */
  errs ef = {0, 0, 0, 0, 0};
  double stein = 0, defs = 0;
  for (int i = 0; i < c->samples; i++) {
    tt_sweeps(s, 10, NULL);
    double rv = cbrt(3 * tt_geom_volume(s->m) / (4 * PI)), ah = 0;
    long nd = 0;
    for (int v = 0; v < n; v++) {
      double h = 0.5 * tt_geom_2h(&s->g, s->m, v);
      err_add(&ef, h * rv - 1, h - 1 / rv);
      ah += h * s->g.vn[TT_VN * v + 3];
      nd += degree_defect(s->m, v);
    }
    stein += ah / steiner(&s->g, s->m) - 1;
    defs += (double)nd / n;
  }
  if (parts & P_GEOM)
    add_geo("sphere", "fluctuated", "H", n, &ef, defs / c->samples, stein / c->samples);

  /* disordered: every vertex projected from the centroid onto the sphere
  ** of the mean distance rp, centred at the origin */
  tt_mesh *mp;
  int st = tt_mesh_clone(s->m, &mp);
  if (st) die("clone", st);
  double cc[3], rp = 0;
  centroid(mp, cc);
  for (int v = 0; v < n; v++) {
    double *x = mp->x + 3 * v;
    rp += sqrt((x[0] - cc[0]) * (x[0] - cc[0]) + (x[1] - cc[1]) * (x[1] - cc[1]) +
               (x[2] - cc[2]) * (x[2] - cc[2]));
  }
  rp /= n;
  for (int v = 0; v < n; v++) {
    double *x = mp->x + 3 * v, u[3], l = 0;
    for (int k = 0; k < 3; k++) { u[k] = x[k] - cc[k]; l += u[k] * u[k]; }
    l = sqrt(l);
    for (int k = 0; k < 3; k++) x[k] = rp * u[k] / l;
  }
  tt_geom gp;
  if ((st = tt_geom_init(&gp, mp))) die("geometry", st);
  e = (errs){0, 0, 0, 0, 0};
  surface_errors(mp, &gp, rp, NULL, &e, &def, &eb);
  tt_geom_destroy(&gp);
  if (parts & P_GEOM) {
    add_geo("sphere", "disordered", "H", n, &e, def, NAN);
    ellipsoid_row(mp, rp, ELL_AX, "ellipsoid", "disordered", 0);
    ellipsoid_row(mp, rp, ELL2_AX, "ellipsoid 2:1.5:1", "disordered", 0);
  }
  if (parts & P_ENERGY) add_en("sphere bending E/(8 pi kappa)", "disordered", n, eb, 8 * PI);
  tt_mesh_free(mp);
  tt_sim_free(s);
}

/* ---------------------------------------------------------------- */
/* cylinder: the body plan's tube                                    */

typedef struct band { double lo, hi, mlo, mhi; } band;  /* projected, measured z */

/* measured vertex: z in [mlo, mhi] and every neighbour in [lo, hi] */
static int in_middle(const tt_mesh *m, const band *b, int v) {
  double z = m->x[3 * v + 2];
  if (z < b->mlo || z > b->mhi) return 0;
  int nb[TT_DEG_MAX], d = tt_mesh_ring(m, v, nb);
  for (int i = 0; i < d; i++) {
    double zj = m->x[3 * nb[i] + 2];
    if (zj < b->lo || zj > b->hi) return 0;
  }
  return 1;
}

/* axis (the centroid, along z) and mean radius of the band's vertices
** (measured ones only, or every one in [lo, hi]) */
static void band_axis(const tt_mesh *m, const band *b, int measured, double ax[2], double *r) {
  double sx = 0, sy = 0, sr = 0;
  long k = 0;
  for (int pass = 0; pass < 2; pass++) {
    for (int v = 0; v < m->nv; v++) {
      double z = m->x[3 * v + 2];
      if (measured ? !in_middle(m, b, v) : (z < b->lo || z > b->hi)) continue;
      if (pass == 0) { sx += m->x[3 * v]; sy += m->x[3 * v + 1]; k++; }
      else sr += hypot(m->x[3 * v] - ax[0], m->x[3 * v + 1] - ax[1]);
    }
    if (pass == 0) { ax[0] = sx / k; ax[1] = sy / k; }
  }
  *r = sr / k;
}

/* per measured vertex: c1 r - 1, c2 r, and the curvatures along the
** axial tangent n (H_ax = n.S n, exact 0) and the azimuthal one (H_az =
** 2H - H_ax, exact 1/r): H_ax r and H_az r - 1 (errors in 1/a0 alongside);
** the tube energies with the axial director (kperp 30, cperp 0 and
** 1/(2r); kpar 20, cpar 0) and the measured area into out[4] */
typedef struct tube_errs { errs c1, c2, ax, az; } tube_errs;

static void tube_measure(const tt_mesh *m, const tt_geom *g, const band *b, double r,
                         tube_errs *te, double *defects, double out[4]) {
  long nd = 0, k = 0;
  double area = 0, ep0 = 0, ep1 = 0, epar = 0;
  const double kperp = 30, kpar = 20;
  for (int v = 0; v < m->nv; v++) {
    if (!in_middle(m, b, v)) continue;
    double c1, c2;
    tt_geom_principal(g, m, v, &c1, &c2, NULL, NULL, NULL, NULL);
    err_add(&te->c1, c1 * r - 1, c1 - 1 / r);
    err_add(&te->c2, c2 * r, c2);
    const double *N = g->vn + TT_VN * v;
    double d[3] = {-N[2] * N[0], -N[2] * N[1], 1 - N[2] * N[2]};
    double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int i = 0; i < 3; i++) d[i] /= l;
    double h2, hp;
    tt_geom_2h_par(g, m, v, d, &h2, &hp);
    double av = N[3], hq = h2 - hp;
    err_add(&te->ax, hp * r, hp);
    err_add(&te->az, hq * r - 1, hq - 1 / r);
    area += av;
    ep0 += 0.5 * kperp * av * hq * hq;
    ep1 += 0.5 * kperp * av * (hq - 0.5 / r) * (hq - 0.5 / r);
    epar += 0.5 * kpar * av * hp * hp;
    nd += degree_defect(m, v);
    k++;
  }
  *defects = k ? (double)nd / (double)k : NAN;
  out[0] = ep0; out[1] = ep1; out[2] = epar; out[3] = area;
}

static void tube_rows(const char *mesh, int n, const tube_errs *te, double def) {
  add_geo("cylinder", mesh, "c1", n, &te->c1, def, NAN);
  add_geo("cylinder", mesh, "c2", n, &te->c2, def, NAN);
  add_geo("cylinder", mesh, "H_ax", n, &te->ax, def, NAN);
  add_geo("cylinder", mesh, "H_az", n, &te->az, def, NAN);
}

static void tube_energy_rows(const char *mesh, int n, double r, const double en4[4]) {
  add_en("tube perp E, cperp 0", mesh, n, en4[0], 0.5 * 30 / (r * r) * en4[3]);
  add_en("tube perp E, cperp 1/(2r)", mesh, n, en4[1], 0.5 * 30 / (4 * r * r) * en4[3]);
  add_en("tube par E / perp E (exact 0)", mesh, n, en4[2] / en4[0], 1.0);
  en[nen - 1].rel = en4[2] / en4[0];  /* the ratio itself is the error */
}

static void cylinder_part(const cfg *c, int n_want, int parts) {
  tt_hydra_opts o;
  tt_hydra_defaults(&o);
  o.n = n_want;
  o.length_ratio = 3.0;
  tt_mesh *m;
  int st = tt_build_hydra(&o, &m);
  tt_sim *s;
  if (st || (st = tt_sim_new(m, 2000 + (unsigned long)n_want, &s))) die("hydra", st);
  int n = s->m->nv;
  double L = o.length, en4[4], def;
  band b = {o.z_foot + 0.1 * L, o.z_cap - 0.1 * L, o.z_foot + 0.25 * L, o.z_cap - 0.25 * L};
  tube_errs te;
  memset(&te, 0, sizeof te);
  tube_measure(s->m, &s->g, &b, o.radius, &te, &def, en4);
  if (parts & P_GEOM) tube_rows("regular", n, &te, def);
  if (parts & P_ENERGY) tube_energy_rows("regular", n, o.radius, en4);

  set_kappa(s, 20.0);
  bu_tune(s, c->quick ? 3 : 5, 20);
  tt_sweeps(s, c->eq_sweeps, NULL);
  /* fluctuated: against the mean distance r of the measured vertices from
  ** their axis */
  memset(&te, 0, sizeof te);
  double defs = 0;
  for (int i = 0; i < c->samples; i++) {
    tt_sweeps(s, 10, NULL);
    double ax[2], r;
    band_axis(s->m, &b, 1, ax, &r);
    tube_measure(s->m, &s->g, &b, r, &te, &def, en4);
    defs += def;
  }
  if (parts & P_GEOM) tube_rows("fluctuated", n, &te, defs / c->samples);
  /* disordered: every vertex of [lo, hi] projected radially onto the
  ** cylinder of the band's mean radius about its axis */
  tt_mesh *mp;
  if ((st = tt_mesh_clone(s->m, &mp))) die("clone", st);
  double ax[2], r;
  band_axis(mp, &b, 0, ax, &r);
  for (int v = 0; v < n; v++) {
    double *x = mp->x + 3 * v;
    if (x[2] < b.lo || x[2] > b.hi) continue;
    double dx = x[0] - ax[0], dy = x[1] - ax[1], l = hypot(dx, dy);
    x[0] = ax[0] + r * dx / l;
    x[1] = ax[1] + r * dy / l;
  }
  tt_geom gp;
  if ((st = tt_geom_init(&gp, mp))) die("geometry", st);
  memset(&te, 0, sizeof te);
  tube_measure(mp, &gp, &b, r, &te, &def, en4);
  if (parts & P_GEOM) tube_rows("disordered", n, &te, def);
  if (parts & P_ENERGY) tube_energy_rows("disordered", n, r, en4);
  tt_geom_destroy(&gp);
  tt_mesh_free(mp);
  tt_sim_free(s);
}

/* ---------------------------------------------------------------- */
/* cost of the full model                                            */

static void full_cost(const cfg *c, int nu) {
  double R;
  tt_sim *s = icosphere_sim(nu, 3000 + (unsigned long)nu, &R);
  set_full(s, 1.0);
  bu_tune(s, c->quick ? 3 : 5, 20);
  tt_sweeps(s, c->eq_sweeps / 4, NULL);
  time_blocks(s, c->eq_sweeps / 10 > 0 ? c->eq_sweeps / 10 : 1, "full", 1);
  tt_sim_free(s);
}

/* ---------------------------------------------------------------- */
/* integrated autocorrelation time                                   */

typedef struct tau_est {
  double mean, tau, err, tau_bm, drift_z;
  long window;
  int ok;  /* window found before n / 4 */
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
  if (!(c0 > 0)) return r;  /* constant series */
  double t = 0.5;
  long M = 0;
  r.ok = 0;
  for (long lag = 1; lag < n / 4; lag++) {
    double ct = 0;
    for (long i = 0; i + lag < n; i++) ct += (x[i] - m) * (x[i + lag] - m);
    ct /= (double)(n - lag);
    t += ct / c0;
    if ((double)lag >= 6.0 * t) { M = lag; r.ok = 1; break; }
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
  m1 /= (double)h; m2 /= (double)h;
  double se = sqrt(2 * c0 * 2 * (t > 0.5 ? t : 0.5) / (double)h);
  r.drift_z = se > 0 ? (m2 - m1) / se : 0;
  return r;
}

/* run burn + n sweeps at the sim's current steps, recording E (and N+
** with a) per sweep; add the rows */
static void tau_point(const cfg *c, tt_sim *s, tt_activity *a, const char *model) {
  long n = s->dir ? c->tau_n : 2 * c->tau_n;  /* Helfrich sweeps are cheaper */
  double *xe = malloc(sizeof(double) * (size_t)n), *xp = a ? malloc(sizeof(double) * (size_t)n) : NULL;
  if (!xe || (a && !xp)) die("tau", TT_ENOMEM);
  for (long i = 0; i < c->tau_burn; i++) {
    tt_sweep(s);
    if (a) tt_activity_step(a, s);
  }
  long long a0[TT_NMOVE], t0[TT_NMOVE];
  memcpy(a0, s->acc, sizeof a0); memcpy(t0, s->att, sizeof t0);
  double t1 = bu_cpu();
  for (long i = 0; i < n; i++) {
    tt_sweep(s);
    if (a) { tt_activity_step(a, s); xp[i] = a->nplus; }
    xe[i] = tt_sim_energy(s);
  }
  double ts = (bu_cpu() - t1) / (double)n;
  for (int o = 0; o < (a ? 2 : 1); o++) {
    tau_est t = autocorr(o ? xp : xe, n);
    if (ntau >= MAXROWS) break;
    tau_row *r = &tau[ntau++];
    *r = (tau_row){model, o ? "N+" : "E", s->m->nv, n, s->sigma, s->dir ? s->sigma_phi : NAN,
                   {0, 0, 0}, ts, t.mean, t.tau, t.err, t.tau_bm, t.drift_z, t.window, t.ok};
    for (int k = 0; k < TT_NMOVE; k++) r->acc[k] = bu_rate(s, k, a0, t0);
    progress("tau %s sigma %.3f sigma_phi %.2f %s: tau %.1f +- %.1f (bm %.1f) sweeps, %.3g ms/sweep, drift_z %.1f",
             model, s->sigma, s->dir ? s->sigma_phi : 0.0, r->obs, t.tau, t.err, t.tau_bm, ts * 1e3, t.drift_z);
  }
  free(xe);
  free(xp);
}

static void tau_part(const cfg *c) {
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
  tt_sweeps(s, c->tau_eq, NULL);
  for (int i = 0; i < nsig; i++) {
    s->sigma = sig[i];
    tau_point(c, s, NULL, "Helfrich");
  }
  tt_sim_free(s);
  /* nematic vesicle with activity: the paper's moduli, every vertex in the
  ** zone, active ones preferring the sphere's own curvature (c_on = 1/R:
  ** a stationary state, no tubes), N0+/N = 0.6 */
  s = icosphere_sim(c->tau_nu, 4001, &R);
  set_full(s, 0.0);
  int nv = s->m->nv, *zone = malloc(sizeof(int) * (size_t)nv);
  if (!zone) die("tau", TT_ENOMEM);
  for (int v = 0; v < nv; v++) zone[v] = v;
  tt_activity *a;
  int st = tt_activity_new(s, zone, nv, &a);
  free(zone);
  if (st) die("activity", st);
  for (int v = 0; v < nv; v++) a->c_on[v] = 1.0 / R;
  a->n0plus = 0.6 * nv;
  if ((st = tt_activity_randomize(a, s, (int)lround(0.6 * nv)))) die("activity", st);
  for (long i = 0; i < c->tau_eq; i++) {
    tt_sweep(s);
    tt_activity_step(a, s);
  }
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
  tt_activity_free(a);
  tt_sim_free(s);
}

/* ---------------------------------------------------------------- */
/* slow extremes                                                     */

static int all_finite(const tt_sim *s) {
  const tt_mesh *m = s->m;
  size_t nv = (size_t)m->nv, ne = (size_t)m->ne, nf = (size_t)m->nf;
  struct { const double *p; size_t n; } a[] = {
    {m->x, 3 * nv}, {s->g.fn, TT_FN * nf}, {s->g.ed, TT_ED * ne}, {s->g.vn, TT_VN * nv},
    {s->eb, nv}, {s->e, TT_NENERGY}, {s->dir, s->dir ? 3 * nv : 0},
    {s->ea, s->ea ? 2 * nv : 0}, {s->ell, s->ell ? ne : 0}};
  for (size_t k = 0; k < sizeof a / sizeof a[0]; k++)
    for (size_t i = 0; i < a[k].n; i++)
      if (!isfinite(a[k].p[i])) return 0;
  return 1;
}

static void slow_case(const cfg *c, const char *what, int full, int activity) {
  double R;
  tt_sim *s = icosphere_sim(70, 5000 + (unsigned long)(2 * full + activity), &R);
  if (full) set_full(s, 1.0); else set_kappa(s, 20.0);
  tt_activity *a = NULL;
  if (activity) {
    int nv = s->m->nv, *zone = malloc(sizeof(int) * (size_t)nv);
    if (!zone) die("slow", TT_ENOMEM);
    for (int v = 0; v < nv; v++) zone[v] = v;
    int st = tt_activity_new(s, zone, nv, &a);
    free(zone);
    if (st || (st = tt_activity_randomize(a, s, nv / 2))) die("activity", st);
    a->n0plus = 0.5 * nv;
  }
  const char *res = "ok";
  char msg[256];
  long long a0[TT_NMOVE], t0[TT_NMOVE];
  memcpy(a0, s->acc, sizeof a0); memcpy(t0, s->att, sizeof t0);
  double t1 = bu_cpu();
  for (long i = 0; i < c->slow_sweeps; i++) {
    tt_sweep(s);
    if (a) tt_activity_step(a, s);
    if ((i + 1) % 25 == 0 && !all_finite(s)) { res = "FAIL: non-finite value"; break; }
  }
  double secs = bu_cpu() - t1, drift = fx_energy_drift(s);
  if (strcmp(res, "ok") == 0) {
    if (!all_finite(s)) res = "FAIL: non-finite value";
    else if (tt_mesh_check(s->m, 1, msg, sizeof msg) != TT_OK) res = "FAIL: tt_mesh_check";
    else if (fx_brute_check(s->m)) res = "FAIL: brute-force check";
    else if (!(drift < 1e-9)) res = "FAIL: energy drift";
  }
  if (nslow < MAXROWS) {
    slow_row *r = &slow[nslow++];
    *r = (slow_row){what, s->m->nv, c->slow_sweeps, secs, drift, {0, 0, 0}, res};
    for (int k = 0; k < TT_NMOVE; k++) {
      r->acc[k] = bu_rate(s, k, a0, t0);
      if (s->att[k] > t0[k] && !(r->acc[k] >= 0 && r->acc[k] <= 1)) r->result = "FAIL: acceptance";
    }
  }
  progress("slow %s: %s", what, res);
  tt_activity_free(a);
  tt_sim_free(s);
}

/* ---------------------------------------------------------------- */
/* output                                                            */

static FILE *open_out(const cfg *c, const char *name) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s", c->out, name);
  FILE *f = fopen(path, "w");
  if (!f) { fprintf(stderr, "tt_tradeoff: cannot write %s: %s\n", path, strerror(errno)); exit(1); }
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
    if (d < bd) { bd = d; best = cost[i].med; }
  }
  return best * n * 1e-9;  /* CPU seconds per sweep */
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

static void write_all(const cfg *c) {
  char b1[32], b2[32], b3[32], b4[32];
  FILE *md = open_out(c, "tradeoff.md");
  fprintf(md, "# tentacle: speed against accuracy (%s run)\n\n", c->quick ? "quick" : "full");
  if (ngeo) {
    FILE *f = open_out(c, "geometry.csv");
    fprintf(f, "shape,mesh,quantity,N,measured,mean_err,rms_err,max_abs_err,rms_err_per_a0,defect_frac,steiner_err\n");
    fprintf(md, "## Curvature errors\n\n"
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
    fprintf(md, "| shape | mesh | qty | N | measured | mean err | RMS err | max err | RMS /a0 | defects | Steiner |\n");
    fprintf(md, "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    for (int i = 0; i < ngeo; i++) {
      const geo_row *g = &geo[i];
      fprintf(f, "%s,%s,%s,%d,%d,%.6g,%.6g,%.6g,%.6g,%.4g,%.6g\n", g->shape, g->mesh, g->qty, g->n,
              g->count, g->mean, g->rms, g->max, g->rms_abs, g->defects, g->steiner);
      fprintf(md, "| %s | %s | %s | %d | %d | %s | %s | %s | %.3g | %.2f | %s |\n", g->shape, g->mesh,
              g->qty, g->n, g->count, pct(b1, 32, g->mean), upct(b2, 32, g->rms),
              upct(b3, 32, g->max), g->rms_abs, g->defects, pct(b4, 32, g->steiner));
    }
    fclose(f);
    fprintf(md, "\n");
  }
  if (nen) {
    FILE *f = open_out(c, "energy.csv");
    fprintf(f, "quantity,mesh,N,value,exact,rel_err\n");
    fprintf(md, "## Energy errors\n\nsphere: bending energy over 8 pi kappa; tube: the middle half "
                "of the body plan's cylinder (L = 3R) with axial directors, kperp 30, against "
                "kperp/2 (1/r - cperp)^2 times the measured vertices' area; the par/perp row is "
                "the ratio itself (exact 0).\n\n");
    fprintf(md, "| quantity | mesh | N | value | exact | error |\n| --- | --- | ---: | ---: | ---: | ---: |\n");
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
    fprintf(f, "model,N,ns_per_vertex_sweep,min,max,sweeps_per_s,acc_shift,acc_rotate,acc_flip,sigma,sigma_phi\n");
    fprintf(md, "## Cost\n\nCPU ns per vertex per sweep (median of 5 blocks, min-max), sweeps per "
                "CPU second; steps tuned to ~50%% shift and ~40%% rotation acceptance. Helfrich: "
                "kappa 20; full: kappa 10, kpar 20, kperp 30, cperp 1, eps_LL 6.\n\n");
    fprintf(md, "| model | N | ns/vertex/sweep | min-max | sweeps/s | acc shift | acc rot | acc flip | sigma | sigma_phi |\n");
    fprintf(md, "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    for (int i = 0; i < ncost; i++) {
      const cost_row *r = &cost[i];
      double sps = 1e9 / (r->med * r->n);
      fprintf(f, "%s,%d,%.1f,%.1f,%.1f,%.4g,%.4f,%.4f,%.4f,%.4f,%.4f\n", r->model, r->n, r->med,
              r->lo, r->hi, sps, r->acc[0], r->acc[1], r->acc[2], r->sigma, r->sigma_phi);
      fmt_g(b1, 32, r->sigma_phi);
      fprintf(md, "| %s | %d | %.0f | %.0f-%.0f | %.4g | %.3f | %s | %.4f | %.3f | %s |\n", r->model,
              r->n, r->med, r->lo, r->hi, sps, r->acc[0],
              isnan(r->acc[1]) ? "-" : (snprintf(b2, 32, "%.3f", r->acc[1]), b2), r->acc[2],
              r->sigma, b1);
    }
    fclose(f);
    fprintf(md, "\n");
  }
  if (ntau) {
    FILE *f = open_out(c, "tau.csv");
    fprintf(f, "model,observable,N,sweeps,sigma,sigma_phi,acc_shift,acc_rotate,acc_flip,cpu_s_per_sweep,"
               "mean,tau_sweeps,tau_err,window,tau_batch_means,tau_cpu_s,eff_samples_per_cpu_s,"
               "eff_samples_per_cpu_s_batch_means,drift_z,window_ok\n");
    fprintf(md, "## Statistical efficiency\n\nIntegrated autocorrelation time tau (Sokal's automatic "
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
    fprintf(md, "| model | obs | N | sigma | sigma_phi | acc shift | acc rot | tau (sweeps) | tau (batch) | ms/sweep | tau (CPU s) | eff. samples/s | (batch) | drift z |\n");
    fprintf(md, "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    for (int i = 0; i < ntau; i++) {
      const tau_row *r = &tau[i];
      double tc = r->tau * r->t_sweep, ess = 1.0 / (2 * tc), essb = 1.0 / (2 * r->tau_bm * r->t_sweep);
      fprintf(f, "%s,%s,%d,%ld,%.4f,%.4f,%.4f,%.4f,%.4f,%.6g,%.9g,%.4g,%.3g,%ld,%.4g,%.4g,%.4g,%.4g,%.3g,%d\n",
              r->model, r->obs, r->n, r->sweeps, r->sigma, r->sigma_phi, r->acc[0], r->acc[1],
              r->acc[2], r->t_sweep, r->mean, r->tau, r->tau_err, r->window, r->tau_bm, tc, ess,
              essb, r->drift_z, r->ok);
      fmt_g(b1, 32, r->sigma_phi);
      fprintf(md, "| %s | %s | %d | %.3g | %s | %.3f | %s | %.1f ± %.1f%s | %.1f | %.3g | %.3g | %.0f | %.0f | %+.1f |\n",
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
    fprintf(md, "## Extremes too slow for the unit tests\n\nAfter the sweeps: every number "
                "finite, tt_mesh_check with geometry, the all-pairs brute-force check, running "
                "energy against a full recomputation (< 1e-9), acceptance in [0, 1].\n\n");
    fprintf(md, "| case | N | sweeps | CPU s | drift | acc shift | acc rot | acc flip | result |\n");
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
  fprintf(sm, "| N | ms/sweep Helfrich | ms/sweep full | sphere H RMS reg / dis | sphere <H R_V> - 1 fluct (scatter /a0) "
              "| ellipsoid H RMS reg / dis | cyl. c1 RMS reg / dis | cyl. c2 r RMS reg / dis | sphere E reg / dis "
              "| tube E reg / dis |\n");
  fprintf(sm, "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  fprintf(pd, "# N_sphere cpu_s_per_sweep_helfrich sphereH_rms_reg sphereH_rms_dis ellH_rms_reg ellH_rms_dis "
              "N_cyl cpu_s_cyl c1_rms_reg c1_rms_dis sphereE_reg sphereE_dis tubeE_reg tubeE_dis "
              "sphereH_fluct_mean cpu_s_per_sweep_full sphereH_mean_reg sphereH_mean_dis\n");
  for (int k = 0;; k++) {
    const geo_row *sr = find_geo("sphere", "regular", "H", k), *sd = find_geo("sphere", "disordered", "H", k),
                  *sf = find_geo("sphere", "fluctuated", "H", k), *er = find_geo("ellipsoid", "regular", "H", k),
                  *ed = find_geo("ellipsoid", "disordered", "H", k), *cr = find_geo("cylinder", "regular", "c1", k),
                  *cd = find_geo("cylinder", "disordered", "c1", k), *qr = find_geo("cylinder", "regular", "c2", k),
                  *qd = find_geo("cylinder", "disordered", "c2", k);
    const en_row *esr = find_en("sphere bending E/(8 pi kappa)", "regular", k),
                 *esd = find_en("sphere bending E/(8 pi kappa)", "disordered", k),
                 *etr = find_en("tube perp E, cperp 0", "regular", k),
                 *etd = find_en("tube perp E, cperp 0", "disordered", k);
    if (!sr && !esr && !cr && !etr) break;
    int n = sr ? sr->n : esr ? esr->n : 0, nc = cr ? cr->n : etr ? etr->n : 0;
    double ch = n ? cost_at("Helfrich", n) : NAN, cf = n ? cost_at("full", n) : NAN;
    char c1[32], c2[32], c3[32], c5[32], c6[32], c7[32], c8[32], c9[32], c10[32], c11[32],
        c12[32], c13[32];
    fprintf(sm, "| %d (cyl. %d) | %.3g | %.3g | %s / %s | %s (%.3g) | %s / %s | %s / %s | %s / %s | %s / %s | %s / %s |\n",
            n, nc, ch * 1e3, cf * 1e3, upct(c1, 32, sr ? sr->rms : NAN), upct(c2, 32, sd ? sd->rms : NAN),
            pct(c3, 32, sf ? sf->mean : NAN), sf ? sf->rms_abs : NAN,
            upct(c5, 32, er ? er->rms : NAN), upct(c6, 32, ed ? ed->rms : NAN),
            upct(c7, 32, cr ? cr->rms : NAN), upct(c8, 32, cd ? cd->rms : NAN),
            upct(c9, 32, qr ? qr->rms : NAN), upct(c10, 32, qd ? qd->rms : NAN),
            pct(c11, 32, esr ? esr->rel : NAN), pct(c12, 32, esd ? esd->rel : NAN),
            pct(c13, 32, etr ? etr->rel : NAN), pct(b1, 32, etd ? etd->rel : NAN));
    fprintf(pd, "%d %.6g %.6g %.6g %.6g %.6g %d %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g\n", n, ch,
            sr ? sr->rms : NAN, sd ? sd->rms : NAN, er ? er->rms : NAN, ed ? ed->rms : NAN, nc,
            nc ? cost_at("Helfrich", nc) : NAN, cr ? cr->rms : NAN, cd ? cd->rms : NAN,
            esr ? fabs(esr->rel) : NAN, esd ? fabs(esd->rel) : NAN, etr ? fabs(etr->rel) : NAN,
            etd ? fabs(etd->rel) : NAN, sf ? fabs(sf->mean) : NAN, cf, sr ? fabs(sr->mean) : NAN,
            sd ? fabs(sd->mean) : NAN);
  }
  fclose(sm);
  fclose(pd);
}

/* ---------------------------------------------------------------- */
/* main                                                              */

static int parse_parts(const char *s) {
  static const struct { const char *name; int bit; } names[] = {
    {"geom", P_GEOM}, {"energy", P_ENERGY}, {"cost", P_COST}, {"tau", P_TAU}, {"slow", P_SLOW},
    {"all", P_ALL}};
  int bits = 0;
  char buf[256];
  snprintf(buf, sizeof buf, "%s", s);
  for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    int found = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
      if (!strcmp(tok, names[i].name)) { bits |= names[i].bit; found = 1; }
    if (!found) {
      fprintf(stderr, "tt_tradeoff: unknown part '%s' (parts: geom, energy, cost, tau, slow, all)\n", tok);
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
      fprintf(stderr, "usage: tt_tradeoff [--quick] [--out DIR] [--parts geom,energy,cost,tau,slow]\n");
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
