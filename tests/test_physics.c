/*
** test_physics.c: the Hamiltonian and the sampler against physics worked
** out here, independently of the kernel's code (issue 18). The energy is
** re-derived from the definitions (MODEL.md sections 2 and 3) straight
** from positions and the face list, with none of the kernel's caches,
** half-edges or row functions; expectations come from quadrature of the
** Boltzmann weight, from min(1, exp(-beta dE)), from closed formulas on
** built shapes, from random-walk statistics and from the exact Markov
** chain of the switching rule. Statistical checks allow 5 standard
** errors (batch means over batches much longer than the correlation
** time, or binomial), so a correct kernel fails one of them about once
** in 10^6 runs of a check, while every mutation on scripts/mutants.list
** makes at least one of these tests fail (docs/mutants.md).
*/
#include "test.h"
#include "activity.h"
#include "build.h"
#include "energy.h"
#include "fixtures.h"
#include "mesh.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NSE 5.0 /* standard errors allowed in every statistical check */

/* ---------------------------------------------------------------- */
/* the energy from the definitions                                   */

/* an edge a-b: face f1 holds a->b with opposite vertex k, f2 holds b->a
** with opposite vertex l */
typedef struct ph_edge {
  int a, b, k, l, f1, f2;
} ph_edge;

typedef struct ph_model {
  int nv, nf, ne;
  int *f; /* 3 nf, counter-clockwise from outside */
  ph_edge *e;
  const double *kappa, *kpar, *kperp, *c_par, *c_perp; /* the sim's inputs */
  double eps, kv, v0, dp;
  unsigned terms;
  double *fn, *fa;   /* face unit normals, areas */
  double *N, *A, *S; /* vertex normals, areas, shape operators (3x3) */
} ph_model;

typedef struct {
  long long key;
  int a, b, opp, face;
} ph_half;

static int half_cmp(const void *p, const void *q) {
  const ph_half *x = p, *y = q;
  if (x->key != y->key) return x->key < y->key ? -1 : 1;
  return (x->a > y->a) - (x->a < y->a);
}

static void ph_free(ph_model *p) {
  free(p->f);
  free(p->e);
  free(p->fn);
  free(p->fa);
  free(p->N);
  free(p->A);
  free(p->S);
  memset(p, 0, sizeof *p);
}

/* the model of the sim's current faces and coefficients */
static int ph_new(const tt_sim *s, ph_model *p) {
  memset(p, 0, sizeof *p);
  const tt_mesh *m = s->m;
  int nv = m->nv, nf = m->nf;
  p->nv = nv;
  p->nf = nf;
  p->ne = 3 * nf / 2;
  p->f = malloc(sizeof(int) * 3 * (size_t)nf);
  p->e = malloc(sizeof(ph_edge) * (size_t)p->ne);
  p->fn = malloc(sizeof(double) * 3 * (size_t)nf);
  p->fa = malloc(sizeof(double) * (size_t)nf);
  p->N = malloc(sizeof(double) * 3 * (size_t)nv);
  p->A = malloc(sizeof(double) * (size_t)nv);
  p->S = malloc(sizeof(double) * 9 * (size_t)nv);
  ph_half *h = malloc(sizeof(ph_half) * 3 * (size_t)nf);
  if (!p->f || !p->e || !p->fn || !p->fa || !p->N || !p->A || !p->S || !h) {
    free(h);
    ph_free(p);
    return TT_ENOMEM;
  }
  tt_mesh_faces(m, p->f);
  for (int f = 0; f < nf; f++)
    for (int c = 0; c < 3; c++) {
      int a = p->f[3 * f + c], b = p->f[3 * f + (c + 1) % 3], o = p->f[3 * f + (c + 2) % 3];
      int lo = a < b ? a : b, hi = a < b ? b : a;
      h[3 * f + c] = (ph_half){(long long)lo * nv + hi, a, b, o, f};
    }
  qsort(h, 3 * (size_t)nf, sizeof *h, half_cmp);
  for (int i = 0; i < p->ne; i++) {
    const ph_half *x = h + 2 * i, *y = x + 1; /* a closed surface: pairs */
    if (x->key != y->key || x->a != y->b) {
      free(h);
      ph_free(p);
      return TT_ETOPO;
    }
    p->e[i] = (ph_edge){x->a, x->b, x->opp, y->opp, x->face, y->face};
  }
  free(h);
  p->kappa = s->kappa;
  p->kpar = s->kpar;
  p->kperp = s->kperp;
  p->c_par = s->c_par;
  p->c_perp = s->c_perp;
  p->eps = s->eps_ll;
  p->kv = s->kv;
  p->v0 = s->v0;
  p->dp = s->dp;
  p->terms = s->terms;
  return TT_OK;
}

static void cross(const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
static double dot(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static void unit(double *a) {
  double l = sqrt(dot(a, a));
  a[0] /= l;
  a[1] /= l;
  a[2] /= l;
}
/* t^T S u for a full 3x3 S */
static double form(const double *S, const double *t, const double *u) {
  double r = 0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) r += t[i] * S[3 * i + j] * u[j];
  return r;
}

/* the unit normals and areas of every face at positions x */
static void ph_faces(ph_model *p, const double *x) {
  for (int f = 0; f < p->nf; f++) {
    const double *a = x + 3 * p->f[3 * f], *b = x + 3 * p->f[3 * f + 1],
                 *c = x + 3 * p->f[3 * f + 2];
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
           w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double *n = p->fn + 3 * f;
    cross(u, w, n);
    double l = sqrt(dot(n, n));
    p->fa[f] = l / 2;
    for (int k = 0; k < 3; k++) n[k] /= l;
  }
}

/* edge e's term (N_v.N_e) h_e (P_v b_e)(P_v b_e)^T / A_v added to S_v of
** its two ends (only of those among only[0..nonly-1] when only is given);
** face normals and vertex areas and normals current */
static void ph_edge_shape(ph_model *p, const double *x, const ph_edge *e, const int *only,
                          int nonly) {
  const double *xa = x + 3 * e->a, *xb = x + 3 * e->b, *xk = x + 3 * e->k, *xl = x + 3 * e->l;
  const double *n1 = p->fn + 3 * e->f1, *n2 = p->fn + 3 * e->f2;
  double R[3], D[3], Ne[3], kl[3], be[3];
  for (int k = 0; k < 3; k++) {
    R[k] = xb[k] - xa[k];
    D[k] = n1[k] - n2[k];
    Ne[k] = n1[k] + n2[k];
    kl[k] = xk[k] - xl[k];
  }
  double sgn = dot(D, kl) >= 0 ? 1.0 : -1.0;
  double lr = sqrt(dot(R, R)), he = sgn * lr * sqrt(dot(D, D)) / 2;
  unit(Ne);
  double Rh[3] = {R[0] / lr, R[1] / lr, R[2] / lr};
  cross(Rh, Ne, be);
  int ends[2] = {e->a, e->b};
  for (int q = 0; q < 2; q++) {
    int v = ends[q], in = !only;
    for (int k = 0; k < nonly && !in; k++) in = only[k] == v;
    if (!in) continue;
    const double *Nv = p->N + 3 * v;
    double nb = dot(Nv, be), pb[3] = {be[0] - nb * Nv[0], be[1] - nb * Nv[1], be[2] - nb * Nv[2]};
    double w = dot(Nv, Ne) * he / p->A[v];
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++) p->S[9 * v + 3 * r + c] += w * pb[r] * pb[c];
  }
}

/* MODEL.md section 2 at positions x: face normals and areas, vertex
** areas A_v = sum A_f / 3 and normals, and
** S_v = (1/A_v) sum_e (N_v.N_e) h_e (P_v b_e)(P_v b_e)^T */
static void ph_geometry(ph_model *p, const double *x) {
  ph_faces(p, x);
  memset(p->A, 0, sizeof(double) * (size_t)p->nv);
  memset(p->N, 0, sizeof(double) * 3 * (size_t)p->nv);
  memset(p->S, 0, sizeof(double) * 9 * (size_t)p->nv);
  for (int f = 0; f < p->nf; f++)
    for (int c = 0; c < 3; c++) {
      int v = p->f[3 * f + c];
      p->A[v] += p->fa[f] / 3;
      for (int k = 0; k < 3; k++) p->N[3 * v + k] += p->fa[f] * p->fn[3 * f + k];
    }
  for (int v = 0; v < p->nv; v++) unit(p->N + 3 * v);
  for (int i = 0; i < p->ne; i++) ph_edge_shape(p, x, p->e + i, NULL, 0);
}

static double trace(const double *S) { return S[0] + S[4] + S[8]; }

/* bending, H_par and H_perp energies of v (geometry current; n the
** director, used only with the anisotropic term) */
static void ph_vertex(const ph_model *p, int v, const double *n, double e[3]) {
  const double *S = p->S + 9 * v;
  double h2 = trace(S), a = p->A[v];
  e[0] = a * p->kappa[v] / 2 * h2 * h2;
  e[1] = e[2] = 0;
  if (!(p->terms & TT_TERM_ANISO)) return;
  double mm[3];
  cross(p->N + 3 * v, n, mm);
  double hpar = form(S, n, n), hperp = form(S, mm, mm);
  e[1] = a * p->kpar[v] / 2 * (hpar - p->c_par[v]) * (hpar - p->c_par[v]);
  e[2] = a * p->kperp[v] / 2 * (hperp - p->c_perp[v]) * (hperp - p->c_perp[v]);
}

/* -eps cos^2 phi_ij with chord transport: zeta = unit P r,
** cos phi = (n_i.zeta_i)(n_j.zeta_j) + (n_i.(N_i x zeta_i))(n_j.(N_j x zeta_j)) */
static double ph_bond(double eps, const double *xi, const double *xj, const double *Ni,
                      const double *Nj, const double *ni, const double *nj) {
  double r[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]}, zi[3], zj[3], ci[3], cj[3];
  double pi = dot(Ni, r), pj = dot(Nj, r);
  for (int k = 0; k < 3; k++) {
    zi[k] = r[k] - pi * Ni[k];
    zj[k] = r[k] - pj * Nj[k];
  }
  unit(zi);
  unit(zj);
  cross(Ni, zi, ci);
  cross(Nj, zj, cj);
  double c = dot(ni, zi) * dot(nj, zj) + dot(ni, ci) * dot(nj, cj);
  return -eps * c * c;
}

/* V = (1/3) sum_f (x_f . N_f) A_f, x_f the centroid */
static double ph_volume(const ph_model *p, const double *x) {
  double v = 0;
  for (int f = 0; f < p->nf; f++) {
    double c[3] = {0, 0, 0};
    for (int q = 0; q < 3; q++)
      for (int k = 0; k < 3; k++) c[k] += x[3 * p->f[3 * f + q] + k] / 3;
    v += dot(c, p->fn + 3 * f) * p->fa[f] / 3;
  }
  return v;
}

/* every component at positions x and directors dir (NULL without) */
static void ph_energy(ph_model *p, const double *x, const double *dir, double out[TT_NENERGY]) {
  ph_geometry(p, x);
  for (int k = 0; k < TT_NENERGY; k++) out[k] = 0;
  for (int v = 0; v < p->nv; v++) {
    double e[3];
    ph_vertex(p, v, dir ? dir + 3 * v : NULL, e);
    out[TT_E_BEND] += e[0];
    out[TT_E_PAR] += e[1];
    out[TT_E_PERP] += e[2];
  }
  if (p->terms & TT_TERM_LL)
    for (int i = 0; i < p->ne; i++) {
      int a = p->e[i].a, b = p->e[i].b;
      out[TT_E_LL] += ph_bond(p->eps, x + 3 * a, x + 3 * b, p->N + 3 * a, p->N + 3 * b, dir + 3 * a,
                              dir + 3 * b);
    }
  if (p->terms & (TT_TERM_VOLUME | TT_TERM_PRESSURE)) {
    double V = ph_volume(p, x);
    if (p->terms & TT_TERM_VOLUME)
      out[TT_E_VOLUME] = p->kv / (2 * p->v0) * (V - p->v0) * (V - p->v0);
    if (p->terms & TT_TERM_PRESSURE) out[TT_E_PRESSURE] = -p->dp * V;
  }
}

static double ph_total(ph_model *p, const double *x, const double *dir) {
  double e[TT_NENERGY], t = 0;
  ph_energy(p, x, dir, e);
  for (int k = 0; k < TT_NENERGY; k++) t += e[k];
  return t;
}

/* ---------------------------------------------------------------- */
/* statistics                                                        */

/* batch means: nb batches of equal length */
typedef struct batches {
  int nb, per;
  long n;
  double cur, *sum;
} batches;

static int batches_new(batches *b, int nb, int per) {
  b->nb = nb;
  b->per = per;
  b->n = 0;
  b->cur = 0;
  b->sum = calloc((size_t)nb, sizeof(double));
  return b->sum ? TT_OK : TT_ENOMEM;
}
static void batches_add(batches *b, double x) {
  long i = b->n / b->per;
  if (i < b->nb) b->sum[i] += x;
  b->n++;
}
/* mean of everything and its standard error from the spread of the batch
** means (nb - 1 degrees of freedom) */
static void batches_stat(const batches *b, double *mean, double *se) {
  double m = 0, q = 0;
  for (int i = 0; i < b->nb; i++) m += b->sum[i] / b->per;
  m /= b->nb;
  for (int i = 0; i < b->nb; i++) {
    double d = b->sum[i] / b->per - m;
    q += d * d;
  }
  *mean = m;
  *se = sqrt(q / (b->nb - 1) / b->nb);
}

/* ---------------------------------------------------------------- */
/* one free director on the body plan's cylinder                     */

/* A body plan of 200 vertices with the anisotropic and LL terms on,
** every vertex pinned except one cylinder vertex near the middle,
** directors random (fixed seed) and fixed on the pinned ones. Only
** rotations: shift and flip weights 0. */
typedef struct rot_setup {
  tt_sim *s;
  int v, deg, nb[TT_DEG_MAX];
  double A, S[9], N[3], e1[3], e2[3];
  double xv[3], xn[TT_DEG_MAX][3], Nn[TT_DEG_MAX][3], dn[TT_DEG_MAX][3];
  double kpar, kperp, c_par, c_perp, eps;
} rot_setup;

static int rot_new(rot_setup *r) {
  tt_hydra_opts o;
  tt_hydra_defaults(&o);
  o.n = 200;
  tt_mesh *m;
  int st = tt_build_hydra(&o, &m);
  if (st || (st = tt_sim_new(m, 11, &r->s))) return st;
  tt_sim *s = r->s;
  if ((st = tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL))) return st;
  r->kpar = 20;
  r->kperp = 30;
  r->c_par = 0.15;
  r->c_perp = 0.5;
  r->eps = 1.5;
  int nv = s->m->nv, best = -1;
  double zmid = 0.5 * (o.z_foot + o.z_cap);
  for (int v = 0; v < nv; v++) {
    s->kappa[v] = 10;
    s->kpar[v] = r->kpar;
    s->kperp[v] = r->kperp;
    s->c_par[v] = r->c_par;
    s->c_perp[v] = r->c_perp;
    if (s->m->tag[v] == TT_TAG_CYLINDER &&
        (best < 0 || fabs(s->m->x[3 * v + 2] - zmid) < fabs(s->m->x[3 * best + 2] - zmid)))
      best = v;
  }
  s->eps_ll = r->eps;
  tt_sim_refresh(s);
  for (int v = 0; v < nv; v++) tt_sim_pin(s, v, v != best);
  s->weight[TT_MOVE_SHIFT] = 0;
  s->weight[TT_MOVE_FLIP] = 0;
  r->v = best;
  /* the independent geometry of the fixed surface */
  ph_model p;
  if ((st = ph_new(s, &p))) return st;
  ph_geometry(&p, s->m->x);
  r->A = p.A[best];
  memcpy(r->S, p.S + 9 * best, sizeof r->S);
  memcpy(r->N, p.N + 3 * best, sizeof r->N);
  memcpy(r->xv, s->m->x + 3 * best, sizeof r->xv);
  r->deg = 0;
  for (int i = 0; i < p.ne; i++) {
    int a = p.e[i].a, b = p.e[i].b, j = a == best ? b : b == best ? a : -1;
    if (j < 0) continue;
    r->nb[r->deg] = j;
    memcpy(r->xn[r->deg], s->m->x + 3 * j, sizeof(double) * 3);
    memcpy(r->Nn[r->deg], p.N + 3 * j, sizeof(double) * 3);
    memcpy(r->dn[r->deg], s->dir + 3 * j, sizeof(double) * 3);
    r->deg++;
  }
  ph_free(&p);
  /* tangent frame: e1 along the current director, e2 = N x e1 */
  const double *d = s->dir + 3 * best;
  double c = dot(d, r->N);
  for (int k = 0; k < 3; k++) r->e1[k] = d[k] - c * r->N[k];
  unit(r->e1);
  cross(r->N, r->e1, r->e2);
  return TT_OK;
}

/* the energy of the free director at angle phi from e1 (the rest of the
** energy does not depend on it) */
static double rot_energy(const rot_setup *r, double phi) {
  double n[3], m[3];
  for (int k = 0; k < 3; k++) n[k] = cos(phi) * r->e1[k] + sin(phi) * r->e2[k];
  cross(r->N, n, m);
  double hpar = form(r->S, n, n), hperp = form(r->S, m, m);
  double e = r->A / 2 *
             (r->kpar * (hpar - r->c_par) * (hpar - r->c_par) +
              r->kperp * (hperp - r->c_perp) * (hperp - r->c_perp));
  for (int j = 0; j < r->deg; j++)
    e += ph_bond(r->eps, r->xv, r->xn[j], r->N, r->Nn[j], n, r->dn[j]);
  return e;
}

static double rot_angle(const rot_setup *r) {
  const double *d = r->s->dir + 3 * r->v;
  return atan2(dot(d, r->e2), dot(d, r->e1));
}

/*
** One-vertex Boltzmann, rotations: the sampled <E>, <cos 2 phi>,
** <sin 2 phi> of the free director against quadrature of
** exp(-beta E(phi)) over the circle (trapezoid rule on 4096 points:
** exact to rounding for a smooth periodic integrand), within 5
** batch-mean standard errors (50 batches of 4000 sweeps of two attempts;
** the angle decorrelates within tens of attempts). The net winding of
** the unwrapped angle is zero within 5 of its standard errors (an
** asymmetric proposal drives a current). At every sample the kernel's
** total energy minus E(phi) stays constant (to 1e-9): the prefactors of
** the director-dependent terms themselves.
*/
int test_phys_rotate_boltzmann(void) {
  rot_setup r;
  ASSERT_OK(rot_new(&r));
  tt_sim *s = r.s;
  int nv = s->m->nv;
  s->weight[TT_MOVE_ROTATE] = 2.0 / nv; /* two attempts per sweep */
  s->beta = 1.0;
  const int K = 4096;
  double z = 0, ze = 0, zc = 0, zs = 0, emin = INFINITY, emax = -INFINITY;
  for (int i = 0; i < K; i++) {
    double e = rot_energy(&r, 2 * M_PI * i / K);
    if (e < emin) emin = e;
    if (e > emax) emax = e;
  }
  for (int i = 0; i < K; i++) {
    double phi = 2 * M_PI * i / K, e = rot_energy(&r, phi), w = exp(-s->beta * (e - emin));
    z += w;
    ze += w * e;
    zc += w * cos(2 * phi);
    zs += w * sin(2 * phi);
  }
  double want_e = ze / z, want_c = zc / z, want_s = zs / z;
  ASSERT(emax - emin > 2.0); /* a landscape worth sampling */
  double offset = tt_sim_energy(s) - rot_energy(&r, rot_angle(&r));
  const int nb = 50, per = 4000;
  batches be, bc, bs, bw;
  ASSERT_OK(batches_new(&be, nb, per));
  ASSERT_OK(batches_new(&bc, nb, per));
  ASSERT_OK(batches_new(&bs, nb, per));
  ASSERT_OK(batches_new(&bw, nb, per));
  for (int i = 0; i < 500; i++) tt_sweep(s);
  double phi = rot_angle(&r), wind = 0;
  for (long i = 0; i < (long)nb * per; i++) {
    tt_sweep(s);
    double now = rot_angle(&r), d = now - phi;
    d -= 2 * M_PI * floor((d + M_PI) / (2 * M_PI)); /* at most 1 rad per sweep */
    wind += d;
    phi = now;
    double e = rot_energy(&r, phi);
    if (i % 97 == 0) ASSERT_NEAR(tt_sim_energy(s) - e, offset, 1e-9);
    batches_add(&be, e);
    batches_add(&bc, cos(2 * phi));
    batches_add(&bs, sin(2 * phi));
    batches_add(&bw, d);
  }
  double m, se;
  batches_stat(&be, &m, &se);
  printf("rotation: <E> = %.5f +- %.5f, quadrature %.5f\n", m, se, want_e);
  ASSERT_NEAR(m, want_e, NSE * se);
  batches_stat(&bc, &m, &se);
  printf("rotation: <cos 2phi> = %.5f +- %.5f, quadrature %.5f\n", m, se, want_c);
  ASSERT_NEAR(m, want_c, NSE * se);
  batches_stat(&bs, &m, &se);
  printf("rotation: <sin 2phi> = %.5f +- %.5f, quadrature %.5f\n", m, se, want_s);
  ASSERT_NEAR(m, want_s, NSE * se);
  batches_stat(&bw, &m, &se);
  printf("rotation: winding %.3f rad, standard error %.3f\n", wind, se * nb * per);
  ASSERT_NEAR(wind, 0.0, NSE * se * nb * per);
  free(be.sum);
  free(bc.sum);
  free(bs.sum);
  free(bw.sum);
  tt_sim_free(s);
  return 0;
}

/*
** The acceptance path of the sweep (the threshold drawn ahead): one
** rotation attempt per sweep from the same angle phi0 (the energy
** minimum, so most proposals go uphill; an accepted one is undone), M
** sweeps at beta 0.5, 1, 2. The accepted count against M times
** (1 / 2 sigma) int min(1, exp(-beta (E(phi0 + d) - E(phi0)))) dd
** (midpoint rule, 20000 points) within 5 binomial standard deviations.
*/
int test_phys_accept_sweep(void) {
  rot_setup r;
  ASSERT_OK(rot_new(&r));
  tt_sim *s = r.s;
  int nv = s->m->nv, v = r.v;
  s->weight[TT_MOVE_ROTATE] = 1.0 / nv; /* one attempt per sweep */
  double phi0 = 0, emin = INFINITY;
  for (int i = 0; i < 3600; i++) {
    double phi = 2 * M_PI * i / 3600, e = rot_energy(&r, phi);
    if (e < emin) {
      emin = e;
      phi0 = phi;
    }
  }
  ASSERT_OK(tt_move_rotate(s, v, phi0 - rot_angle(&r), 1, NULL));
  double e0 = rot_energy(&r, rot_angle(&r)), sg = s->sigma_phi;
  double betas[3] = {0.5, 1.0, 2.0};
  const long M = 20000;
  for (int ib = 0; ib < 3; ib++) {
    double beta = betas[ib], p = 0;
    const int Q = 20000;
    for (int i = 0; i < Q; i++) {
      double d = -sg + 2 * sg * (i + 0.5) / Q, de = rot_energy(&r, rot_angle(&r) + d) - e0;
      p += de <= 0 ? 1.0 : exp(-beta * de);
    }
    p /= Q;
    s->beta = beta;
    long k = 0;
    for (long i = 0; i < M; i++) {
      double before[3];
      memcpy(before, s->dir + 3 * v, sizeof before);
      long acc = s->acc[TT_MOVE_ROTATE];
      tt_sweep(s);
      if (s->acc[TT_MOVE_ROTATE] == acc) continue;
      k++;
      /* undo: the angle back to before, about the kernel's own normal */
      const double *N = s->g.vn + TT_VN * v, *d = s->dir + 3 * v;
      double m0[3];
      cross(N, before, m0);
      ASSERT_OK(tt_move_rotate(s, v, -atan2(dot(d, m0), dot(d, before)), 1, NULL));
    }
    double sd = sqrt(M * p * (1 - p));
    printf("sweep acceptance at beta %.1f: %ld of %ld, expected %.1f +- %.1f\n", beta, k, M, M * p,
           sd);
    ASSERT(p > 0.1 && p < 0.9);
    ASSERT_NEAR((double)k, M * p, NSE * sd);
  }
  tt_sim_free(s);
  return 0;
}

/* ---------------------------------------------------------------- */
/* one free vertex on an icosahedron                                 */

/* the icosphere of frequency nu scaled to shortest edge l */
static int icosphere(int nu, double l, tt_mesh **out) {
  tt_mesh *m;
  int st = tt_build_icosphere(nu, &m, NULL);
  if (st) return st;
  int nv = m->nv, nf = m->nf;
  double *x = malloc(sizeof(double) * 3 * (size_t)nv), e = INFINITY;
  int *f = malloc(sizeof(int) * 3 * (size_t)nf);
  if (!x || !f) {
    free(x);
    free(f);
    tt_mesh_free(m);
    return TT_ENOMEM;
  }
  tt_mesh_faces(m, f);
  for (int i = 0; i < nf; i++)
    for (int c = 0; c < 3; c++) {
      const double *a = m->x + 3 * f[3 * i + c], *b = m->x + 3 * f[3 * i + (c + 1) % 3];
      double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      if (sqrt(dot(d, d)) < e) e = sqrt(dot(d, d));
    }
  for (int i = 0; i < 3 * nv; i++) x[i] = m->x[i] * l / e;
  tt_mesh_free(m);
  st = tt_mesh_new(nv, x, nf, f, out);
  free(x);
  free(f);
  return st;
}

/*
** The energy that moving vertex v alone can change: the bending energy
** of v and its ring and the volume and pressure terms (the other
** vertices' shape operators depend on none of v's faces). Geometry over
** the faces and edges around the ring only; the volume over all faces.
** For the shift tests (no directors).
*/
typedef struct ph_local {
  int nv, nf, ne, v[TT_DEG_MAX + 1], *f, *e;
} ph_local;

static int ph_local_new(const ph_model *p, int v, ph_local *l) {
  memset(l, 0, sizeof *l);
  l->f = malloc(sizeof(int) * (size_t)p->nf);
  l->e = malloc(sizeof(int) * (size_t)p->ne);
  if (!l->f || !l->e) {
    free(l->f);
    free(l->e);
    return TT_ENOMEM;
  }
  l->v[l->nv++] = v;
  for (int i = 0; i < p->ne; i++) {
    int j = p->e[i].a == v ? p->e[i].b : p->e[i].b == v ? p->e[i].a : -1;
    if (j >= 0) l->v[l->nv++] = j;
  }
  for (int f = 0; f < p->nf; f++)
    for (int c = 0; c < 3; c++)
      for (int k = 0; k < l->nv; k++)
        if (p->f[3 * f + c] == l->v[k]) {
          l->f[l->nf++] = f;
          c = 3;
          break;
        }
  for (int i = 0; i < p->ne; i++)
    for (int k = 0; k < l->nv; k++)
      if (p->e[i].a == l->v[k] || p->e[i].b == l->v[k]) {
        l->e[l->ne++] = i;
        break;
      }
  return TT_OK;
}

static double ph_local_energy(ph_model *p, const ph_local *l, const double *x) {
  ph_faces(p, x);
  for (int k = 0; k < l->nv; k++) {
    int w = l->v[k];
    p->A[w] = 0;
    memset(p->N + 3 * w, 0, sizeof(double) * 3);
    memset(p->S + 9 * w, 0, sizeof(double) * 9);
  }
  for (int i = 0; i < l->nf; i++)
    for (int c = 0; c < 3; c++) {
      int f = l->f[i], w = p->f[3 * f + c];
      p->A[w] += p->fa[f] / 3;
      for (int k = 0; k < 3; k++) p->N[3 * w + k] += p->fa[f] * p->fn[3 * f + k];
    }
  for (int k = 0; k < l->nv; k++) unit(p->N + 3 * l->v[k]);
  for (int i = 0; i < l->ne; i++) ph_edge_shape(p, x, p->e + l->e[i], l->v, l->nv);
  double t = 0;
  for (int k = 0; k < l->nv; k++) {
    double e[3];
    ph_vertex(p, l->v[k], NULL, e);
    t += e[0];
  }
  if (p->terms & (TT_TERM_VOLUME | TT_TERM_PRESSURE)) {
    double V = ph_volume(p, x);
    if (p->terms & TT_TERM_VOLUME) t += p->kv / (2 * p->v0) * (V - p->v0) * (V - p->v0);
    if (p->terms & TT_TERM_PRESSURE) t += -p->dp * V;
  }
  return t;
}

/* the hard constraints of MODEL.md section 1 for the mesh of p at x
** (geometry current) where only vertex v has moved: its tethers and
** hinges, its bead distance to every other vertex */
static int ph_allowed(ph_model *p, const ph_local *l, const double *x, int v) {
  for (int ii = 0; ii < l->ne; ii++) {
    int i = l->e[ii];
    const double *a = x + 3 * p->e[i].a, *b = x + 3 * p->e[i].b;
    double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, l2 = dot(d, d);
    if (l2 < 1.0 || l2 >= 3.0) return 0;
    if (dot(p->fn + 3 * p->e[i].f1, p->fn + 3 * p->e[i].f2) < -0.5) return 0;
  }
  for (int j = 0; j < p->nv; j++) {
    double d[3] = {x[3 * j] - x[3 * v], x[3 * j + 1] - x[3 * v + 1], x[3 * j + 2] - x[3 * v + 2]};
    if (j != v && dot(d, d) < 1.0) return 0;
  }
  return 1;
}

/* orthonormal t1, t2 completing the unit u */
static void frame(const double *u, double *t1, double *t2) {
  double a[3] = {1, 0, 0};
  if (fabs(u[0]) > 0.8) {
    a[0] = 0;
    a[1] = 1;
  }
  cross(u, a, t1);
  unit(t1);
  cross(u, t1, t2);
}

/*
** One-vertex Boltzmann, shifts: on the icosphere of 92 vertices scaled
** to edges from 1.25 (room to move) with bending (kappa 10), a volume
** term (K_V 20, V0 1.05 V) and a pressure (dP 0.1), every vertex pinned
** but one of degree 6, shifts only (12 attempts a sweep). Its sampled
** <u> and <u^2> (u the displacement along the starting radius), <t^2>
** (the tangential displacement squared) and <E> against Monte Carlo
** integration of exp(-beta E(x)) times the hard constraints over a box
** that holds the weight (60000 uniform points of a separate generator),
** within 5 standard errors of the difference (the batch-mean error of
** the sampling, 40 batches of 500 sweeps, the position decorrelating
** within a few sweeps, and the error of the integral). A grid
** quadrature does not do here: along the surface the energy is nearly
** flat and the tethers are hard walls.
*/
#define SH_EDGE 1.25
#define SH_VERTEX 40
#define SH_KAPPA 10.0
#define SH_DP 0.1
#define SH_ULO (-0.5) /* the box: u in [ULO, UHI], t1, t2 in [-TH, TH] */
#define SH_UHI 0.8
#define SH_TH 0.4
#define SH_NQ 60000
typedef struct shift_q {
  double m[4], se[4], edge;
} shift_q; /* u, u^2, t^2, E */

/* Monte Carlo integration of the Boltzmann weight of vertex v over the
** box u in [ulo, uhi], t1, t2 in [-th, th] around x0: n uniform points
** from a generator of its own; ratio estimates with their standard
** errors (delta method); edge: the largest weight relative to the mean
** allowed weight found within 0.02 of a box face (the box must hold the
** weight: near zero) */
static int shift_quad(ph_model *p, const ph_local *l, double *x, int v, const double *x0,
                      const double *u, const double *t1, const double *t2, double ulo, double uhi,
                      double th, long n, double beta, double e0, shift_q *q) {
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  if (!r) return TT_ENOMEM;
  gsl_rng_set(r, 2024);
  double *w = malloc(sizeof(double) * 5 * (size_t)n);
  if (!w) {
    gsl_rng_free(r);
    return TT_ENOMEM;
  }
  double z = 0, sum[4] = {0, 0, 0, 0}, edge = 0;
  for (long i = 0; i < n; i++) {
    double a = ulo + (uhi - ulo) * gsl_rng_uniform(r);
    double b = th * (2 * gsl_rng_uniform(r) - 1), c = th * (2 * gsl_rng_uniform(r) - 1);
    for (int k = 0; k < 3; k++) x[3 * v + k] = x0[k] + a * u[k] + b * t1[k] + c * t2[k];
    double e = ph_local_energy(p, l, x), wt = ph_allowed(p, l, x, v) ? exp(-beta * (e - e0)) : 0;
    double *row = w + 5 * i;
    row[0] = wt;
    row[1] = a;
    row[2] = a * a;
    row[3] = b * b + c * c;
    row[4] = e;
    z += wt;
    for (int k = 0; k < 4; k++) sum[k] += wt * row[1 + k];
    if (a - ulo < 0.02 || uhi - a < 0.02 || th - fabs(b) < 0.02 || th - fabs(c) < 0.02)
      if (wt > edge) edge = wt;
  }
  for (int k = 0; k < 4; k++) {
    q->m[k] = sum[k] / z;
    double vv = 0;
    for (long i = 0; i < n; i++) {
      double d = w[5 * i] * (w[5 * i + 1 + k] - q->m[k]);
      vv += d * d;
    }
    q->se[k] = sqrt(vv) / z;
  }
  q->edge = edge / (z / n);
  for (int k = 0; k < 3; k++) x[3 * v + k] = x0[k];
  free(w);
  gsl_rng_free(r);
  return TT_OK;
}

static int ico_sim(int nu, double l, unsigned terms, tt_sim **out) {
  tt_mesh *m;
  int st = icosphere(nu, l, &m);
  if (st || (st = tt_sim_new(m, 5, out))) return st;
  return terms ? tt_sim_set_terms(*out, terms) : TT_OK;
}

int test_phys_shift_boltzmann(void) {
  tt_sim *s;
  ASSERT_OK(ico_sim(3, SH_EDGE, TT_TERM_VOLUME | TT_TERM_PRESSURE, &s));
  int nv = s->m->nv, v = SH_VERTEX;
  ASSERT(s->m->deg[v] == 6);
  for (int w = 0; w < nv; w++) s->kappa[w] = SH_KAPPA;
  s->kv = 20;
  s->v0 = 1.05 * tt_geom_volume(s->m);
  s->dp = SH_DP;
  tt_sim_refresh(s);
  for (int w = 0; w < nv; w++) tt_sim_pin(s, w, w != v);
  s->weight[TT_MOVE_FLIP] = 0;
  s->weight[TT_MOVE_SHIFT] = 12.0 / nv;
  ph_model p;
  ASSERT_OK(ph_new(s, &p));
  double *x = malloc(sizeof(double) * 3 * (size_t)nv), x0[3], u[3], t1[3], t2[3];
  ASSERT(x);
  memcpy(x, s->m->x, sizeof(double) * 3 * (size_t)nv);
  memcpy(x0, x + 3 * v, sizeof x0);
  memcpy(u, x0, sizeof u);
  unit(u);
  frame(u, t1, t2);
  double e0 = ph_total(&p, x, NULL);
  ASSERT_NEAR(tt_sim_energy(s), e0, 1e-9 * fabs(e0));
  ph_local l;
  ASSERT_OK(ph_local_new(&p, v, &l));
  double el0 = ph_local_energy(&p, &l, x), offset = e0 - el0;
  shift_q q;
  ASSERT_OK(
      shift_quad(&p, &l, x, v, x0, u, t1, t2, SH_ULO, SH_UHI, SH_TH, SH_NQ, s->beta, el0, &q));
  printf("shift: box edge weight %.2g of the mean\n", q.edge);
  ASSERT(q.edge < 5e-3);
  const int nb = 40, per = 500;
  batches b[4];
  for (int k = 0; k < 4; k++) ASSERT_OK(batches_new(&b[k], nb, per));
  for (int i = 0; i < 200; i++) tt_sweep(s);
  for (long i = 0; i < (long)nb * per; i++) {
    tt_sweep(s);
    const double *y = s->m->x + 3 * v;
    double d[3] = {y[0] - x0[0], y[1] - x0[1], y[2] - x0[2]};
    double a = dot(d, u), bb = dot(d, t1), c = dot(d, t2);
    memcpy(x + 3 * v, y, sizeof(double) * 3);
    double e = ph_local_energy(&p, &l, x);
    if (i % 89 == 0) ASSERT_NEAR(tt_sim_energy(s) - offset, e, 1e-9 * fabs(e0));
    batches_add(&b[0], a);
    batches_add(&b[1], a * a);
    batches_add(&b[2], bb * bb + c * c);
    batches_add(&b[3], e);
  }
  static const char *what[4] = {"<u>", "<u^2>", "<t^2>", "<E>"};
  for (int k = 0; k < 4; k++) {
    double m, se;
    batches_stat(&b[k], &m, &se);
    double tol = sqrt(se * se + q.se[k] * q.se[k]);
    printf("shift: %s = %.6f +- %.6f, integral %.6f +- %.6f\n", what[k], m, se, q.m[k], q.se[k]);
    ASSERT_NEAR(m, q.m[k], NSE * tol);
    free(b[k].sum);
  }
  free(x);
  free(l.f);
  free(l.e);
  ph_free(&p);
  tt_sim_free(s);
  return 0;
}

/*
** The acceptance path of single moves (the Metropolis draw when needed,
** which flips also take in sweeps): a prepared outward shift of a
** vertex and a prepared flip of an edge of the icosahedron, whose dE the
** test computes from the definitions (and checks against the kernel's),
** each tried M times from the same state at three beta (an accepted
** move is undone by force). The accepted count against
** M min(1, exp(-beta dE)) within 5 binomial standard deviations; the
** reverse moves (dE < 0) are always accepted.
*/
/* M tries of the uphill one of a prepared move and its reverse, by
** their kind (0 shift of vertex 0 between x0 and y, 1 flip of edge e),
** the count of acceptances in *k; the state ends where it began */
static int try_move(tt_sim *s, int flip, int up_to_y, const double *x0, const double *y, int e,
                    long M, long *k) {
  *k = 0;
  for (long i = 0; i < M; i++) {
    int res = flip ? tt_move_flip(s, e, 0, NULL) : tt_move_shift(s, 0, up_to_y ? y : x0, 0, NULL);
    if (res != TT_ACCEPT && res != TT_REJ_ENERGY) return 1;
    if (res != TT_ACCEPT) continue;
    ++*k;
    /* back down: dE < 0, always taken */
    res = flip ? tt_move_flip(s, e, 0, NULL) : tt_move_shift(s, 0, up_to_y ? x0 : y, 0, NULL);
    if (res != TT_ACCEPT) return 2;
  }
  return 0;
}

int test_phys_accept_moves(void) {
  for (int flip = 0; flip < 2; flip++) {
    tt_sim *s;
    /* shifts: edge 1.3 leaves room for an outward shift of 0.15; flips:
    ** edge 1.02 keeps the new edge of a flip below sqrt 3 */
    ASSERT_OK(ico_sim(1, flip ? 1.02 : 1.3, 0, &s));
    for (int v = 0; v < 12; v++) s->kappa[v] = flip ? 1.5 : 10;
    tt_sim_refresh(s);
    gsl_rng_set(s->rng, flip ? 77 : 78); /* each its own draws */
    ph_model p;
    ASSERT_OK(ph_new(s, &p));
    double x[36], x0[3], y[3], de;
    memcpy(x, s->m->x, sizeof x);
    memcpy(x0, x, sizeof x0);
    memcpy(y, x0, sizeof y);
    unit(y);
    for (int k = 0; k < 3; k++) y[k] = x0[k] + 0.15 * y[k];
    int e = 0; /* the first edge not at vertex 0 */
    while (s->m->he_to[2 * e] == 0 || s->m->he_to[2 * e + 1] == 0) e++;
    double e0 = ph_total(&p, x, NULL), dE;
    ASSERT_NEAR(tt_sim_energy(s), e0, 1e-10 * e0);
    if (flip) {
      ASSERT(tt_move_flip(s, e, 1, &de) == TT_ACCEPT);
      ph_model pf;
      ASSERT_OK(ph_new(s, &pf));
      dE = ph_total(&pf, x, NULL) - e0;
      ph_free(&pf);
      ASSERT(tt_move_flip(s, e, 1, NULL) == TT_ACCEPT);
    } else {
      memcpy(x, y, sizeof y);
      dE = ph_total(&p, x, NULL) - e0;
      ASSERT(tt_move_shift(s, 0, y, 1, &de) == TT_ACCEPT);
      ASSERT(tt_move_shift(s, 0, x0, 1, NULL) == TT_ACCEPT);
    }
    ASSERT_NEAR(de, dE, 1e-9 * fabs(dE));
    int up_to_y = dE > 0; /* the uphill direction */
    if (!up_to_y) {       /* start from the moved state */
      ASSERT(flip ? tt_move_flip(s, e, 1, NULL) == TT_ACCEPT
                  : tt_move_shift(s, 0, y, 1, NULL) == TT_ACCEPT);
      dE = -dE;
    }
    printf("%s: uphill dE %.5f\n", flip ? "flip" : "shift", dE);
    ASSERT(dE > 0.05);
    double bd[3] = {0.5, 1.5, 3.0};
    const long M = 20000;
    for (int ib = 0; ib < 3; ib++) {
      s->beta = bd[ib] / dE;
      long k;
      ASSERT_OK(try_move(s, flip, up_to_y, x0, y, e, M, &k));
      double pr = exp(-bd[ib]), sd = sqrt(M * pr * (1 - pr));
      printf("%s at beta dE %.1f: %ld of %ld, expected %.1f +- %.1f\n", flip ? "flip" : "shift",
             bd[ib], k, M, M * pr, sd);
      ASSERT_NEAR((double)k, M * pr, NSE * sd);
    }
    ph_free(&p);
    tt_sim_free(s);
  }
  return 0;
}

/* ---------------------------------------------------------------- */
/* analytic prefactors                                               */

/*
** Cylinder of radius r (the middle half of a 3000-vertex body plan's
** cylinder, r about 11.3, edges about 1.1): per unit area, axial
** directors give bending kappa/2 r^-2, E_par kpar/2 c_par^2 and E_perp
** kperp/2 (1/r - c_perp)^2; azimuthal ones kpar/2 (1/r - c_par)^2 and
** kperp/2 c_perp^2. The discrete curvature of this mesh is within 2% of
** 1/r (geom_cylinder; (l/r)^2 is about 1%) and H_par of an axial
** director below 0.05/r; with c_par = -0.3/r and c_perp = -0.5/r (signs
** chosen so that a sign error changes a term by a factor of 2 or more)
** each term is within 4% (twice the curvature error on a square).
*/
int test_phys_cylinder(void) {
  tt_hydra_opts o;
  tt_hydra_defaults(&o);
  o.n = 3000;
  o.length_ratio = 3.0;
  tt_mesh *m;
  ASSERT_OK(tt_build_hydra(&o, &m));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO));
  double r = o.radius, kappa = 7, kpar = 20, kperp = 30, c_par = -0.3 / r, c_perp = -0.5 / r;
  int nv = s->m->nv;
  for (int v = 0; v < nv; v++) {
    s->kappa[v] = kappa;
    s->kpar[v] = kpar;
    s->kperp[v] = kperp;
    s->c_par[v] = c_par;
    s->c_perp[v] = c_perp;
  }
  double lo = o.z_foot + 0.25 * o.length, hi = o.z_cap - 0.25 * o.length;
  for (int az = 0; az < 2; az++) {
    for (int v = 0; v < nv; v++) {
      const double *x = s->m->x + 3 * v;
      double d[3] = {0, 0, 1};
      if (az) {
        d[0] = -x[1];
        d[1] = x[0];
        d[2] = 0;
      }
      if (tt_sim_set_director(s, v, d) != TT_OK) {
        double e1[3] = {1, 0, 0};
        ASSERT_OK(tt_sim_set_director(s, v, e1));
      }
    }
    tt_sim_refresh(s);
    double a = 0, eb = 0, ep = 0, eq = 0;
    int n = 0;
    for (int v = 0; v < nv; v++) {
      const double *x = s->m->x + 3 * v;
      if (s->m->tag[v] != TT_TAG_CYLINDER || x[2] < lo || x[2] > hi) continue;
      a += s->g.vn[TT_VN * v + 3];
      eb += s->eb[v];
      ep += s->ea[2 * v];
      eq += s->ea[2 * v + 1];
      n++;
    }
    ASSERT(n > 200);
    double hpar = az ? 1 / r : 0, hperp = az ? 0 : 1 / r;
    double wb = kappa / 2 / (r * r), wp = kpar / 2 * (hpar - c_par) * (hpar - c_par),
           wq = kperp / 2 * (hperp - c_perp) * (hperp - c_perp);
    printf(
        "cylinder r %.3f, %s, %d vertices: bend %.6g (%.6g), par %.6g (%.6g), perp %.6g (%.6g)\n",
        r, az ? "azimuthal" : "axial", n, eb / a, wb, ep / a, wp, eq / a, wq);
    ASSERT_REL(eb / a, wb, 0.04);
    ASSERT_REL(ep / a, wp, 0.04);
    ASSERT_REL(eq / a, wq, 0.04);
  }
  tt_sim_free(s);
  return 0;
}

/*
** Sphere (icosphere of frequency 8, R about 8.5): the bending energy is
** 8 pi kappa, and with every H_par = H_perp = 1/R the anisotropic ones
** are 4 pi R^2 kpar/2 (1/R - c_par)^2 and 4 pi R^2 kperp/2 (1/R - c_perp)^2
** (c_par = 0.4/R, c_perp = -0.6/R). The discrete mean curvature of a
** regular icosphere is within about (l/R)^2 ~ 2% of 1/R: 4% on each.
*/
int test_phys_sphere(void) {
  tt_sim *s;
  ASSERT_OK(fx_sphere(8, 3, TT_TERM_ANISO, (fx_coef){3, 20, 30, 0, 0}, &s));
  tt_mesh *m;
  double R;
  ASSERT_OK(tt_build_icosphere(8, &m, &R));
  tt_mesh_free(m);
  for (int v = 0; v < s->m->nv; v++) {
    s->c_par[v] = 0.4 / R;
    s->c_perp[v] = -0.6 / R;
  }
  tt_sim_refresh(s);
  double A = 4 * M_PI * R * R;
  printf("sphere R %.3f: bend %.5f (%.5f), par %.5f (%.5f), perp %.5f (%.5f)\n", R, s->e[TT_E_BEND],
         8 * M_PI * 3, s->e[TT_E_PAR], A * 10 * pow(0.6 / R, 2), s->e[TT_E_PERP],
         A * 15 * pow(1.6 / R, 2));
  ASSERT_REL(s->e[TT_E_BEND], 8 * M_PI * 3, 0.04);
  ASSERT_REL(s->e[TT_E_PAR], A * 10 * pow(0.6 / R, 2), 0.04);
  ASSERT_REL(s->e[TT_E_PERP], A * 15 * pow(1.6 / R, 2), 0.04);
  tt_sim_free(s);
  return 0;
}

/*
** One LL bond at angle theta on a flat patch (two inner vertices of the
** slab, normals along z, transport trivial): -eps cos^2 theta, to
** rounding, for theta from 0 to pi.
*/
int test_phys_ll_flat(void) {
  tt_mesh *m;
  ASSERT_OK(fx_slab(3, &m, NULL));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 2, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_LL));
  s->eps_ll = 2.5;
  /* two neighbours whose one-rings lie in the top plane */
  int i = -1, j = -1, e = -1;
  for (int h = 0; h < 2 * s->m->ne && e < 0; h++) {
    int a = s->m->he_to[h ^ 1], b = s->m->he_to[h], flat = 1;
    for (int q = 0; q < 2 * s->m->ne; q++) {
      int t = s->m->he_to[q ^ 1];
      if (t == a || t == b)
        flat &= s->m->x[3 * s->m->he_to[q] + 2] == 1.1 && s->m->x[3 * t + 2] == 1.1;
    }
    if (flat) {
      i = a;
      j = b;
      e = h >> 1;
    }
  }
  ASSERT(e >= 0);
  for (int k = 0; k <= 12; k++) {
    double th = M_PI * k / 12, a[3] = {1, 0, 0}, b[3] = {cos(th), sin(th), 0};
    ASSERT_OK(tt_sim_set_director(s, i, a));
    ASSERT_OK(tt_sim_set_director(s, j, b));
    tt_sim_refresh(s);
    ASSERT_NEAR(s->ell[e], -2.5 * cos(th) * cos(th), 1e-12);
  }
  tt_sim_free(s);
  return 0;
}

/*
** Volume and pressure on the regular icosahedron of edge a = 1.02:
** V = 5 (3 + sqrt 5) a^3 / 12, E_V = K_V / (2 V0) (V - V0)^2 and
** E_P = -dP V; a forced radial shift of a vertex by d adds the pyramid
** over its neighbours' pentagon, dV = P d / 3 with P = a^2 sqrt(25 +
** 10 sqrt 5) / 4 (kappa 0: dE is the global terms alone), and the
** running volume and energies follow.
*/
int test_phys_volume_pressure(void) {
  tt_sim *s;
  ASSERT_OK(ico_sim(1, 1.02, TT_TERM_VOLUME | TT_TERM_PRESSURE, &s));
  double a = 1.02, V = 5 * (3 + sqrt(5.0)) * a * a * a / 12, kv = 7, v0 = 1.2 * V, dp = 0.8;
  for (int v = 0; v < 12; v++) s->kappa[v] = 0;
  s->kv = kv;
  s->v0 = v0;
  s->dp = dp;
  tt_sim_refresh(s);
  ASSERT_REL(tt_sim_volume(s), V, 1e-12);
  ASSERT_REL(s->e[TT_E_VOLUME], kv / (2 * v0) * (V - v0) * (V - v0), 1e-12);
  ASSERT_REL(s->e[TT_E_PRESSURE], -dp * V, 1e-12);
  double y[3], d = 0.05, de;
  memcpy(y, s->m->x, sizeof y);
  unit(y);
  for (int k = 0; k < 3; k++) y[k] = s->m->x[k] + d * y[k];
  double P = a * a * sqrt(25 + 10 * sqrt(5.0)) / 4, V1 = V + P * d / 3;
  ASSERT(tt_move_shift(s, 0, y, 1, &de) == TT_ACCEPT);
  double want = kv / (2 * v0) * ((V1 - v0) * (V1 - v0) - (V - v0) * (V - v0)) - dp * (V1 - V);
  ASSERT_REL(tt_sim_volume(s), V1, 1e-12);
  ASSERT_REL(de, want, 1e-9);
  ASSERT_REL(s->e[TT_E_VOLUME], kv / (2 * v0) * (V1 - v0) * (V1 - v0), 1e-12);
  ASSERT_REL(s->e[TT_E_PRESSURE], -dp * V1, 1e-12);
  tt_sim_free(s);
  return 0;
}

/*
** Directors follow the surface by the minimal rotation taking the old
** vertex normal to the new one (MODEL.md section 4): after a forced shift
** of a vertex of a 42-vertex icosphere, the directors of its ring equal
** the old ones rotated about N_old x N_new by the angle
** between the normals (Rodrigues' formula, normals from the independent
** geometry), to 1e-9; re-projecting onto the new tangent plane instead
** is off by the square of that angle, about 1e-3 here.
*/
int test_phys_transport(void) {
  tt_sim *s;
  ASSERT_OK(fx_sphere(2, 17, TT_TERM_ANISO, (fx_coef){10, 20, 30, 0.2, 0}, &s));
  int nv = s->m->nv, v = 20;
  ph_model p;
  ASSERT_OK(ph_new(s, &p));
  double *N0 = malloc(sizeof(double) * 3 * (size_t)nv),
         *d0 = malloc(sizeof(double) * 3 * (size_t)nv);
  ASSERT(N0 && d0);
  ph_geometry(&p, s->m->x);
  memcpy(N0, p.N, sizeof(double) * 3 * (size_t)nv);
  memcpy(d0, s->dir, sizeof(double) * 3 * (size_t)nv);
  double y[3], t1[3], t2[3], u[3];
  memcpy(u, s->m->x + 3 * v, sizeof u);
  unit(u);
  frame(u, t1, t2);
  for (int k = 0; k < 3; k++) y[k] = s->m->x[3 * v + k] + 0.08 * u[k] + 0.06 * t1[k];
  ASSERT(tt_move_shift(s, v, y, 1, NULL) == TT_ACCEPT);
  ph_geometry(&p, s->m->x);
  int moved = 0;
  for (int w = 0; w < nv; w++) {
    const double *a = N0 + 3 * w, *b = p.N + 3 * w, *n = d0 + 3 * w;
    double k[3], kn[3], want[3];
    cross(a, b, k);
    double sn = sqrt(dot(k, k)), c = dot(a, b);
    if (sn < 1e-12) { /* normal unchanged: the director stays */
      for (int q = 0; q < 3; q++) ASSERT_NEAR(s->dir[3 * w + q], n[q], 1e-12);
      continue;
    }
    moved++;
    for (int q = 0; q < 3; q++) k[q] /= sn;
    cross(k, n, kn);
    for (int q = 0; q < 3; q++) want[q] = n[q] * c + kn[q] * sn + k[q] * dot(k, n) * (1 - c);
    for (int q = 0; q < 3; q++) ASSERT_NEAR(s->dir[3 * w + q], want[q], 1e-9);
  }
  /* the ring's normals turn; the vertex's own does not (sum A_f N_f is
  ** half the sum of x_i x x_i+1 over its ring, free of its position) */
  printf("transport: %d directors carried (degree %d)\n", moved, s->m->deg[v]);
  ASSERT(moved == s->m->deg[v]);
  free(N0);
  free(d0);
  ph_free(&p);
  tt_sim_free(s);
  return 0;
}

/* ---------------------------------------------------------------- */
/* proposal symmetry                                                 */

/*
** A free vesicle (icosphere of 42 vertices, kappa 10, shifts and flips)
** feels no force on its centre of mass: over 3000 sweeps the
** displacement of the centre is a zero-mean random walk. Each component
** of the total displacement is within 5 standard errors of zero, the
** error from the spread of 30 batch displacements of 100 sweeps (the
** increments decorrelate within a sweep or two). A proposal 10% wider
** on one side drifts the centre by about 20 standard errors.
*/
int test_phys_com_drift(void) {
  tt_sim *s;
  ASSERT_OK(fx_sphere(2, 21, 0, (fx_coef){10, 0, 0, 0, 0}, &s));
  int nv = s->m->nv;
  const int nb = 30, per = 100;
  double c0[3] = {0, 0, 0}, d[30][3];
  for (int v = 0; v < nv; v++)
    for (int k = 0; k < 3; k++) c0[k] += s->m->x[3 * v + k] / nv;
  for (int b = 0; b < nb; b++) {
    for (int i = 0; i < per; i++) tt_sweep(s);
    double c[3] = {0, 0, 0};
    for (int v = 0; v < nv; v++)
      for (int k = 0; k < 3; k++) c[k] += s->m->x[3 * v + k] / nv;
    for (int k = 0; k < 3; k++) {
      d[b][k] = c[k] - c0[k];
      c0[k] = c[k];
    }
  }
  for (int k = 0; k < 3; k++) {
    double tot = 0, q = 0;
    for (int b = 0; b < nb; b++) tot += d[b][k];
    for (int b = 0; b < nb; b++) q += (d[b][k] - tot / nb) * (d[b][k] - tot / nb);
    double se = sqrt(q / (nb - 1) * nb);
    printf("centre of mass, axis %d: displacement %.4f, standard error %.4f\n", k, tot, se);
    ASSERT_NEAR(tot, 0.0, NSE * se);
  }
  ASSERT(s->acc[TT_MOVE_SHIFT] > s->att[TT_MOVE_SHIFT] / 5);
  tt_sim_free(s);
  return 0;
}

/* ---------------------------------------------------------------- */
/* the activity rule as an exact Markov chain                        */

#define AC_N 12
#define AC_S (1 << AC_N)

/* the switching probability of vertex v in state S (bit v: active), from
** MODEL.md section 5: P(-+) = (N+/N) L(mu (A - A0)) n+/n, P(+-) = (N-/N)
** L(-mu (A - A0)) n-/n, L(x) = 1 / (1 + e^x) */
static double ac_rate(unsigned S, int v, const unsigned *nbm, const int *deg, double mu,
                      double n0) {
  int np = __builtin_popcount(S), nn = __builtin_popcount(S & nbm[v]);
  double x = mu * ((2.0 * np - AC_N) - (2.0 * n0 - AC_N));
  if (S >> v & 1) return (double)(AC_N - np) / AC_N / (1 + exp(-x)) * (deg[v] - nn) / deg[v];
  return (double)np / AC_N / (1 + exp(x)) * nn / deg[v];
}

/*
** The icosahedron (12 vertices, positions frozen: no sweeps), every
** vertex in the zone, N0+ = 7, mu = 10/12, f_switch = 0.25 (3 tries a
** step), 6 vertices active at the start. The test propagates the exact
** distribution over the 4096 states through each try (a vertex drawn
** uniformly, switched with its probability) and compares, over 20000
** independent runs from the same start, the mean and variance of N+
** after 1, 5 and 40 steps and the numbers of on and off switches in the
** first step and in all 40, within 5 standard errors (of the mean: the
** exact sd / sqrt(runs); of the variance: sqrt((mu4 - var^2) / runs)
** from the exact moments; of the counts: their sample sd / sqrt(runs)).
** (The chain has absorbing states, all active and all inactive, so its
** stationary distribution is trivial: the finite-time distributions are
** the exact test.)
*/
int test_phys_activity_exact(void) {
  tt_sim *s;
  ASSERT_OK(fx_sphere(1, 9, TT_TERM_ANISO, (fx_coef){10, 20, 30, 0, 0}, &s));
  ASSERT(s->m->nv == AC_N);
  int zone[AC_N], deg[AC_N] = {0}, f[60];
  unsigned nbm[AC_N] = {0};
  tt_mesh_faces(s->m, f);
  for (int i = 0; i < 20; i++)
    for (int c = 0; c < 3; c++) nbm[f[3 * i + c]] |= 1u << f[3 * i + (c + 1) % 3];
  for (int v = 0; v < AC_N; v++) {
    zone[v] = v;
    deg[v] = __builtin_popcount(nbm[v]);
  }
  tt_activity *a;
  ASSERT_OK(tt_activity_new(s, zone, AC_N, NULL, &a));
  ASSERT_OK(tt_sim_set_activity(s, a));
  a->n0plus = 7;
  a->f_switch = 0.25;
  double mu = a->mu, n0 = a->n0plus;
  ASSERT_NEAR(mu, 10.0 / 12, 1e-15);
  const unsigned S0 = 0x2b5; /* 6 active: vertices 0, 2, 4, 5, 7, 9 */
  enum { T = 40, TRIES = 3, NCHK = 3 };
  const int chk[NCHK] = {1, 5, 40};
  double *P = calloc(AC_S, sizeof(double)), *Q = calloc(AC_S, sizeof(double));
  double *rate = malloc(sizeof(double) * AC_S * AC_N);
  ASSERT(P && Q && rate);
  for (unsigned S = 0; S < AC_S; S++)
    for (int v = 0; v < AC_N; v++) rate[S * AC_N + v] = ac_rate(S, v, nbm, deg, mu, n0);
  /* exact: moments of N+ at the checks, expected switch counts */
  double m1[NCHK], m2[NCHK], m4[NCHK], on1 = 0, off1 = 0, onT = 0, offT = 0;
  P[S0] = 1;
  for (int t = 1, c = 0; t <= T; t++) {
    for (int r = 0; r < TRIES; r++) {
      memset(Q, 0, sizeof(double) * AC_S);
      for (unsigned S = 0; S < AC_S; S++) {
        if (P[S] == 0) continue;
        double stay = 1;
        for (int v = 0; v < AC_N; v++) {
          double q = rate[S * AC_N + v] / AC_N;
          Q[S ^ (1u << v)] += P[S] * q;
          stay -= q;
          if (S >> v & 1) {
            offT += P[S] * q;
            if (t == 1) off1 += P[S] * q;
          } else {
            onT += P[S] * q;
            if (t == 1) on1 += P[S] * q;
          }
        }
        Q[S] += P[S] * stay;
      }
      double *tmp = P;
      P = Q;
      Q = tmp;
    }
    if (c < NCHK && t == chk[c]) {
      double s1 = 0, s2 = 0;
      for (unsigned S = 0; S < AC_S; S++) {
        int n = __builtin_popcount(S);
        s1 += P[S] * n;
        s2 += P[S] * n * n;
      }
      double var = s2 - s1 * s1, q4 = 0;
      for (unsigned S = 0; S < AC_S; S++) {
        double d = __builtin_popcount(S) - s1;
        q4 += P[S] * d * d * d * d;
      }
      m1[c] = s1;
      m2[c] = var;
      m4[c] = q4;
      c++;
    }
  }
  /* sampled: runs from S0 */
  const long R = 20000;
  double sn[NCHK] = {0}, sn2[NCHK] = {0}, c_on1 = 0, c_off1 = 0, c_onT = 0, c_offT = 0;
  double q_on1 = 0, q_off1 = 0, q_onT = 0, q_offT = 0;
  for (long run = 0; run < R; run++) {
    for (int v = 0; v < AC_N; v++) ASSERT_OK(tt_activity_set(s, v, S0 >> v & 1));
    long long on0 = a->on, off0 = a->off;
    double x1 = 0, y1 = 0;
    for (int t = 1, c = 0; t <= T; t++) {
      tt_activity_step(s);
      if (t == 1) {
        x1 = (double)(a->on - on0);
        y1 = (double)(a->off - off0);
      }
      if (c < NCHK && t == chk[c]) {
        sn[c] += a->nplus;
        sn2[c] += (double)a->nplus * a->nplus;
        c++;
      }
    }
    double xT = (double)(a->on - on0), yT = (double)(a->off - off0);
    c_on1 += x1;
    c_off1 += y1;
    c_onT += xT;
    c_offT += yT;
    q_on1 += x1 * x1;
    q_off1 += y1 * y1;
    q_onT += xT * xT;
    q_offT += yT * yT;
  }
  ASSERT(a->tries == R * T * TRIES);
  for (int c = 0; c < NCHK; c++) {
    double mean = sn[c] / R, var = sn2[c] / R - mean * mean;
    double se_m = sqrt(m2[c] / R), se_v = sqrt((m4[c] - m2[c] * m2[c]) / R);
    printf(
        "activity after %d steps: <N+> %.4f (exact %.4f +- %.4f), var %.4f (exact %.4f +- %.4f)\n",
        chk[c], mean, m1[c], se_m, var, m2[c], se_v);
    ASSERT_NEAR(mean, m1[c], NSE * se_m);
    ASSERT_NEAR(var, m2[c], NSE * se_v);
  }
  double got[4] = {c_on1, c_off1, c_onT, c_offT}, sq[4] = {q_on1, q_off1, q_onT, q_offT};
  double want[4] = {on1, off1, onT, offT};
  static const char *what[4] = {"on, step 1", "off, step 1", "on, 40 steps", "off, 40 steps"};
  for (int k = 0; k < 4; k++) {
    double mean = got[k] / R, se = sqrt((sq[k] / R - mean * mean) / R);
    printf("activity switches %s: %.4f per run (exact %.4f +- %.4f)\n", what[k], mean, want[k], se);
    ASSERT_NEAR(mean, want[k], NSE * se);
  }
  free(P);
  free(Q);
  free(rate);
  tt_sim_free(s);
  return 0;
}
