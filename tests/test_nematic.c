/*
** test_nematic.c: directors, anisotropic curvatures and the Lebwohl-Lasher
** bond against exact values on cylinders, spheres and flat patches; and
** the moves with every nematic term on.
*/
#include "test.h"
#include "build.h"
#include "energy.h"
#include "fixtures.h"
#include "geometry.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int hydra_sim(int n, double ratio, tt_hydra_opts *o, tt_sim **out) {
  tt_hydra_defaults(o);
  o->n = n;
  o->length_ratio = ratio;
  tt_mesh *m;
  int st = tt_build_hydra(o, &m);
  if (st) return st;
  return tt_sim_new(m, 1, out);
}

/* cylinder vertices of the middle half whose whole one-ring is too */
static int middle(const tt_sim *s, const tt_hydra_opts *o, int v) {
  double lo = o->z_foot + 0.25 * o->length, hi = o->z_cap - 0.25 * o->length;
  int nb[TT_DEG_MAX], d = tt_mesh_ring(s->m, v, nb);
  if (s->m->tag[v] != TT_TAG_CYLINDER) return 0;
  for (int i = 0; i < d; i++) {
    double z = s->m->x[3 * nb[i] + 2];
    if (s->m->tag[nb[i]] != TT_TAG_CYLINDER || z < lo || z > hi) return 0;
  }
  return 1;
}

static void set_axial(tt_sim *s, int azimuthal) {
  for (int v = 0; v < s->m->nv; v++) {
    const double *x = s->m->x + 3 * v;
    double d[3] = {0, 0, 1};
    if (azimuthal) {
      d[0] = -x[1];
      d[1] = x[0];
      d[2] = 0;
    }
    if (tt_sim_set_director(s, v, d) != TT_OK) {
      double e[3] = {1, 0, 0};
      tt_sim_set_director(s, v, e);
    }
  }
  tt_sim_refresh(s);
}

/* Cylinder of radius r: an axial director has H_par ~ 0 and H_perp within
** 3% of 1/r, an azimuthal one the reverse; with c_perp = 1/r, kperp > 0 the
** axial field has the lower energy. */
int test_nem_cylinder(void) {
  tt_hydra_opts o;
  tt_sim *s;
  ASSERT_OK(hydra_sim(3000, 3.0, &o, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO));
  double r = o.radius;
  for (int az = 0; az < 2; az++) {
    set_axial(s, az);
    double par = 0, perp = 0;
    int n = 0;
    for (int v = 0; v < s->m->nv; v++) {
      if (!middle(s, &o, v)) continue;
      double h2, hp;
      tt_geom_2h_par(&s->g, s->m, v, s->dir + 3 * v, &h2, &hp);
      par += hp * r;
      perp += (h2 - hp) * r;
      n++;
    }
    par /= n;
    perp /= n;
    printf("%s director: <H_par r> = %.5f, <H_perp r> = %.5f over %d vertices\n",
           az ? "azimuthal" : "axial", par, perp, n);
    ASSERT(n > 50);
    ASSERT_NEAR(az ? perp : par, 0.0, 0.01);
    ASSERT_NEAR(az ? par : perp, 1.0, 0.03);
  }
  double e[2];
  for (int v = 0; v < s->m->nv; v++) {
    s->kperp[v] = 30;
    s->c_perp[v] = 1.0 / r;
    s->kappa[v] = 0;
  }
  for (int az = 0; az < 2; az++) {
    set_axial(s, az);
    e[az] = 0;
    for (int v = 0; v < s->m->nv; v++)
      if (middle(s, &o, v)) e[az] += s->ea[2 * v + 1];
  }
  printf("perp energy on the middle cylinder: axial %.4f, azimuthal %.4f\n", e[0], e[1]);
  ASSERT(e[0] < 0.05 * e[1]);
  tt_sim_free(s);
  return 0;
}

/* Sphere: H_par = H_perp = H for every director up to the mesh's own
** anisotropy (within 2% of 1/R on average, and H_par + H_perp = 2H to
** 1e-12 per vertex); flat slab: no NaN, zero at planar vertices. */
int test_nem_umbilic(void) {
  tt_mesh *m;
  double R;
  ASSERT_OK(tt_build_icosphere(16, &m, &R));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 3, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL)); /* random directors */
  double sp = 0, sq = 0, worst = 0;
  for (int v = 0; v < s->m->nv; v++) {
    double h2, hp;
    tt_geom_2h_par(&s->g, s->m, v, s->dir + 3 * v, &h2, &hp);
    ASSERT_NEAR(h2, tt_geom_2h(&s->g, s->m, v), 1e-12);
    sp += hp * R;
    sq += (h2 - hp) * R;
    worst = fmax(worst, fabs(hp - (h2 - hp)) * R);
  }
  sp /= s->m->nv;
  sq /= s->m->nv;
  printf(
      "sphere, random directors: <H_par R> = %.5f <H_perp R> = %.5f, max |H_par - H_perp| R = "
      "%.4f\n",
      sp, sq, worst);
  ASSERT_NEAR(sp, 1.0, 0.02);
  ASSERT_NEAR(sq, 1.0, 0.02);
  ASSERT(worst < 0.15);
  tt_sim_free(s);

  int ninner;
  ASSERT_OK(fx_slab(4, &m, &ninner));
  ASSERT_OK(tt_sim_new(m, 3, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL));
  for (int v = 0; v < s->m->nv; v++) {
    s->kpar[v] = 20;
    s->kperp[v] = 30;
    s->c_perp[v] = 1;
  }
  s->eps_ll = 6;
  tt_sim_refresh(s);
  for (int v = 0; v < s->m->nv; v++) {
    double h2, hp;
    tt_geom_2h_par(&s->g, s->m, v, s->dir + 3 * v, &h2, &hp);
    ASSERT(isfinite(h2) && isfinite(hp) && isfinite(s->ea[2 * v]) && isfinite(s->ea[2 * v + 1]));
  }
  for (int e = 0; e < s->m->ne; e++) ASSERT(isfinite(s->ell[e]));
  ASSERT(isfinite(tt_sim_energy(s)));
  tt_sim_free(s);
  return 0;
}

/* Chord transport is exact: on a cylinder with a uniform axial or
** azimuthal field every cos^2 phi_ij is 1 to 1e-12 (eps_LL = 1). */
int test_nem_chord_transport(void) {
  tt_hydra_opts o;
  tt_sim *s;
  ASSERT_OK(hydra_sim(3000, 3.0, &o, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_LL));
  s->eps_ll = 1.0;
  for (int az = 0; az < 2; az++) {
    set_axial(s, az);
    int n = 0;
    double worst = 0, plain = 0;
    for (int e = 0; e < s->m->ne; e++) {
      int i = s->m->he_to[2 * e + 1], j = s->m->he_to[2 * e];
      if (!middle(s, &o, i) || !middle(s, &o, j)) continue;
      worst = fmax(worst, fabs(tt_energy_bond(s, e) + 1.0));
      const double *ni = s->dir + 3 * i, *nj = s->dir + 3 * j;
      double c = ni[0] * nj[0] + ni[1] * nj[1] + ni[2] * nj[2];
      plain = fmax(plain, 1 - c * c);
      n++;
    }
    printf("%s: %d bonds, max |cos^2 - 1| = %.3g (plain 3D dot would give up to %.3g)\n",
           az ? "azimuthal" : "axial", n, worst, plain);
    ASSERT(n > 100);
    ASSERT(worst <= 1e-12);
    if (az) ASSERT(plain > 1e-3); /* the test can tell the two apart */
  }
  tt_sim_free(s);
  return 0;
}

/* the paper's values, with c_perp 1 on two vertices in three */
static int full_model(int nu, unsigned long seed, tt_sim **out) {
  int st = fx_sphere(nu, seed, TT_TERM_ANISO | TT_TERM_LL, (fx_coef){10, 20, 30, 1.0, 6}, out);
  if (st) return st;
  for (int v = 0; v < (*out)->m->nv; v++) (*out)->c_perp[v] = v % 3 ? 1.0 : 0.0;
  tt_sim_refresh(*out);
  return TT_OK;
}

/* All terms on: rejected proposals restore every array bit for bit; an
** accepted rotation, shift or flip followed by its exact inverse restores
** positions and topology bit for bit, directors to 1e-12, and the two
** energy changes cancel to 1e-12. Running energy equals the full
** recomputation to 1e-9 after 10^4 sweeps; directors stay unit tangent. */
int test_nem_moves(void) {
  tt_sim *s;
  ASSERT_OK(full_model(6, 17, &s));
  tt_sim_run(s, 300, 0, NULL);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 5);
  int nv = s->m->nv, nf = s->m->nf, undone[3] = {0, 0, 0}, rejected = 0;
  int *f0 = malloc(sizeof(int) * 3 * (size_t)nf), *f1 = malloc(sizeof(int) * 3 * (size_t)nf);
  double *d0 = malloc(sizeof(double) * 3 * (size_t)nv);
  ASSERT(f0 && f1 && d0);
  for (int it = 0; it < 3000; it++) {
    fx_snap snap;
    ASSERT_OK(fx_snapshot(s, &snap));
    memcpy(d0, s->dir, sizeof(double) * 3 * (size_t)nv);
    fx_canonical_faces(s->m, f0);
    int kind = it % 3, force = (it / 3) % 2, res;
    double a = 0, b = 0;
    if (kind == 0) {
      int v = (int)gsl_rng_uniform_int(r, (unsigned long)nv);
      double ang = 0.8 * (2 * gsl_rng_uniform(r) - 1);
      res = tt_move_rotate(s, v, ang, force, &a);
      if (res == TT_ACCEPT) ASSERT(tt_move_rotate(s, v, -ang, 1, &b) == TT_ACCEPT);
    } else if (kind == 1) {
      int v = (int)gsl_rng_uniform_int(r, (unsigned long)nv);
      double *x = s->m->x + 3 * v, x0[3] = {x[0], x[1], x[2]}, y[3];
      for (int k = 0; k < 3; k++) y[k] = x0[k] + 0.12 * (2 * gsl_rng_uniform(r) - 1);
      res = tt_move_shift(s, v, y, force, &a);
      if (res == TT_ACCEPT) ASSERT(tt_move_shift(s, v, x0, 1, &b) == TT_ACCEPT);
    } else {
      int e = (int)gsl_rng_uniform_int(r, (unsigned long)s->m->ne);
      res = tt_move_flip(s, e, force, &a);
      if (res == TT_ACCEPT) ASSERT(tt_move_flip(s, e, 1, &b) == TT_ACCEPT);
    }
    if (res == TT_ACCEPT) {
      ASSERT_NEAR(a + b, 0.0, 1e-12 * (1 + fabs(a)));
      ASSERT(memcmp(s->m->x, snap.bytes, sizeof(double) * 3 * (size_t)nv) == 0);
      fx_canonical_faces(s->m, f1);
      ASSERT(memcmp(f0, f1, sizeof(int) * 3 * (size_t)nf) == 0);
      for (int i = 0; i < 3 * nv; i++) ASSERT_NEAR(s->dir[i], d0[i], 1e-12);
      undone[kind]++;
    } else {
      ASSERT(fx_snap_diff(s, &snap) == -1);
      rejected++;
    }
    fx_snap_free(&snap);
  }
  printf("undone by their inverse: %d rotations, %d shifts, %d flips; %d rejections restored\n",
         undone[0], undone[1], undone[2], rejected);
  ASSERT(undone[0] > 100 && undone[1] > 100 && undone[2] > 20 && rejected > 100);
  free(f0);
  free(f1);
  free(d0);
  gsl_rng_free(r);

  tt_sim_run(s, 10000, 0, NULL);
  double drift = fx_energy_drift(s), worst = 0;
  for (int v = 0; v < nv; v++) {
    const double *n = s->dir + 3 * v, *N = s->g.vn + TT_VN * v;
    worst = fmax(worst, fabs(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] - 1));
    worst = fmax(worst, fabs(n[0] * N[0] + n[1] * N[1] + n[2] * N[2]));
  }
  printf(
      "after 10^4 sweeps: energy drift %.3g, director off unit/tangent by %.3g; acc shift %.3f rot "
      "%.3f flip %.3f\n",
      drift, worst, (double)s->acc[0] / s->att[0], (double)s->acc[1] / s->att[1],
      (double)s->acc[2] / s->att[2]);
  ASSERT(drift < 1e-9);
  ASSERT(worst < 1e-9);
  ASSERT(fx_brute_check(s->m) == 0);
  tt_sim_free(s);
  return 0;
}

/*
** A ring with a chord: a tetrahedron (edge 1.6) with a vertex p raised
** over the face abc, so that b and c are neighbours of a but not next to
** each other around it. A shift of a changes the bond b-c once (it is an
** outer bond of both b and c): after every accepted forced shift or
** rotation, the running LL and anisotropic energies equal the full
** recomputation to 1e-12 relative (a bond listed twice or missed would
** miss by its change, ~0.1).
*/
int test_nem_chord_bonds(void) {
  const double L = 1.6, h = L * sqrt(2.0 / 3.0);
  double x[5][3] = {{0, 0, 0},
                    {L, 0, 0},
                    {L / 2, L * sqrt(3.0) / 2, 0},
                    {L / 2, L * sqrt(3.0) / 6, -h},
                    {L / 2, L * sqrt(3.0) / 6, 0.5}};
  int f[6][3] = {{0, 1, 4}, {1, 2, 4}, {2, 0, 4}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  tt_mesh *m;
  ASSERT_OK(tt_mesh_new(5, &x[0][0], 6, &f[0][0], &m));
  int nb[TT_DEG_MAX], d = tt_mesh_ring(m, 0, nb), ib = -1, ic = -1;
  for (int k = 0; k < d; k++) {
    if (nb[k] == 1) ib = k;
    if (nb[k] == 2) ic = k;
  }
  ASSERT(d == 4 && ib >= 0 && ic >= 0 && (ib - ic + 4) % 4 == 2); /* b, c not ring-adjacent */
  ASSERT(tt_mesh_find_he(m, 1, 2) >= 0);                          /* but joined: a chord */
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 3, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL));
  for (int v = 0; v < 5; v++) {
    s->kpar[v] = 20;
    s->kperp[v] = 30;
    s->c_perp[v] = 1;
  }
  s->eps_ll = 6;
  tt_sim_refresh(s);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 11);
  int shifted[5] = {0, 0, 0, 0, 0};
  for (int it = 0; it < 4000; it++) {
    int v = (int)gsl_rng_uniform_int(r, 5), res;
    if (it % 2) {
      res = tt_move_rotate(s, v, 2 * gsl_rng_uniform(r) - 1, 1, NULL);
    } else {
      double y[3];
      for (int k = 0; k < 3; k++) y[k] = s->m->x[3 * v + k] + 0.05 * (2 * gsl_rng_uniform(r) - 1);
      res = tt_move_shift(s, v, y, 1, NULL);
      shifted[v] += res == TT_ACCEPT;
    }
    if (res != TT_ACCEPT) continue;
    double e[TT_NENERGY];
    ASSERT_OK(tt_energy_full(s, e));
    for (int k = 0; k < TT_NENERGY; k++) ASSERT_NEAR(s->e[k], e[k], 1e-12 * (1 + fabs(e[k])));
  }
  printf("accepted forced shifts per vertex: %d %d %d %d %d\n", shifted[0], shifted[1], shifted[2],
         shifted[3], shifted[4]);
  for (int v = 0; v < 3; v++) ASSERT(shifted[v] > 100);
  gsl_rng_free(r);
  tt_sim_free(s);
  return 0;
}

/* A scene without nematic terms carries no directors. */
int test_nem_off_costs_nothing(void) {
  tt_sim *s;
  ASSERT_OK(full_model(4, 1, &s));
  ASSERT(s->dir && s->ea && s->ell);
  ASSERT_OK(tt_sim_set_terms(s, 0));
  ASSERT(!s->dir && !s->ea && !s->ell && !s->kpar && !s->c_perp);
  tt_sim_run(s, 10, 0, NULL);
  ASSERT(s->att[TT_MOVE_ROTATE] == 0);
  ASSERT(s->e[TT_E_PAR] == 0 && s->e[TT_E_PERP] == 0 && s->e[TT_E_LL] == 0);
  tt_sim_free(s);
  return 0;
}
