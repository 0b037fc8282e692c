/*
** analysis.c: face charges of the director field through the discrete
** connection of rescaled corner angles, wraps counted as integers; defects by union-find over charged faces, tubes by hysteresis
** thresholds on the smoothed principal curvatures, one-ring and two-ring
** Dijkstra from the base ring, and the band circumference of the
** piecewise-linear distance field. Scratch is allocated per call and
** freed on every path.
*/
#include "analysis.h"
#include "ringdist.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define AN_PI 3.14159265358979323846

static double dot3(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double dist3(const double *a, const double *b) {
  double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

/* a tangent frame at a vertex of unit normal n: e1 from the axis least
** aligned with n, e2 = n x e1 (so angles run counter-clockwise about n) */
static void an_frame(const double *n, double e1[3], double e2[3]) {
  double a[3] = {0, 0, 0};
  int i = fabs(n[0]) < fabs(n[1]) ? (fabs(n[0]) < fabs(n[2]) ? 0 : 2)
                                  : (fabs(n[1]) < fabs(n[2]) ? 1 : 2);
  a[i] = 1;
  double d = dot3(a, n);
  for (int k = 0; k < 3; k++) e1[k] = a[k] - d * n[k];
  double l = sqrt(dot3(e1, e1));
  for (int k = 0; k < 3; k++) e1[k] /= l;
  e2[0] = n[1] * e1[2] - n[2] * e1[1];
  e2[1] = n[2] * e1[0] - n[0] * e1[2];
  e2[2] = n[0] * e1[1] - n[1] * e1[0];
}

/* ---------------------------------------------------------------- */
/* face charges                                                      */

/*
** The chart of vertex v: its corner angles theta_k (between ring
** half-edges k and k + 1) rescaled by s = 2 pi / sum theta, so the ring
** half-edge k sits at phi_k = s (theta_0 + ... + theta_{k-1}) in
** [0, 2 pi). phi goes to phi[h] for each half-edge h leaving v; the face
** of the last ring half-edge (the corner where the chart wraps) gets
** one count in wrapf. The director's angle: its angle psi about N_v from
** the projection of ring half-edge 0, mapped sector by sector (the
** projected ring edges psi_k onto phi_k, linearly in between; psi
** itself where the projected ring folds over) and symmetrized, u =
** (f(psi) + f(psi + pi) - pi) / 2, so that n and -n give the same line.
** Returns 0, or -1 for a degenerate corner or edge.
*/
static int an_chart(const tt_sim *s, int v, double *phi, int *wrapf, double *u) {
  const tt_mesh *m = s->m;
  const int d = m->deg[v];
  const int *r = TT_RING(m, v);
  const double *xv = m->x + 3 * v, *N = s->g.vn + TT_VN * v;
  double a[TT_DEG_MAX][3], th[TT_DEG_MAX], ps[TT_DEG_MAX + 1];
  double tot = 0;
  for (int k = 0; k < d; k++) {
    const double *xu = m->x + 3 * m->he_to[r[k]];
    for (int t = 0; t < 3; t++) a[k][t] = xu[t] - xv[t];
  }
  for (int k = 0; k < d; k++) {
    const double *p = a[k], *q = a[(k + 1) % d];
    double c[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
    th[k] = atan2(sqrt(dot3(c, c)), dot3(p, q));
    tot += th[k];
  }
  if (!(tot > 0) || !isfinite(tot)) return -1;
  const double sc = 2 * AN_PI / tot;
  double cum = 0;
  for (int k = 0; k < d; k++) {
    phi[r[k]] = sc * cum;
    cum += th[k];
  }
  wrapf[m->he_face[r[d - 1]]]++;
  /* the tangent frame of ring half-edge 0 and the projected ring */
  double e1[3], e2[3], z[3];
  double an = dot3(a[0], N);
  for (int t = 0; t < 3; t++) e1[t] = a[0][t] - an * N[t];
  double l = sqrt(dot3(e1, e1));
  if (!(l > 1e-9 * sqrt(dot3(a[0], a[0])))) return -1;
  for (int t = 0; t < 3; t++) e1[t] /= l;
  e2[0] = N[1] * e1[2] - N[2] * e1[1];
  e2[1] = N[2] * e1[0] - N[0] * e1[2];
  e2[2] = N[0] * e1[1] - N[1] * e1[0];
  ps[0] = 0;
  int folded = 0;
  for (int k = 1; k < d; k++) {
    double ak = dot3(a[k], N);
    for (int t = 0; t < 3; t++) z[t] = a[k][t] - ak * N[t];
    double p = atan2(dot3(z, e2), dot3(z, e1));
    if (p < 0) p += 2 * AN_PI;
    folded |= !(p > ps[k - 1]);
    ps[k] = p;
  }
  ps[d] = 2 * AN_PI;
  folded |= !(ps[d] > ps[d - 1]);
  const double *n = s->dir + 3 * v;
  double psi = atan2(dot3(n, e2), dot3(n, e1));
  if (psi < 0) psi += 2 * AN_PI;
  if (psi >= 2 * AN_PI) psi = 0; /* a tiny negative angle rounds to 2 pi */
  double f[2];
  for (int w = 0; w < 2; w++) {
    double p = psi + w * AN_PI, lift = 0;
    if (p >= 2 * AN_PI) {
      p -= 2 * AN_PI;
      lift = 2 * AN_PI;
    }
    if (folded) {
      f[w] = p + lift;
      continue;
    }
    int k = 0;
    while (k < d - 1 && p >= ps[k + 1]) k++;
    double frac = (p - ps[k]) / (ps[k + 1] - ps[k]);
    f[w] = phi[r[k]] + sc * th[k] * frac + lift;
  }
  *u = 0.5 * (f[0] + f[1] - AN_PI);
  return 0;
}

int tt_face_charges(const tt_sim *s, signed char *q, int *total) {
  if (!s || !q || !s->dir) return TT_EINVAL;
  const tt_mesh *m = s->m;
  const int nv = m->nv, ne = m->ne, nf = m->nf;
  double *phi = malloc(sizeof(double) * 2 * (size_t)ne);
  double *u = malloc(sizeof(double) * (size_t)nv);
  int *ke = malloc(sizeof(int) * (size_t)ne);
  int *wrapf = calloc((size_t)nf, sizeof(int));
  if (!phi || !u || !ke || !wrapf) {
    free(phi);
    free(u);
    free(ke);
    free(wrapf);
    return TT_ENOMEM;
  }
  int st = TT_OK;
  for (int v = 0; v < nv && st == TT_OK; v++)
    if (an_chart(s, v, phi, wrapf, u + v)) st = TT_EGEOM;
  /* per edge i -> j (the even half-edge's direction): the transport
  ** rho = phi_ji + pi - phi_ij (a chart angle alpha at i arrives at j as
  ** alpha + rho) and the half-turns k that wrap the nematic difference
  ** u_j - u_i - rho into [-pi/2, pi/2) */
  for (int e = 0; e < ne && st == TT_OK; e++) {
    int i = m->he_to[2 * e + 1], j = m->he_to[2 * e];
    double rho = phi[2 * e + 1] + AN_PI - phi[2 * e];
    double dd = u[j] - u[i] - rho;
    ke[e] = -(int)floor((dd + 0.5 * AN_PI) / AN_PI);
  }
  /* per face: the edge half-turns (negated for half-edges against their
  ** edge's direction) plus twice the full turns of the holonomy, counted
  ** as wraps of the charts and reversed half-edges */
  int sum = 0;
  for (int f = 0; f < nf && st == TT_OK; f++) {
    int h = m->f_he[f], kf = 0, rev = 0;
    for (int c = 0; c < 3; c++, h = m->he_next[h]) {
      int sg = h & 1 ? -1 : 1;
      kf += sg * ke[h >> 1];
      rev += h & 1;
    }
    int qf = kf + 2 * (wrapf[f] + rev - 2);
    q[f] = (signed char)qf;
    sum += qf;
  }
  free(phi);
  free(u);
  free(ke);
  free(wrapf);
  if (st != TT_OK) return st;
  if (total) *total = sum;
  return TT_OK;
}

/* ---------------------------------------------------------------- */
/* defects                                                           */

static int uf_find(int *p, int a) {
  while (p[a] != a) {
    p[a] = p[p[a]];
    a = p[a];
  }
  return a;
}

typedef struct {
  double x;
  int i;
} an_key;

static int an_key_cmp(const void *pa, const void *pb) {
  const an_key *a = pa, *b = pb;
  if (a->x != b->x) return a->x < b->x ? -1 : 1;
  return (a->i > b->i) - (a->i < b->i);
}

static void face_centroid(const tt_mesh *m, int f, double c[3]) {
  int h = m->f_he[f];
  const double *a = m->x + 3 * tt_he_from(m, h), *b = m->x + 3 * m->he_to[h];
  const double *d = m->x + 3 * m->he_to[m->he_next[h]];
  for (int k = 0; k < 3; k++) c[k] = (a[k] + b[k] + d[k]) / 3;
}

typedef struct {
  const double *x;
  const int *faces;
} an_faces;

static void mesh_centroid(const void *ctx, int f, double c[3]) { face_centroid(ctx, f, c); }

static void array_centroid(const void *ctx, int f, double c[3]) {
  const an_faces *a = ctx;
  const int *t = a->faces + 3 * f;
  for (int k = 0; k < 3; k++)
    c[k] = (a->x[3 * t[0] + k] + a->x[3 * t[1] + k] + a->x[3 * t[2] + k]) / 3;
}

/* the clusters of the nf faces' charges q, each face's centroid from
** centroid(ctx, f, c) */
static int defects(int nf, const signed char *q, void (*centroid)(const void *, int, double *),
                   const void *ctx, double link, tt_defect *out, int max, int *n) {
  int nc = 0;
  for (int f = 0; f < nf; f++) nc += q[f] != 0;
  *n = 0;
  if (nc == 0) return TT_OK;
  int *face = malloc(sizeof(int) * (size_t)nc);
  int *par = malloc(sizeof(int) * (size_t)nc);
  int *slot = malloc(sizeof(int) * (size_t)nc);
  double *c = malloc(sizeof(double) * 3 * (size_t)nc);
  an_key *key = malloc(sizeof(an_key) * (size_t)nc);
  if (!face || !par || !slot || !c || !key) {
    free(face);
    free(par);
    free(slot);
    free(c);
    free(key);
    return TT_ENOMEM;
  }
  nc = 0;
  for (int f = 0; f < nf; f++)
    if (q[f]) {
      face[nc] = f;
      par[nc] = nc;
      centroid(ctx, f, c + 3 * nc);
      key[nc].x = c[3 * nc];
      key[nc].i = nc;
      nc++;
    }
  /* link pairs within reach: sweep along x */
  qsort(key, (size_t)nc, sizeof *key, an_key_cmp);
  double l2 = link * link;
  for (int a = 0; a < nc; a++)
    for (int b = a + 1; b < nc && key[b].x - key[a].x <= link; b++) {
      const double *p = c + 3 * key[a].i, *r = c + 3 * key[b].i;
      double d0 = p[0] - r[0], d1 = p[1] - r[1], d2 = p[2] - r[2];
      if (d0 * d0 + d1 * d1 + d2 * d2 > l2) continue;
      int ra = uf_find(par, key[a].i), rb = uf_find(par, key[b].i);
      if (ra != rb) {
        if (ra < rb) par[rb] = ra;
        else par[ra] = rb;
      }
    }
  /* clusters in the order of their lowest face (roots are the lowest
  ** member, faces were collected in order) */
  int nd = 0;
  for (int a = 0; a < nc; a++) {
    int r = uf_find(par, a);
    if (r == a) {
      slot[a] = nd;
      if (nd < max) {
        out[nd].charge2 = 0;
        out[nd].nfaces = 0;
        out[nd].x[0] = out[nd].x[1] = out[nd].x[2] = 0;
      }
      nd++;
    }
    int k = slot[r];
    if (k < max) {
      out[k].charge2 += q[face[a]];
      out[k].nfaces++;
      for (int t = 0; t < 3; t++) out[k].x[t] += c[3 * a + t];
    }
  }
  for (int k = 0; k < nd && k < max; k++)
    for (int t = 0; t < 3; t++) out[k].x[t] /= out[k].nfaces;
  *n = nd;
  free(face);
  free(par);
  free(slot);
  free(c);
  free(key);
  return TT_OK;
}

int tt_defects(const tt_sim *s, const signed char *q, double link, tt_defect *out, int max,
               int *n) {
  if (!s || !q || !n || !(link > 0) || max < 0 || (max > 0 && !out)) return TT_EINVAL;
  return defects(s->m->nf, q, mesh_centroid, s->m, link, out, max, n);
}

int tt_defects_faces(int nv, const double *x, int nf, const int *faces, const signed char *q,
                     double link, tt_defect *out, int max, int *n) {
  if (nv < 1 || !x || nf < 0 || !faces || !q || !n || !(link > 0) || max < 0 || (max > 0 && !out))
    return TT_EINVAL;
  for (int i = 0; i < 3 * nf; i++)
    if (faces[i] < 0 || faces[i] >= nv) return TT_EINVAL;
  an_faces a = {x, faces};
  return defects(nf, q, array_centroid, &a, link, out, max, n);
}

/* ---------------------------------------------------------------- */
/* tubes                                                             */

void tt_tube_defaults(tt_tube_opts *o) {
  o->c_ref = 1;
  o->seed = 0.6;
  o->aniso = 0.5;
  o->grow = 0.4;
  o->smooth = 1;
  o->min_nv = 20;
  o->min_aspect = 1;
  o->reach = 2;
  o->branch = 2;
}

/* packed symmetric (xx, yy, zz, xy, xz, yz) to full and back */
static void sym_full(const double s[6], double a[3][3]) {
  a[0][0] = s[0];
  a[1][1] = s[1];
  a[2][2] = s[2];
  a[0][1] = a[1][0] = s[3];
  a[0][2] = a[2][0] = s[4];
  a[1][2] = a[2][1] = s[5];
}

/* add w R S R^T to acc, R the minimal rotation taking unit a onto unit b
** (Rodrigues: R = I + [v]x + [v]x^2 / (1 + c), v = a x b, c = a . b) */
static void add_rotated(double acc[6], const double s[6], const double *a, const double *b) {
  double v[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  double c = dot3(a, b);
  double R[3][3], S[3][3], T[3][3];
  double k = 1 / (1 + c);
  double vx[3][3] = {{0, -v[2], v[1]}, {v[2], 0, -v[0]}, {-v[1], v[0], 0}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double v2 = 0;
      for (int l = 0; l < 3; l++) v2 += vx[i][l] * vx[l][j];
      R[i][j] = (i == j) + vx[i][j] + k * v2;
    }
  sym_full(s, S);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      T[i][j] = 0;
      for (int l = 0; l < 3; l++) T[i][j] += R[i][l] * S[l][j];
    }
  double U[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      U[i][j] = 0;
      for (int l = 0; l < 3; l++) U[i][j] += T[i][l] * R[j][l];
    }
  acc[0] += U[0][0];
  acc[1] += U[1][1];
  acc[2] += U[2][2];
  acc[3] += U[0][1];
  acc[4] += U[0][2];
  acc[5] += U[1][2];
}

/* smoothed principal curvatures into c (2 nv: c1, c2); scratch: 12 nv */
static void smoothed_principal(const tt_sim *s, int passes, double *c, double *buf) {
  const tt_mesh *m = s->m;
  const int nv = m->nv;
  double *a = buf, *b = buf + 6 * (size_t)nv;
  for (int v = 0; v < nv; v++) tt_geom_shape(&s->g, m, v, a + 6 * v);
  for (int p = 0; p < passes; p++) {
    for (int v = 0; v < nv; v++) {
      const double *nvv = s->g.vn + TT_VN * v;
      double *acc = b + 6 * v;
      memcpy(acc, a + 6 * v, sizeof(double) * 6);
      int cnt = 1;
      const int *r = TT_RING(m, v);
      for (int k = 0; k < m->deg[v]; k++) {
        int u = m->he_to[r[k]];
        const double *nu = s->g.vn + TT_VN * u;
        if (!(dot3(nu, nvv) > -0.9)) continue; /* no sane rotation */
        add_rotated(acc, a + 6 * u, nu, nvv);
        cnt++;
      }
      for (int i = 0; i < 6; i++) acc[i] /= cnt;
    }
    double *t = a;
    a = b;
    b = t;
  }
  for (int v = 0; v < nv; v++) {
    double e1[3], e2[3], S[3][3];
    an_frame(s->g.vn + TT_VN * v, e1, e2);
    sym_full(a + 6 * v, S);
    double saa = 0, sbb = 0, sab = 0;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        saa += e1[i] * S[i][j] * e1[j];
        sbb += e2[i] * S[i][j] * e2[j];
        sab += e1[i] * S[i][j] * e2[j];
      }
    double mean = 0.5 * (saa + sbb), half = 0.5 * (saa - sbb);
    double disc = sqrt(half * half + sab * sab);
    c[2 * v] = mean + disc;
    c[2 * v + 1] = mean - disc;
  }
}

/* fraction of a triangle where a linear field with corner values d is
** at most t */
static double tri_cdf(const double d[3], double t) {
  double a = d[0], b = d[1], c = d[2], x;
  if (a > b) {
    x = a;
    a = b;
    b = x;
  }
  if (b > c) {
    x = b;
    b = c;
    c = x;
  }
  if (a > b) {
    x = a;
    a = b;
    b = x;
  }
  if (t <= a) return 0;
  if (t >= c) return 1;
  if (t <= b) return (t - a) * (t - a) / ((b - a) * (c - a));
  return 1 - (c - t) * (c - t) / ((c - a) * (c - b));
}

static int an_dbl_cmp(const void *pa, const void *pb) {
  double a = *(const double *)pa, b = *(const double *)pb;
  return (a > b) - (a < b);
}

#define AN_NBIN 64 /* most circumference bins along a tube */
#define AN_HOLE \
  0.25 /* a hole has at most this fraction of its tube's
                        vertices (a foot disc inside its rim is none) */

typedef struct {
  int label; /* component label */
  int nv, nbase, tip;
  double length, radius, radius_c1, base[3];
} an_tube;

static int an_tube_cmp(const void *pa, const void *pb) {
  const an_tube *a = pa, *b = pb;
  if (a->length != b->length) return a->length > b->length ? -1 : 1;
  return (a->tip > b->tip) - (a->tip < b->tip);
}

/* mean smoothed c1 over the tube's vertices (label c) with distance in
** [t1, t2]; 0 when none */
static double band_c1(int nv, const int *lab, const double *dist, const double *cc, int c,
                      double t1, double t2) {
  double sum = 0;
  int cnt = 0;
  for (int v = 0; v < nv; v++)
    if (lab[v] == c && dist[v] >= t1 && dist[v] <= t2) {
      sum += cc[2 * v];
      cnt++;
    }
  return cnt ? sum / cnt : 0;
}

/* the scratch of tt_tubes, every array nv long (per vertex, or per
** component or branch where said) */
typedef struct {
  double *cc;          /* smoothed c1, c2 (2 nv) */
  double *buf;         /* the smoothing's scratch (12 nv), then: */
  double *dist, *tiph; /* distance from the base; a branch's tip height */
  int *lab;            /* component, then branch, of each vertex; -1: rest */
  int *ntl;            /* set of the rest each rest vertex is in */
  int *queue, *heap, *pos;
  int *csize, *cadj;    /* per component: size; per set of the rest: the
                           component it is a hole of, or -1 */
  int *seed;            /* per component: -2 it has a base, else its
                           flattest vertex */
  int *uf, *tipv, *par; /* union-find of the branches, their tips, parents */
  int *nlab, *bpar;     /* branch of each vertex; per branch: its parent */
  unsigned char *flag;  /* a finished side branch */
  an_key *key;
  an_tube *tb;
} tubes_work;

static void tubes_free(tubes_work *w) {
  free(w->cc);
  free(w->buf);
  free(w->lab); /* the block of every int array */
  free(w->flag);
  free(w->key);
  free(w->tb);
}

static int tubes_alloc(tubes_work *w, int nv) {
  size_t n = (size_t)nv;
  memset(w, 0, sizeof *w);
  w->cc = malloc(sizeof(double) * 2 * n);
  w->buf = malloc(sizeof(double) * 12 * n);
  int *b = w->lab = calloc(13 * n, sizeof(int));
  w->flag = malloc(n);
  w->key = malloc(sizeof(an_key) * n);
  if (!w->cc || !w->buf || !b || !w->flag || !w->key) return TT_ENOMEM;
  int **arr[12] = {&w->ntl,  &w->queue, &w->heap, &w->pos, &w->csize, &w->cadj,
                   &w->seed, &w->uf,    &w->tipv, &w->par, &w->nlab,  &w->bpar};
  for (int k = 0; k < 12; k++) *arr[k] = b + (size_t)(k + 1) * n;
  /* the smoothing scratch, reused afterwards */
  w->dist = w->buf;
  w->tiph = w->buf + n;
  return TT_OK;
}

/* candidates: the components of grow vertices that hold a seed
** (hysteresis) into lab, the rest -1, holes joined to the component
** around them; the number of components */
static int tubes_candidates(const tt_sim *s, const tt_tube_opts *o, tubes_work *w) {
  const tt_mesh *m = s->m;
  const int nv = m->nv;
  int *lab = w->lab, *ntl = w->ntl, *queue = w->queue, *csize = w->csize, *cadj = w->cadj;
  const double *cc = w->cc;
  const double tseed = o->seed * o->c_ref, tgrow = o->grow * o->c_ref;
  for (int v = 0; v < nv; v++) lab[v] = cc[2 * v] > tgrow ? -2 : -1;
  int nt = 0;
  for (int v0 = 0; v0 < nv; v0++) {
    double c1 = cc[2 * v0], c2 = cc[2 * v0 + 1];
    if (lab[v0] != -2 || !(c1 > tseed && fabs(c2) < o->aniso * c1)) continue;
    int head = 0, tail = 0;
    queue[tail++] = v0;
    lab[v0] = nt;
    while (head < tail) {
      int v = queue[head++];
      const int *r = TT_RING(m, v);
      for (int k = 0; k < m->deg[v]; k++) {
        int u = m->he_to[r[k]];
        if (lab[u] == -2) {
          lab[u] = nt;
          queue[tail++] = u;
        }
      }
    }
    csize[nt++] = tail;
  }
  for (int v = 0; v < nv; v++)
    if (lab[v] == -2) lab[v] = -1;
  /* components of the rest; the largest is the body, one next to a
  ** single tube and at most AN_HOLE of its size is a hole in it */
  for (int v = 0; v < nv; v++) ntl[v] = -1;
  int nn = 0, body = -1, bsize = 0;
  for (int v0 = 0; v0 < nv; v0++) {
    if (lab[v0] != -1 || ntl[v0] >= 0) continue;
    int head = 0, tail = 0, adj = -1;
    queue[tail++] = v0;
    ntl[v0] = nn;
    while (head < tail) {
      int v = queue[head++];
      const int *r = TT_RING(m, v);
      for (int k = 0; k < m->deg[v]; k++) {
        int u = m->he_to[r[k]];
        if (lab[u] >= 0) adj = adj == -1 || adj == lab[u] ? lab[u] : -3;
        else if (ntl[u] < 0) {
          ntl[u] = nn;
          queue[tail++] = u;
        }
      }
    }
    if (tail > bsize) {
      bsize = tail;
      body = nn;
    }
    cadj[nn] = adj >= 0 && tail <= AN_HOLE * csize[adj] ? adj : -1;
    nn++;
  }
  for (int v = 0; v < nv; v++)
    if (lab[v] == -1 && ntl[v] != body && cadj[ntl[v]] >= 0) lab[v] = cadj[ntl[v]];
  return nt;
}

/* distance from the base of each of the nt components: Dijkstra from
** every base ring at once, each component on its own; a component that
** touches no rest (the whole surface tubular) starts from its flattest
** vertex (seed) */
static void tubes_distance(const tt_sim *s, int nt, tubes_work *w) {
  const tt_mesh *m = s->m;
  const int nv = m->nv;
  int *lab = w->lab, *seed = w->seed, *pos = w->pos;
  double *dist = w->dist;
  const double *cc = w->cc;
  tt_heap q = {w->heap, pos, 0, dist};
  for (int c = 0; c < nt; c++) seed[c] = -1;
  for (int v = 0; v < nv; v++) {
    dist[v] = INFINITY;
    pos[v] = -1;
    if (lab[v] < 0) continue;
    const int *r = TT_RING(m, v);
    for (int k = 0; k < m->deg[v]; k++)
      if (lab[m->he_to[r[k]]] == -1) {
        dist[v] = 0;
        break;
      }
    if (dist[v] == 0) {
      tt_heap_push(&q, v);
      seed[lab[v]] = -2;
    }
  }
  for (int v = 0; v < nv; v++) {
    int c = lab[v];
    if (c >= 0 && seed[c] != -2 && (seed[c] < 0 || cc[2 * v] < cc[2 * seed[c]])) seed[c] = v;
  }
  for (int c = 0; c < nt; c++)
    if (seed[c] >= 0) {
      dist[seed[c]] = 0;
      tt_heap_push(&q, seed[c]);
    }
  tt_ring_dijkstra(m, lab, dist, &q);
}

/* branches: the superlevel sets of the distance grow from the tips
** down; where two meet, the one with the lower tip ends there if it
** stands at least o->branch / c_ref above the junction (a side tube,
** whose parent is the other), else it joins the other (a bump). Each
** vertex's branch into nlab, each branch's parent into bpar; the number
** of branches */
static int tubes_branches(const tt_sim *s, const tt_tube_opts *o, tubes_work *w) {
  const tt_mesh *m = s->m;
  const int nv = m->nv;
  const int *lab = w->lab;
  int *uf = w->uf, *tipv = w->tipv, *par = w->par, *nlab = w->nlab, *bpar = w->bpar;
  unsigned char *flag = w->flag;
  const double *dist = w->dist;
  double *tiph = w->tiph;
  an_key *key = w->key;
  int nk0 = 0;
  for (int v = 0; v < nv; v++)
    if (lab[v] >= 0 && isfinite(dist[v])) {
      key[nk0].x = -dist[v];
      key[nk0].i = v;
      nk0++;
    }
  qsort(key, (size_t)nk0, sizeof *key, an_key_cmp);
  const double hmin = o->branch / o->c_ref;
  for (int v = 0; v < nv; v++) {
    uf[v] = -1;
    flag[v] = 0;
    par[v] = -1;
  }
  for (int a = 0; a < nk0; a++) {
    int v = key[a].i, roots[TT_DEG_MAX], nr = 0, best = -1;
    uf[v] = v;
    tiph[v] = dist[v];
    tipv[v] = v;
    const int *r = TT_RING(m, v);
    for (int k = 0; k < m->deg[v]; k++) {
      int u = m->he_to[r[k]];
      if (lab[u] != lab[v] || uf[u] < 0) continue;
      int ru = uf_find(uf, u);
      if (flag[ru]) continue; /* a finished side branch */
      int dup = 0;
      for (int i = 0; i < nr; i++) dup |= roots[i] == ru;
      if (dup) continue;
      roots[nr++] = ru;
      if (best < 0 || tiph[ru] > tiph[best] || (tiph[ru] == tiph[best] && tipv[ru] < tipv[best]))
        best = ru;
    }
    if (best < 0) continue; /* a new tip */
    for (int i = 0; i < nr; i++) {
      int b = roots[i];
      if (b == best) continue;
      if (tiph[b] - dist[v] >= hmin) {
        flag[b] = 1;
        par[b] = best;
      } else uf[b] = best;
    }
    uf[v] = best;
  }
  /* one label per branch, in the order of the roots' vertices; a side
  ** branch's parent is the branch its junction partner ended in */
  int nbr = 0;
  for (int v = 0; v < nv; v++) nlab[v] = -1;
  for (int v = 0; v < nv; v++)
    if (uf[v] == v) nlab[v] = nbr++;
  for (int v = 0; v < nv; v++)
    if (uf[v] >= 0 && uf[v] != v) nlab[v] = nlab[uf_find(uf, v)];
  for (int v = 0; v < nv; v++)
    if (uf[v] == v) bpar[nlab[v]] = par[v] >= 0 ? nlab[uf_find(uf, par[v])] : -1;
  return nbr;
}

/* Dijkstra again within each branch, from its base: its vertices next to
** the rest or to its parent, or the component's seed for a main branch
** that touches no rest; lab becomes the branch labels */
static void tubes_branch_distance(const tt_sim *s, tubes_work *w) {
  const tt_mesh *m = s->m;
  const int nv = m->nv;
  int *lab = w->lab, *pos = w->pos;
  const int *nlab = w->nlab, *bpar = w->bpar, *seed = w->seed;
  double *dist = w->dist;
  tt_heap q = {w->heap, pos, 0, dist};
  for (int v = 0; v < nv; v++) {
    dist[v] = INFINITY;
    pos[v] = -1;
  }
  for (int v = 0; v < nv; v++) {
    int b = nlab[v];
    if (b < 0) continue;
    int base = bpar[b] < 0 && seed[lab[v]] == v;
    const int *r = TT_RING(m, v);
    for (int k = 0; k < m->deg[v] && !base; k++) {
      int u = m->he_to[r[k]];
      base = lab[u] == -1 || (bpar[b] >= 0 && nlab[u] == bpar[b]);
    }
    if (base) {
      dist[v] = 0;
      tt_heap_push(&q, v);
    }
  }
  for (int v = 0; v < nv; v++) lab[v] = nlab[v];
  tt_ring_dijkstra(m, lab, dist, &q);
}

/* the measures of tube c (base, length and tip set): its radius_c1 and
** radius over the band clear of neck and tip cap */
static void tubes_radii(const tt_sim *s, const tubes_work *w, an_tube *t, int c) {
  const tt_mesh *m = s->m;
  const int nv = m->nv;
  const int *lab = w->lab;
  const double *dist = w->dist, *cc = w->cc;
  double L = t->length;
  double c1 = band_c1(nv, lab, dist, cc, c, 0, L), rc = c1 > 0 ? 1 / c1 : 0;
  /* the band: clear of the neck (1.5 radii or 0.3 length from the base)
  ** and of the tip's cap (1.7 radii, the cap's quarter circle being
  ** 1.57); the radius it gives refines the band */
  double t1 = fmax(0.3 * L, 1.5 * rc), t2 = L - 1.7 * rc;
  for (int it = 0; it < 3 && t2 - t1 >= 1; it++) {
    double cb = band_c1(nv, lab, dist, cc, c, t1, t2);
    if (!(cb > 0)) break;
    rc = 1 / cb;
    t1 = fmax(0.3 * L, 1.5 * rc);
    t2 = L - 1.7 * rc;
  }
  t->radius_c1 = rc;
  t->radius = rc;
  if (t2 - t1 >= 1) {
    /* circumference in bins of about 1 a0; the median resists a neck or
    ** a bulge reaching into the band */
    int nb = (int)floor(t2 - t1);
    if (nb > AN_NBIN) nb = AN_NBIN;
    double wb = (t2 - t1) / nb, area[AN_NBIN];
    for (int b = 0; b < nb; b++) area[b] = 0;
    for (int f = 0; f < m->nf; f++) {
      int h = m->f_he[f];
      int a = tt_he_from(m, h), b = m->he_to[h], e = m->he_to[m->he_next[h]];
      if (lab[a] != c || lab[b] != c || lab[e] != c) continue;
      double dd[3] = {dist[a], dist[b], dist[e]};
      if (!isfinite(dd[0]) || !isfinite(dd[1]) || !isfinite(dd[2])) continue;
      double af = s->g.fn[TT_FN * f + 3];
      for (int k = 0; k < nb; k++)
        area[k] += af * (tri_cdf(dd, t1 + (k + 1) * wb) - tri_cdf(dd, t1 + k * wb));
    }
    qsort(area, (size_t)nb, sizeof area[0], an_dbl_cmp);
    double med = nb % 2 ? area[nb / 2] : 0.5 * (area[nb / 2 - 1] + area[nb / 2]);
    t->radius = med / wb / (2 * AN_PI);
  }
}

/* per tube of the nt branches: base, length, tip, radii into w->tb */
static int tubes_measure(const tt_sim *s, const tt_tube_opts *o, int nt, tubes_work *w) {
  const tt_mesh *m = s->m;
  const int nv = m->nv;
  const int *lab = w->lab;
  const double *dist = w->dist;
  an_tube *tb = w->tb = calloc((size_t)(nt > 0 ? nt : 1), sizeof *tb);
  if (!tb) return TT_ENOMEM;
  for (int c = 0; c < nt; c++) {
    tb[c].label = c;
    tb[c].tip = -1;
    tb[c].length = -1;
  }
  for (int v = 0; v < nv; v++) {
    int c = lab[v];
    if (c < 0) continue;
    an_tube *t = &tb[c];
    t->nv++;
    if (dist[v] == 0) {
      t->nbase++;
      for (int k = 0; k < 3; k++) t->base[k] += m->x[3 * v + k];
    }
    if (isfinite(dist[v]) && dist[v] > t->length) {
      t->length = dist[v];
      t->tip = v;
    }
  }
  for (int c = 0; c < nt; c++) {
    an_tube *t = &tb[c];
    if (!t->nbase || t->tip < 0 || t->nv < o->min_nv) continue;
    for (int k = 0; k < 3; k++) t->base[k] /= t->nbase;
    tubes_radii(s, w, t, c);
  }
  return TT_OK;
}

/* keep the tubes of the nt measured, longest first, and report them;
** their number */
static int tubes_report(const tt_sim *s, const tt_tube_opts *o, const tt_defect *d, int nd, int nt,
                        tubes_work *w, tt_tube *out, int max, int *vtube) {
  const tt_mesh *m = s->m;
  const int nv = m->nv;
  const int *lab = w->lab, *bpar = w->bpar;
  int *cadj = w->cadj; /* reused: a branch's index in the output, or -1 */
  an_tube *tb = w->tb;
  int nk = 0;
  for (int c = 0; c < nt; c++) {
    an_tube *t = &tb[c];
    if (t->nv < o->min_nv || !t->nbase || t->tip < 0 || !(t->radius > 0) ||
        t->length < o->min_aspect * t->radius)
      continue;
    tb[nk++] = *t;
  }
  qsort(tb, (size_t)nk, sizeof *tb, an_tube_cmp);
  for (int c = 0; c < nt; c++) cadj[c] = -1;
  for (int i = 0; i < nk; i++) cadj[tb[i].label] = i;
  if (vtube)
    for (int v = 0; v < nv; v++) vtube[v] = lab[v] >= 0 ? cadj[lab[v]] : -1;
  for (int i = 0; i < nk && i < max; i++) {
    const an_tube *t = &tb[i];
    tt_tube *u = &out[i];
    u->nv = t->nv;
    u->nbase = t->nbase;
    u->length = t->length;
    u->radius = t->radius;
    u->radius_c1 = t->radius_c1;
    u->tip_vertex = t->tip;
    memcpy(u->tip, m->x + 3 * t->tip, sizeof u->tip);
    memcpy(u->base, t->base, sizeof u->base);
    u->parent = bpar[t->label] >= 0 ? cadj[bpar[t->label]] : -1;
    u->tip_charge2 = u->base_charge2 = 0;
    double reach = o->reach * t->radius;
    for (int k = 0; k < nd; k++) {
      if (dist3(d[k].x, u->tip) <= reach) u->tip_charge2 += d[k].charge2;
      if (dist3(d[k].x, u->base) <= reach) u->base_charge2 += d[k].charge2;
    }
  }
  return nk;
}

int tt_tubes(const tt_sim *s, const tt_tube_opts *o, const tt_defect *d, int nd, tt_tube *out,
             int max, int *n, int *vtube) {
  if (!s || !o || !n || max < 0 || (max > 0 && !out) || nd < 0 || (nd > 0 && !d) ||
      !(o->c_ref > 0) || !(o->grow > 0) || !(o->seed >= o->grow) || !(o->aniso > 0) ||
      o->smooth < 0 || o->smooth > 100 || !(o->reach >= 0) || !(o->min_aspect >= 0) ||
      !(o->branch >= 0))
    return TT_EINVAL;
  *n = 0;
  tubes_work w;
  int st = tubes_alloc(&w, s->m->nv);
  if (st == TT_OK) {
    smoothed_principal(s, o->smooth, w.cc, w.buf);
    int nt = tubes_candidates(s, o, &w);
    tubes_distance(s, nt, &w);
    nt = tubes_branches(s, o, &w);
    tubes_branch_distance(s, &w);
    st = tubes_measure(s, o, nt, &w);
    if (st == TT_OK) *n = tubes_report(s, o, d, nd, nt, &w, out, max, vtube);
  }
  tubes_free(&w);
  return st;
}
