/*
** tradeoff_sphere.c: curvature and bending energy errors on spheres and
** ellipsoids, regular, fluctuated and disordered, and the Helfrich cost of
** the same sphere (tt_tradeoff; tradeoff.c has the overview).
*/
#define _POSIX_C_SOURCE 200809L
#include "tradeoff.h"

#include <string.h>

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
    gg += g[k] * g[k];
    gdg += g[k] * d[k] * g[k];
    tr += d[k];
  }
  return (gg * tr - gdg) / (2 * gg * sqrt(gg));
}

/* the polyhedron's total mean curvature (1/2) sum_e l_e theta_e, theta_e
** the signed exterior dihedral angle, from a fresh geometry */
static double steiner(const tt_geom *g, const tt_mesh *m) {
  double t = 0;
  for (int e = 0; e < m->ne; e++) {
    const double *q = g->ed + TT_ED * e;
    const double *n1 = g->fn + TT_FN * m->he_face[2 * e],
                 *n2 = g->fn + TT_FN * m->he_face[2 * e + 1];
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

/* semi-axes over R of the ellipsoids: a valid simulation mesh (every
** tether of the scaled icosphere stays below sqrt 3; the builder's edges
** span 1.02 to 1.50, and 1.50 * 1.15 < sqrt 3), and a strongly anisotropic
** one whose scaled tethers reach ~3 (geometry only, not a valid state) */
const double ELL_AX[3] = {1.15, 1.075, 1.0};
static const double ELL2_AX[3] = {2.0, 1.5, 1.0};

/* H errors (H R - 1 on spheres, H / H_exact - 1 on ellipsoids; in 1/a0
** H - H_exact) of a mesh whose vertices lie on the sphere of radius R (ax
** == NULL) or on the ellipsoid with semi-axes R ax, both about the
** origin; the bending energy at kappa 1 into *ebend (may be NULL) */
static void surface_errors(const tt_mesh *m, const tt_geom *g, double R, const double *ax, errs *e,
                           double *defects, double *ebend) {
  double A[3] = {R, R, R};
  if (ax)
    for (int k = 0; k < 3; k++) A[k] = R * ax[k];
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

/* sphere of frequency nu: regular sphere and ellipsoids, then at kappa
** 20: the Helfrich cost, raw fluctuated snapshots, and the thermal
** triangulation projected back onto the sphere and the ellipsoids */
void sphere_part(const cfg *c, int nu, int parts) {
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
  tt_sim_run(s, c->eq_sweeps / 2, 0, NULL);
  long blk = c->eq_sweeps / 10 > 0 ? c->eq_sweeps / 10 : 1;
  time_blocks(s, blk, "Helfrich", parts & P_COST);
  if (!(parts & (P_GEOM | P_ENERGY))) {
    tt_sim_free(s);
    return;
  }

  /* fluctuated: H R_V - 1, R_V the radius of the enclosed volume */
  errs ef = {0, 0, 0, 0, 0};
  double stein = 0, defs = 0;
  for (int i = 0; i < c->samples; i++) {
    tt_sim_run(s, 10, 0, NULL);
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
    for (int k = 0; k < 3; k++) {
      u[k] = x[k] - cc[k];
      l += u[k] * u[k];
    }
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
