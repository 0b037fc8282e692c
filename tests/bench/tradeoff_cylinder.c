/*
** tradeoff_cylinder.c: curvature and anisotropic energy errors on the body
** plan's tube, regular, fluctuated and disordered (tt_tradeoff; tradeoff.c
** has the overview).
*/
#define _POSIX_C_SOURCE 200809L
#include "tradeoff.h"

#include <string.h>

typedef struct band {
  double lo, hi, mlo, mhi;
} band; /* projected, measured z */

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
      if (pass == 0) {
        sx += m->x[3 * v];
        sy += m->x[3 * v + 1];
        k++;
      } else sr += hypot(m->x[3 * v] - ax[0], m->x[3 * v + 1] - ax[1]);
    }
    if (pass == 0) {
      ax[0] = sx / k;
      ax[1] = sy / k;
    }
  }
  *r = sr / k;
}

/* per measured vertex: c1 r - 1, c2 r, and the curvatures along the
** axial tangent n (H_ax = n.S n, exact 0) and the azimuthal one (H_az =
** 2H - H_ax, exact 1/r): H_ax r and H_az r - 1 (errors in 1/a0 alongside);
** the tube energies with the axial director (kperp 30, c_perp 0 and
** 1/(2r); kpar 20, c_par 0) and the measured area into out[4] */
typedef struct tube_errs {
  errs c1, c2, ax, az;
} tube_errs;

static void tube_measure(const tt_mesh *m, const tt_geom *g, const band *b, double r, tube_errs *te,
                         double *defects, double out[4]) {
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
  out[0] = ep0;
  out[1] = ep1;
  out[2] = epar;
  out[3] = area;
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
  en[nen - 1].rel = en4[2] / en4[0]; /* the ratio itself is the error */
}

void cylinder_part(const cfg *c, int n_want, int parts) {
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
  tt_sim_run(s, c->eq_sweeps, 0, NULL);
  /* fluctuated: against the mean distance r of the measured vertices from
  ** their axis */
  memset(&te, 0, sizeof te);
  double defs = 0;
  for (int i = 0; i < c->samples; i++) {
    tt_sim_run(s, 10, 0, NULL);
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
