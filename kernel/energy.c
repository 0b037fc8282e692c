/*
** energy.c: the energy terms. Units: k_B T; lengths in a0.
**   bending    A_v kappa_v / 2 (2H_v)^2
**   anisotropy A_v kpar_v / 2 (H_par - c_par_v)^2 + A_v kperp_v / 2 (H_perp - c_perp_v)^2
**   alignment  -eps_LL cos^2 phi_ij per bond, phi_ij after parallel
**              transport along the chord (docs/model.md section 3)
**   volume     K_V / (2 V0) (V - V0)^2;  pressure -dP V
*/
#include "energy.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const tt_term terms[] = {
    {"aniso", TT_TERM_ANISO, 1,
     "anisotropic bending kpar/2 (H_par-cpar)^2 + kperp/2 (H_perp-cperp)^2"},
    {"ll", TT_TERM_LL, 1, "Lebwohl-Lasher alignment -eps_LL cos^2(phi_ij)"},
    {"volume", TT_TERM_VOLUME, 0, "volume constraint K_V/(2 V0) (V-V0)^2"},
    {"pressure", TT_TERM_PRESSURE, 0, "pressure -dP V"},
};

const tt_term *tt_energy_terms(int *n) {
  *n = (int)(sizeof terms / sizeof terms[0]);
  return terms;
}

unsigned tt_energy_term_bit(const char *name) {
  for (size_t i = 0; i < sizeof terms / sizeof terms[0]; i++)
    if (strcmp(terms[i].name, name) == 0) return terms[i].bit;
  return 0;
}

/* ---------------------------------------------------------------- */
/* vertex kernels                                                    */

#define B TT_BATCH

/* from the traces (A_v tr S_v) of the rows; one vertex at a time (over
** 4 lanes the transposes cost what the lanes saved) */
static void vertex_bend(const tt_sim *s, const int *v, int n, double e[3][B]) {
  for (int i = 0; i < n; i++) {
    size_t w = TT_IX(v[i]);
    double tr = tt_geom_tr(&s->g, s->m, v[i]);
    double a = s->g.vn[TT_VN * w + 3];
    double h2 = tr / a;
    e[0][i] = 0.5 * s->kappa[w] * h2 * h2 * a;
    e[1][i] = 0;
    e[2][i] = 0;
  }
}

static void vertex_bend_aniso(const tt_sim *s, const int *v, int n, double e[3][B]) {
  for (int i = 0; i < n; i++) {
    size_t w = TT_IX(v[i]);
    double tr, par;
    tt_geom_tr_par(&s->g, s->m, v[i], s->dir + 3 * w, &tr, &par);
    double a = s->g.vn[TT_VN * w + 3];
    double h2 = tr / a, hpar = par / a, ha = 0.5 * a;
    double dpar = hpar - s->c_par[w], dperp = h2 - hpar - s->c_perp[w];
    e[0][i] = ha * s->kappa[w] * h2 * h2;
    e[1][i] = ha * s->kpar[w] * dpar * dpar;
    e[2][i] = ha * s->kperp[w] * dperp * dperp;
  }
}

void tt_energy_aniso(const tt_sim *s, int v, double e[2]) {
  double tr, par;
  tt_geom_tr_par(&s->g, s->m, v, s->dir + 3 * v, &tr, &par);
  double a = s->g.vn[TT_VN * v + 3];
  double h2 = tr / a, hpar = par / a, ha = 0.5 * a;
  double dpar = hpar - s->c_par[v], dperp = h2 - hpar - s->c_perp[v];
  e[0] = ha * s->kpar[v] * dpar * dpar;
  e[1] = ha * s->kperp[v] * dperp * dperp;
}

void tt_energy_vertex(const tt_sim *s, int v, double e[3]) {
  double o[3][B];
  s->vertex_energy(s, &v, 1, o);
  e[0] = o[0][0];
  e[1] = o[1][0];
  e[2] = o[2][0];
}

tt_vertex_energy_fn tt_energy_vertex_fn(unsigned t) {
  static const tt_vertex_energy_fn table[2] = {vertex_bend, vertex_bend_aniso};
  return table[(t & TT_TERM_ANISO) != 0];
}

/* ---------------------------------------------------------------- */
/* bonds and globals                                                 */

/*
** cos phi = (n_i.z_i)(n_j.z_j) + (m_i.z_i)(m_j.z_j), z = P r / |P r|,
** m = N x n. Since (n, m) is an orthonormal basis of the tangent plane,
** P_i r has components u_i = (n_i.r, m_i.r) in it and |P_i r| = |u_i|:
** cos^2 phi = (u_i.u_j)^2 / (|u_i|^2 |u_j|^2), with no square root.
*/
TT_HOT double bond_c2(const double *xi, const double *xj, const double *ni, const double *nj,
                      const double *mi, const double *mj) {
  double r0 = xj[0] - xi[0], r1 = xj[1] - xi[1], r2 = xj[2] - xi[2];
  double ai = TT_DOT3(ni[0], ni[1], ni[2], r0, r1, r2),
         bi = TT_DOT3(mi[0], mi[1], mi[2], r0, r1, r2);
  double aj = TT_DOT3(nj[0], nj[1], nj[2], r0, r1, r2),
         bj = TT_DOT3(mj[0], mj[1], mj[2], r0, r1, r2);
  double num = TT_FMA(ai, aj, bi * bj);
  double den = TT_FMA(ai, ai, bi * bi) * TT_FMA(aj, aj, bj * bj);
  return den > 0 ? num * num / den : 1.0;
}

/* from the normals and directors alone (m computed here, the same bits
** as the kept m) */
double tt_energy_bond(const tt_sim *s, int e) {
  if (!(s->terms & TT_TERM_LL)) return 0;
  const tt_mesh *m = s->m;
  int i = m->he_to[2 * e + 1], j = m->he_to[2 * e];
  double mi[3], mj[3];
  tt_energy_axis(s->g.vn + TT_VN * i, s->dir + 3 * i, mi);
  tt_energy_axis(s->g.vn + TT_VN * j, s->dir + 3 * j, mj);
  return -s->eps_ll * bond_c2(m->x + 3 * i, m->x + 3 * j, s->dir + 3 * i, s->dir + 3 * j, mi, mj);
}

/* with the kept axes */
double tt_energy_bonds(const tt_sim *s, const int *e, const int *bi, const int *bj, int n,
                       double *out) {
  const double *x = s->m->x, *dir = s->dir, *md = s->mdir, *ell = s->ell;
  double eps = s->eps_ll, d = 0;
  for (int k = 0; k < n; k++) {
    size_t i = 3 * TT_IX(bi[k]), j = 3 * TT_IX(bj[k]);
    double v = -eps * bond_c2(x + i, x + j, dir + i, dir + j, md + i, md + j);
    out[k] = v;
    d += v - ell[TT_IX(e[k])];
  }
  return d;
}

double tt_energy_bonds_at(const tt_sim *s, int v, const int *e, const int *bj, int n, double *out) {
  const double *x = s->m->x, *dir = s->dir, *md = s->mdir, *ell = s->ell;
  double xi[3], ni[3], mi[3]; /* copies: the stores to out[] cannot touch them */
  memcpy(xi, x + 3 * v, sizeof xi);
  memcpy(ni, dir + 3 * v, sizeof ni);
  memcpy(mi, md + 3 * v, sizeof mi);
  double eps = s->eps_ll, d = 0;
  for (int k = 0; k < n; k++) {
    size_t j = 3 * TT_IX(bj[k]);
    double w = -eps * bond_c2(xi, x + j, ni, dir + j, mi, md + j);
    out[k] = w;
    d += w - ell[TT_IX(e[k])];
  }
  return d;
}

void tt_energy_global(const tt_sim *s, double vol, double e[2]) {
  e[0] = e[1] = 0;
  if ((s->terms & TT_TERM_VOLUME) && s->v0 > 0) {
    double d = vol - s->v0;
    e[0] = 0.5 * s->kv / s->v0 * d * d;
  }
  if (s->terms & TT_TERM_PRESSURE) e[1] = -s->dp * vol;
}

/* ---------------------------------------------------------------- */
/* full recomputation                                                */

/* the vertex energies of every vertex, in batches, into the caches (c)
** or the totals (tot) */
static void all_vertices(const tt_sim *s, tt_sim *c, double tot[3]) {
  int idx[B], nv = s->m->nv;
  double e[3][B];
  for (int at = 0; at < nv; at += B) {
    int n = nv - at < B ? nv - at : B;
    for (int i = 0; i < n; i++) idx[i] = at + i;
    s->vertex_energy(s, idx, n, e);
    for (int i = 0; i < n; i++) {
      tot[0] += e[0][i];
      tot[1] += e[1][i];
      tot[2] += e[2][i];
      if (!c) continue;
      c->eb[at + i] = e[0][i];
      if (c->ea) {
        c->ea[2 * (at + i)] = e[1][i];
        c->ea[2 * (at + i) + 1] = e[2][i];
      }
    }
  }
}

void tt_energy_refresh(tt_sim *s) {
  const tt_mesh *m = s->m;
  tt_geom_update(&s->g, m);
  for (int k = 0; k < TT_NENERGY; k++) s->e[k] = 0;
  double t[3] = {0, 0, 0};
  all_vertices(s, s, t);
  if (s->mdir)
    for (int v = 0; v < m->nv; v++)
      tt_energy_axis(s->g.vn + TT_VN * v, s->dir + 3 * v, s->mdir + 3 * v);
  s->e[TT_E_BEND] = t[0];
  if (s->ea) {
    s->e[TT_E_PAR] = t[1];
    s->e[TT_E_PERP] = t[2];
  }
  if (s->ell)
    for (int e = 0; e < m->ne; e++) {
      s->ell[e] = tt_energy_bond(s, e);
      s->e[TT_E_LL] += s->ell[e];
    }
  s->area = tt_geom_area(&s->g, m);
  s->volume = tt_geom_volume(m);
  double gl[2];
  tt_energy_global(s, s->volume, gl);
  s->e[TT_E_VOLUME] = gl[0];
  s->e[TT_E_PRESSURE] = gl[1];
}

int tt_energy_full(const tt_sim *s, double out[TT_NENERGY]) {
  tt_sim t = *s; /* shallow copy reading fresh geometry */
  if (tt_geom_init(&t.g, s->m) != TT_OK) return TT_ENOMEM;
  for (int k = 0; k < TT_NENERGY; k++) out[k] = 0;
  double v[3] = {0, 0, 0};
  all_vertices(&t, NULL, v);
  out[TT_E_BEND] = v[0];
  out[TT_E_PAR] = v[1];
  out[TT_E_PERP] = v[2];
  if (s->terms & TT_TERM_LL)
    for (int e = 0; e < s->m->ne; e++) out[TT_E_LL] += tt_energy_bond(&t, e);
  double gl[2];
  tt_energy_global(&t, tt_geom_volume(s->m), gl);
  out[TT_E_VOLUME] = gl[0];
  out[TT_E_PRESSURE] = gl[1];
  tt_geom_destroy(&t.g);
  return TT_OK;
}
