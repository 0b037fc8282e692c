/*
** moves.c: vertex shift, director rotation, link flip and the sweep.
**
** Every move works in place: it records the old value of each cache row
** it is about to overwrite in an undo record, recomputes faces, then edge
** hinges, then vertex normals and areas (carrying directors along by the
** minimal rotation from the old normal to the new), then energies, and
** on rejection writes the old rows back. Checks run cheapest first:
** tether lengths before geometry, hinges before energy, self-avoidance
** (a cell-list query) only for a move the energy test has accepted.
**
** For speed (docs/performance.md): the generator's step in line (rng.h),
** targets drawn ahead with their first rows prefetched and the
** neighbours' rows a few attempts later, the Metropolis test as dE <=
** -ln(u)/beta with u drawn ahead, the sweep's kind sequence kept as a
** plan, the flip's tether test in line in the sweep, a shift's bonds
** read off the rings.
*/
#include "moves.h"
#include "energy.h"
#include "rng.h"
#include "status.h"
#include "team.h"

#include <gsl/gsl_randist.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#define MAXV (TT_DEG_MAX + 1)
#define MAXF TT_DEG_MAX
#define MAXE (2 * TT_DEG_MAX)
#define MAXB (MAXV * TT_DEG_MAX)

typedef struct undo {
  int nf, ne, nv, nb;
  int f[MAXF], e[MAXE], v[MAXV];
  int b[MAXB], bi[MAXB], bj[MAXB]; /* bonds and their ends */
  double fn[MAXF * TT_FN], ed[MAXE * TT_ED], vn[MAXV * TT_VN];
  double eb[MAXV], ea[2 * MAXV], dir[3 * MAXV], md[3 * MAXV];
  double ell[MAXB]; /* the bonds' new energies (kept on commit) */
} undo;

/*
** What a move reads and writes beyond the mesh and its caches: the
** generator, the cell list, the bond stamps, where accepted changes and
** counts go, and the targets a sweep draws from. A serial sweep and the
** single moves use the sim's own (ctx_serial); each half of a split sweep
** has its own, confined to its side of the slabs (see the split sweep).
*/
typedef struct ctx {
  gsl_rng *rng;
  tt_cells *cells;       /* queried and updated */
  tt_cells *mirror;      /* a second list kept in step, or NULL */
  unsigned *stamp, step; /* stamps run *stamp + step, + 2 step, ... */
  double *e, *area, *volume;
  long long *att, *acc;
  const int *verts; /* shift and rotation targets */
  const int *edges; /* split: flip targets (serial: all edges) */
  int nverts, nedges;
  const signed char *side; /* split: each vertex's side (-1: in a buffer), or NULL */
  int me;                  /* split: this half's side */
  double u[3], off, w, h;  /* split: the slabs (see side_of) */
} ctx;

static void ctx_serial(tt_sim *s, ctx *c) {
  memset(c, 0, sizeof *c);
  c->rng = s->rng;
  c->cells = &s->cells;
  c->mirror = s->split ? tt_split_cells(s->split) : NULL;
  c->stamp = &s->stamp;
  c->step = 1;
  c->e = s->e;
  c->area = &s->area;
  c->volume = &s->volume;
  c->att = s->att;
  c->acc = s->acc;
  c->verts = s->movable;
  c->nverts = s->nmovable;
  c->nedges = s->m->ne;
}

/* ---------------------------------------------------------------- */
/* undo records                                                      */

/* recompute the faces f[0..n-1] (their old rows into u) */
static void redo_faces(tt_sim *s, undo *u, const int *f, int n) {
  double *o = u->fn + TT_FN * u->nf; /* the counter stays in a register */
  for (int i = 0; i < n; i++)
    memcpy(o + TT_FN * i, s->g.fn + TT_FN * TT_IX(f[i]), sizeof(double) * TT_FN);
  memcpy(u->f + u->nf, f, sizeof(int) * (size_t)n);
  u->nf += n;
  tt_geom_faces(&s->g, s->m, f, n);
}

/* recompute the edges e[0..n-1]; returns 0 if a hinge is folded */
static int redo_edges(tt_sim *s, undo *u, const int *e, int n) {
  double *o = u->ed + TT_ED * u->ne;
  for (int i = 0; i < n; i++)
    memcpy(o + TT_ED * i, s->g.ed + TT_ED * TT_IX(e[i]), sizeof(double) * TT_ED);
  memcpy(u->e + u->ne, e, sizeof(int) * (size_t)n);
  u->ne += n;
  return tt_geom_edges(&s->g, s->m, e, n) >= TT_HINGE_MIN;
}

/*
** Rotate n (tangent to a) by the minimal rotation taking unit a to unit
** b: n' = n - (b.n) / (1 + a.b) (a + b). Exact rotation for n . a = 0.
*/
static void transport(double *n, const double *a, const double *b) {
  double c = TT_DOT3(b[0], b[1], b[2], n[0], n[1], n[2]) /
             (1.0 + TT_DOT3(a[0], a[1], a[2], b[0], b[1], b[2]));
  n[0] -= c * (a[0] + b[0]);
  n[1] -= c * (a[1] + b[1]);
  n[2] -= c * (a[2] + b[2]);
}

/* n = the unit tangent projection of the frozen direction p on normal N
** (p itself if it stands along N, which pinning never produces) */
static void project(double *n, const double *p, const double *N) {
  double c = p[0] * N[0] + p[1] * N[1] + p[2] * N[2];
  double q0 = p[0] - c * N[0], q1 = p[1] - c * N[1], q2 = p[2] - c * N[2];
  double l = sqrt(q0 * q0 + q1 * q1 + q2 * q2);
  if (l > 0) {
    n[0] = q0 / l;
    n[1] = q1 / l;
    n[2] = q2 / l;
  }
}

/* recompute the normals and areas of v[0..n-1] (n <= TT_BATCH), carry
** their directors, add the change of their vertex energies to de[3] */
static void redo_vertices(tt_sim *s, undo *u, const int *v, int n, double de[3]) {
  int k0 = u->nv;
  for (int i = 0; i < n; i++) {
    size_t w = TT_IX(v[i]);
    memcpy(u->vn + TT_VN * (k0 + i), s->g.vn + TT_VN * w, sizeof(double) * TT_VN);
    u->eb[k0 + i] = s->eb[w];
  }
  memcpy(u->v + k0, v, sizeof(int) * (size_t)n);
  u->nv = k0 + n;
  tt_geom_vertices(&s->g, s->m, v, n);
  if (s->dir)
    for (int i = 0; i < n; i++) {
      int w = v[i], k = k0 + i;
      double *d = s->dir + 3 * w;
      memcpy(u->dir + 3 * k, d, sizeof(double) * 3);
      u->ea[2 * k] = s->ea[2 * w];
      u->ea[2 * k + 1] = s->ea[2 * w + 1];
      if (!(s->pinned[w] | s->held[w])) transport(d, u->vn + TT_VN * k, s->g.vn + TT_VN * w);
      else project(d, s->pin_dir + 3 * w, s->g.vn + TT_VN * w);
      memcpy(u->md + 3 * k, s->mdir + 3 * w, sizeof(double) * 3);
      tt_energy_axis(s->g.vn + TT_VN * w, d, s->mdir + 3 * w);
    }
  double e[3][TT_BATCH];
  s->vertex_energy(s, v, n, e);
  for (int i = 0; i < n; i++) {
    int w = v[i];
    de[0] += e[0][i] - s->eb[w];
    s->eb[w] = e[0][i];
  }
  if (s->ea)
    for (int i = 0; i < n; i++) {
      int w = v[i];
      de[1] += e[1][i] - s->ea[2 * w];
      de[2] += e[2][i] - s->ea[2 * w + 1];
      s->ea[2 * w] = e[1][i];
      s->ea[2 * w + 1] = e[2][i];
    }
}

/* stamp for the bond set of one move (a split sweep leaves room for its
** stamps before it starts: only a serial one wraps) */
static unsigned next_stamp(tt_sim *s, ctx *c) {
  unsigned t = *c->stamp + c->step;
  if (t < c->step) {
    memset(s->emark, 0, sizeof(unsigned) * (size_t)s->m->ne);
    t = c->step;
  }
  return *c->stamp = t;
}

/* add the bonds of v, with their ends, to the undo record (each once
** per stamp) */
static void collect_bonds(tt_sim *s, undo *u, int v, unsigned stamp) {
  const tt_mesh *m = s->m;
  const int *r = TT_RING(m, v);
  for (int k = 0, d = m->deg[v]; k < d; k++) {
    int e = r[k] >> 1;
    if (s->emark[e] != stamp) {
      s->emark[e] = stamp;
      u->bi[u->nb] = v;
      u->bj[u->nb] = m->he_to[r[k]];
      u->b[u->nb++] = e;
    }
  }
}

/* the slot of half-edge h in ring row r (h is there; unused slots hold
** -1): one vector compare where the processor has AVX2 */
#if defined(__AVX2__) && TT_DEG_MAX == 9
static inline int ring_slot(const int *r, int h) {
  __m256i c = _mm256_cmpeq_epi32(_mm256_loadu_si256((const __m256i *)r), _mm256_set1_epi32(h));
  unsigned mask = (unsigned)_mm256_movemask_ps(_mm256_castsi256_ps(c)) | (unsigned)(r[8] == h) << 8;
  return __builtin_ctz(mask);
}
#else
static inline int ring_slot(const int *r, int h) {
  int k = 0;
  while (r[k] != h) k++;
  return k;
}
#endif

/*
** The bonds a shift of v changes, without a search in a bond list: v's spokes and the
** edges of its ring (es[2k], es[2k+1]: all distinct), then each
** neighbour w_k's other bonds. Around w_k (counter-clockwise) come
** w_k -> v, w_k -> w_{k-1}, the outer ones, w_k -> w_{k+1}; an outer one
** is a spoke or ring edge of v never, and another neighbour's outer bond
** only when it joins two neighbours of v that are not ring-adjacent (a
** chord of the ring): the stamps list that once.
*/
static void shift_bonds(tt_sim *s, ctx *c, undo *u, int v, const int *hs, const int *nb,
                        const int *es, int d) {
  const tt_mesh *m = s->m;
  int n = 0;
  for (int k = 0; k < d; k++) {
    u->b[n] = es[2 * k];
    u->bi[n] = v;
    u->bj[n++] = nb[k];
    u->b[n] = es[2 * k + 1];
    u->bi[n] = nb[k];
    u->bj[n++] = nb[k + 1 < d ? k + 1 : 0];
  }
  unsigned stamp = next_stamp(s, c);
  for (int k = 0; k < d; k++) {
    int w = nb[k], dw = m->deg[w];
    const int *r = TT_RING(m, w);
    int p = ring_slot(r, hs[k] ^ 1);
    for (int j = 2; j <= dw - 2; j++) {
      int q = p + j < dw ? p + j : p + j - dw, e = r[q] >> 1;
      if (s->emark[e] == stamp) continue;
      s->emark[e] = stamp;
      u->b[n] = e;
      u->bi[n] = w;
      u->bj[n++] = m->he_to[r[q]];
    }
  }
  u->nb = n;
}

/* the collected bonds' new energies into u->ell (s->ell keeps the old
** ones until commit); return the LL energy change */
static double redo_bonds(const tt_sim *s, undo *u) {
  return tt_energy_bonds(s, u->b, u->bi, u->bj, u->nb, u->ell);
}

static void restore(tt_sim *s, const undo *u) {
  for (int i = 0; i < u->nf; i++)
    memcpy(s->g.fn + TT_FN * TT_IX(u->f[i]), u->fn + TT_FN * i, sizeof(double) * TT_FN);
  for (int i = 0; i < u->ne; i++)
    memcpy(s->g.ed + TT_ED * TT_IX(u->e[i]), u->ed + TT_ED * i, sizeof(double) * TT_ED);
  for (int i = 0; i < u->nv; i++) {
    size_t v = TT_IX(u->v[i]);
    memcpy(s->g.vn + TT_VN * v, u->vn + TT_VN * i, sizeof(double) * TT_VN);
    s->eb[v] = u->eb[i];
    if (s->dir) {
      memcpy(s->dir + 3 * v, u->dir + 3 * i, sizeof(double) * 3);
      memcpy(s->mdir + 3 * v, u->md + 3 * i, sizeof(double) * 3);
      s->ea[2 * v] = u->ea[2 * i];
      s->ea[2 * v + 1] = u->ea[2 * i + 1];
    }
  }
}

/* change of total area over the faces recomputed so far */
static double area_delta(const tt_sim *s, const undo *u) {
  double d = 0;
  for (int i = 0; i < u->nf; i++) d += s->g.fn[TT_FN * u->f[i] + 3] - u->fn[TT_FN * i + 3];
  return d;
}

static int metropolis(const tt_sim *s, ctx *c, double de) {
  if (de <= 0) return 1;
  double x = s->beta * de;
  if (x > 745.0) return 0; /* exp(-x) is below the smallest double */
  return tt_rng_uniform(c->rng) < exp(-x);
}

/* keep an accepted move: per-term changes into the running totals, the
** volume change dv, the area change of the faces in the undo record */
static void commit(tt_sim *s, ctx *c, const undo *u, const double de[TT_NENERGY], double dv,
                   double dE, double *de_out) {
  for (int k = 0; k < TT_NENERGY; k++) c->e[k] += de[k];
  for (int i = 0; i < u->nb; i++) s->ell[TT_IX(u->b[i])] = u->ell[i];
  *c->volume += dv;
  *c->area += area_delta(s, u);
  if (de_out) *de_out = dE;
}

/* volume and pressure change for a volume change dv */
static void global_delta(tt_sim *s, double dv, double de[TT_NENERGY]) {
  double g[2];
  tt_energy_global(s, s->volume + dv, g);
  de[TT_E_VOLUME] = g[0] - s->e[TT_E_VOLUME];
  de[TT_E_PRESSURE] = g[1] - s->e[TT_E_PRESSURE];
}

#define TRACK_VOLUME (TT_TERM_VOLUME | TT_TERM_PRESSURE)

/* the global terms' change for a volume change dv into de; the total */
static double total_delta(tt_sim *s, double dv, double de[TT_NENERGY]) {
  if (s->terms & TRACK_VOLUME) global_delta(s, dv, de);
  double t = 0;
  for (int k = 0; k < TT_NENERGY; k++) t += de[k];
  return t;
}

static double triple(const double *a, const double *b, const double *c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/* ---------------------------------------------------------------- */
/* vertex shift                                                      */

/* accepted iff dE <= thr (thr < 0: the Metropolis draw when needed) */
static int accept(const tt_sim *s, ctx *c, double dE, double thr) {
  return thr >= 0 ? dE <= thr : metropolis(s, c, dE);
}

/* the side of the slabs point x is on in a split sweep: slabs of width w
** across direction u, shifted by off, alternate between sides 0 and 1;
** within h of a slab's face is a buffer (-1) */
static int side_of(const ctx *c, const double *x) {
  double t = TT_DOT3(c->u[0], c->u[1], c->u[2], x[0], x[1], x[2]) + c->off;
  double k = floor(t / c->w), r = t - k * c->w;
  if (!(r >= c->h && r <= c->w - c->h)) return -1;
  return (int)((long long)k & 1);
}

/* the shift with a threshold: -ln(u) / beta for a uniform u drawn ahead
** (accepting iff dE <= it has probability min(1, exp(-beta dE))), or
** negative to draw when needed */
TT_HOT int shift(tt_sim *s, ctx *c, int split, int v, const double y[3], int force, double thr,
                 double *de_out) {
  tt_mesh *m = s->m;
  if (s->pinned[v]) return TT_REJ_PINNED;
  const int *hs = TT_RING(m, v);
  int nb[TT_DEG_MAX], d = m->deg[v];
  for (int k = 0; k < d; k++) {
    int j = nb[k] = m->he_to[hs[k]];
    const double *xj = m->x + 3 * TT_IX(j);
    double dx = y[0] - xj[0], dy = y[1] - xj[1], dz = y[2] - xj[2];
    double l2 = dx * dx + dy * dy + dz * dz;
    if (l2 < TT_TETHER_MIN2 || l2 >= TT_TETHER_MAX2) return TT_REJ_TETHER;
  }
  /* after the tether test, which refuses a third of the shifts at less cost */
  if (split && side_of(c, y) != c->me) return TT_REJ_REGION;

  undo u;
  u.nf = u.ne = u.nv = u.nb = 0;
  double *xv = m->x + 3 * v, xold[3] = {xv[0], xv[1], xv[2]};
  double dv = 0;
  if (s->terms & TRACK_VOLUME) {
    double cs[3] = {0, 0, 0};
    for (int k = 0; k < d; k++) {
      const double *p = m->x + 3 * nb[k], *q = m->x + 3 * nb[(k + 1) % d];
      cs[0] += p[1] * q[2] - p[2] * q[1];
      cs[1] += p[2] * q[0] - p[0] * q[2];
      cs[2] += p[0] * q[1] - p[1] * q[0];
    }
    dv = ((y[0] - xold[0]) * cs[0] + (y[1] - xold[1]) * cs[1] + (y[2] - xold[2]) * cs[2]) / 6.0;
  }
  int fs[MAXF], es[MAXE], vs[MAXV];
  vs[0] = v;
  for (int k = 0; k < d; k++) {
    fs[k] = m->he_face[hs[k]];
    es[2 * k] = hs[k] >> 1;
    es[2 * k + 1] = m->he_next[hs[k]] >> 1;
    vs[k + 1] = nb[k];
  }
  xv[0] = y[0];
  xv[1] = y[1];
  xv[2] = y[2];
  int rej = TT_REJ_HINGE;
  redo_faces(s, &u, fs, d);
  if (!redo_edges(s, &u, es, 2 * d)) goto reject;
  double de[TT_NENERGY] = {0, 0, 0, 0, 0, 0};
  if (s->ell) shift_bonds(s, c, &u, v, hs, nb, es, d);
  redo_vertices(s, &u, vs, d + 1, de);
  if (s->ell) de[TT_E_LL] = redo_bonds(s, &u);
  double dE = total_delta(s, dv, de);
  rej = TT_REJ_ENERGY;
  if (!force && !accept(s, c, dE, thr)) goto reject;
  rej = TT_REJ_BEAD;
  if (split ? tt_cells_clash_except(c->cells, m->x, y, v, c->side, 1 - c->me)
            : tt_cells_clash(c->cells, m->x, y, v))
    goto reject;
  tt_cells_move(c->cells, v, y);
  if (!split && c->mirror) tt_cells_move(c->mirror, v, y);
  commit(s, c, &u, de, dv, dE, de_out);
  return TT_ACCEPT;
reject:
  xv[0] = xold[0];
  xv[1] = xold[1];
  xv[2] = xold[2];
  restore(s, &u);
  return rej;
}

int tt_move_shift(tt_sim *s, int v, const double y[3], int force, double *de_out) {
  ctx c;
  ctx_serial(s, &c);
  return shift(s, &c, 0, v, y, force, -1.0, de_out);
}

/* ---------------------------------------------------------------- */
/* director rotation                                                 */

static int rotate(tt_sim *s, ctx *cx, int v, double ang, int force, double thr, double *de_out) {
  if (!s->dir) return TT_REJ_PINNED;
  if (s->pinned[v] | s->held[v]) return TT_REJ_PINNED;
  undo u;
  u.nf = u.ne = u.nv = u.nb = 0;
  double *n = s->dir + 3 * v;
  const double *N = s->g.vn + TT_VN * v;
  double old[3] = {n[0], n[1], n[2]}, oa = s->ea[2 * v], ob = s->ea[2 * v + 1];
  double c = cos(ang), sn = sin(ang);
  double mx = N[1] * n[2] - N[2] * n[1], my = N[2] * n[0] - N[0] * n[2],
         mz = N[0] * n[1] - N[1] * n[0];
  n[0] = c * old[0] + sn * mx;
  n[1] = c * old[1] + sn * my;
  n[2] = c * old[2] + sn * mz;
  double *md = s->mdir + 3 * v, mold[3] = {md[0], md[1], md[2]};
  tt_energy_axis(N, n, md);
  double de[TT_NENERGY] = {0, 0, 0, 0, 0, 0}, e[2] = {0, 0};
  if (s->terms & TT_TERM_ANISO) { /* the bending energy does not change */
    tt_energy_aniso(s, v, e);
    de[TT_E_PAR] = e[0] - oa;
    de[TT_E_PERP] = e[1] - ob;
  }
  if (s->terms & TT_TERM_LL) { /* the bonds of one vertex: all distinct */
    const int *r = TT_RING(s->m, v);
    for (int k = 0, d = s->m->deg[v]; k < d; k++) {
      u.b[k] = r[k] >> 1;
      u.bj[k] = s->m->he_to[r[k]];
    }
    u.nb = s->m->deg[v];
    de[TT_E_LL] = tt_energy_bonds_at(s, v, u.b, u.bj, u.nb, u.ell);
  }
  double dE = de[TT_E_PAR] + de[TT_E_PERP] + de[TT_E_LL]; /* no global term moves */
  if (!force && !accept(s, cx, dE, thr)) {
    memcpy(n, old, sizeof old);
    memcpy(md, mold, sizeof mold);
    restore(s, &u);
    return TT_REJ_ENERGY;
  }
  s->ea[2 * v] = e[0];
  s->ea[2 * v + 1] = e[1];
  commit(s, cx, &u, de, 0, dE, de_out);
  return TT_ACCEPT;
}

int tt_move_rotate(tt_sim *s, int v, double ang, int force, double *de_out) {
  ctx c;
  ctx_serial(s, &c);
  return rotate(s, &c, v, ang, force, -1.0, de_out);
}

/* ---------------------------------------------------------------- */
/* link flip                                                         */

typedef struct topo { /* the topology entries a flip writes */
  int h[6], to[6], next[6], face[6];
  int f_he[2], v_he[4], deg[4], ring[4][TT_DEG_MAX];
} topo;

/* whether the new edge of flipping e would be a tether in range (most
** flip attempts end here: kept small, in line in the sweep) */
static inline int flip_tether(const tt_mesh *m, int e) {
  const int *nx = m->he_next + 2 * TT_IX(e);
  const double *xc = m->x + 3 * TT_IX(m->he_to[nx[0]]);
  const double *xd = m->x + 3 * TT_IX(m->he_to[nx[1]]);
  double dx = xc[0] - xd[0], dy = xc[1] - xd[1], dz = xc[2] - xd[2];
  double l2 = dx * dx + dy * dy + dz * dz;
  return l2 >= TT_TETHER_MIN2 && l2 < TT_TETHER_MAX2;
}

/* the flip of e after its tether passed */
static int flip(tt_sim *s, ctx *cx, int split, int e, int force, double *de_out) {
  tt_mesh *m = s->m;
  int h = 2 * e, t = h ^ 1;
  int h1 = m->he_next[h], t1 = m->he_next[t];
  int c = m->he_to[h1], d = m->he_to[t1];
  const double *xc = m->x + 3 * c, *xd = m->x + 3 * d;
  int h2 = m->he_next[h1], t2 = m->he_next[t1];
  int a = m->he_to[t], b = m->he_to[h];
  if (s->pinned[a] | s->pinned[b] | s->pinned[c] | s->pinned[d]) return TT_REJ_PINNED;
  if (split && (cx->side[a] != cx->me || cx->side[b] != cx->me || cx->side[c] != cx->me ||
                cx->side[d] != cx->me))
    return TT_REJ_REGION;
  if (m->deg[a] <= TT_DEG_MIN || m->deg[b] <= TT_DEG_MIN || m->deg[c] >= TT_DEG_MAX ||
      m->deg[d] >= TT_DEG_MAX)
    return TT_REJ_DEGREE;
  if (tt_mesh_find_he(m, c, d) >= 0) return TT_REJ_EXISTS;

  int f1 = m->he_face[h], f2 = m->he_face[t];
  int vs[4] = {a, b, c, d};
  topo tp;
  int hh[6] = {h, h1, h2, t, t1, t2};
  for (int i = 0; i < 6; i++) {
    tp.h[i] = hh[i];
    tp.to[i] = m->he_to[hh[i]];
    tp.next[i] = m->he_next[hh[i]];
    tp.face[i] = m->he_face[hh[i]];
  }
  tp.f_he[0] = m->f_he[f1];
  tp.f_he[1] = m->f_he[f2];
  for (int i = 0; i < 4; i++) {
    tp.v_he[i] = m->v_he[vs[i]];
    tp.deg[i] = m->deg[vs[i]];
    memcpy(tp.ring[i], TT_RING(m, vs[i]), sizeof tp.ring[i]);
  }

  undo u;
  u.nf = u.ne = u.nv = u.nb = 0;
  double de[TT_NENERGY] = {0, 0, 0, 0, 0, 0};
  double dv = 0;
  if (s->terms & TRACK_VOLUME) {
    const double *xa = m->x + 3 * a, *xb = m->x + 3 * b;
    dv = (triple(xc, xa, xd) + triple(xd, xb, xc) - triple(xa, xb, xc) - triple(xb, xa, xd)) / 6.0;
  }
  tt_mesh_flip(m, e);
  if (s->ell) { /* after the flip: the bonds' ends as they are now */
    unsigned stamp = next_stamp(s, cx);
    for (int i = 0; i < 4; i++) collect_bonds(s, &u, vs[i], stamp);
  }
  int rej = TT_REJ_HINGE;
  int fs[2] = {f1, f2}, es[5] = {e, h1 >> 1, h2 >> 1, t1 >> 1, t2 >> 1};
  redo_faces(s, &u, fs, 2);
  if (!redo_edges(s, &u, es, 5)) goto reject;
  redo_vertices(s, &u, vs, 4, de);
  if (s->ell) de[TT_E_LL] = redo_bonds(s, &u);
  double dE = total_delta(s, dv, de);
  rej = TT_REJ_ENERGY;
  if (!force && !metropolis(s, cx, dE)) goto reject;
  commit(s, cx, &u, de, dv, dE, de_out);
  return TT_ACCEPT;
reject:
  for (int i = 0; i < 6; i++) {
    m->he_to[tp.h[i]] = tp.to[i];
    m->he_next[tp.h[i]] = tp.next[i];
    m->he_face[tp.h[i]] = tp.face[i];
  }
  m->f_he[f1] = tp.f_he[0];
  m->f_he[f2] = tp.f_he[1];
  for (int i = 0; i < 4; i++) {
    m->v_he[vs[i]] = tp.v_he[i];
    m->deg[vs[i]] = tp.deg[i];
    memcpy(TT_RING(m, vs[i]), tp.ring[i], sizeof tp.ring[i]);
  }
  restore(s, &u);
  return rej;
}

int tt_move_flip(tt_sim *s, int e, int force, double *de_out) {
  ctx c;
  ctx_serial(s, &c);
  return flip_tether(s->m, e) ? flip(s, &c, 0, e, force, de_out) : TT_REJ_TETHER;
}

/* ---------------------------------------------------------------- */
/* sweep                                                             */

static long quota(double w, int n) {
  double q = w * n;
  return q > 0 ? (long)(q + 0.5) : 0;
}

/*
** A sweep runs its attempts through a short queue of AHEAD slots: an
** attempt's target and uniforms (for a shift or rotation its Metropolis
** threshold too) are drawn into a slot, and the rows it will read first
** prefetched, while the AHEAD - 1 attempts before it run; so at large N
** the memory latency of a random vertex or edge overlaps them. A slot is
** run, then refilled (no copy). STAGE2 attempts before a shift or a
** rotation runs, its ring (prefetched at the draw) is read and the
** neighbours' rows prefetched in turn. A flip draws its Metropolis uniform when
** it runs and needs one. The queue empties within the sweep: a sweep is a
** closed unit of the trajectory.
*/
#define AHEAD 8
#define STAGE2 3

/* a hint to the memory system (GCC and Clang; nothing elsewhere) */
#if defined(__GNUC__)
#define PREFETCH(p) __builtin_prefetch(p)
#else
#define PREFETCH(p) ((void)(p))
#endif

typedef struct pending {
  int kind, target;
  double u[3]; /* shift: the three displacement uniforms; rotate: u[0] */
  double thr;  /* shift, rotate: the Metropolis threshold */
} pending;

/* what an attempt reads first (its neighbours' rows come later, in the
** second stage) */
static void prefetch_vertex(const tt_sim *s, int iv) {
  const tt_mesh *m = s->m;
  size_t v = TT_IX(iv);
  PREFETCH(TT_RING(m, v));
  PREFETCH(m->x + 3 * v);
  PREFETCH(s->g.vn + TT_VN * v);
  PREFETCH(m->deg + v);
  if (s->dir) {
    PREFETCH(s->dir + 3 * v);
    PREFETCH(s->mdir + 3 * v);
  }
}

/* the second stage, STAGE2 attempts before a shift or rotation runs
** (its ring has arrived by then): the neighbours' rows it reads next */
static void prefetch_ring(const tt_sim *s, const pending *a) {
  if (a->kind == TT_MOVE_FLIP) return;
  const tt_mesh *m = s->m;
  const int *r = TT_RING(m, a->target);
  int shift = a->kind == TT_MOVE_SHIFT;
  for (int k = 0, d = m->deg[a->target]; k < d; k++) {
    size_t j = TT_IX(m->he_to[r[k]]);
    PREFETCH(m->x + 3 * j);
    if (shift) {
      PREFETCH(s->g.vn + TT_VN * j);
      PREFETCH(TT_RING(m, j));
    }
    if (s->dir) {
      PREFETCH(s->dir + 3 * j);
      PREFETCH(s->mdir + 3 * j);
    }
  }
}

static void prefetch_edge(const tt_sim *s, int e) {
  const tt_mesh *m = s->m;
  PREFETCH(m->he_next + 2 * TT_IX(e));
  PREFETCH(m->he_to + 2 * TT_IX(e));
}

TT_HOT void draw(tt_sim *s, const ctx *c, int split, int k, pending *p) {
  const gsl_rng *r = c->rng;
  p->kind = k;
  if (k == TT_MOVE_FLIP) {
    int i = (int)tt_rng_int(r, (unsigned long)c->nedges);
    p->target = split ? c->edges[i] : i;
    prefetch_edge(s, p->target);
    return;
  }
  p->target = c->verts[tt_rng_int(r, (unsigned long)c->nverts)];
  int nu = k == TT_MOVE_SHIFT ? 3 : 1;
  for (int j = 0; j < nu; j++) p->u[j] = tt_rng_uniform(r);
  p->thr = -log(tt_rng_uniform(r)) / s->beta;
  prefetch_vertex(s, p->target);
}

/* carry out a drawn attempt */
TT_HOT void run(tt_sim *s, ctx *cx, int split, const pending *p) {
  int v = p->target, res;
  if (p->kind == TT_MOVE_SHIFT) {
    const double *x = s->m->x + 3 * v;
    double y[3];
    for (int c = 0; c < 3; c++) y[c] = x[c] + s->sigma * (2.0 * p->u[c] - 1.0);
    res = shift(s, cx, split, v, y, 0, p->thr, NULL);
  } else if (p->kind == TT_MOVE_ROTATE) {
    res = rotate(s, cx, v, s->sigma_phi * (2.0 * p->u[0] - 1.0), 0, p->thr, NULL);
  } else {
    res = flip_tether(s->m, v) ? flip(s, cx, split, v, 0, NULL) : TT_REJ_TETHER;
  }
  cx->att[p->kind]++;
  cx->acc[p->kind] += res == TT_ACCEPT;
}

/* the kind furthest behind its share, least (done + 1/2) / want,
** compared without division */
static int next_kind(const long want[TT_NMOVE], long done[TT_NMOVE]) {
  int k = -1;
  for (int j = 0; j < TT_NMOVE; j++) {
    if (done[j] >= want[j]) continue;
    if (k < 0 || (2 * done[j] + 1) * want[k] < (2 * done[k] + 1) * want[j]) k = j;
  }
  done[k]++;
  return k;
}

/* the sequence of kinds depends only on the quotas: kept (in the sim,
** or in a half of the split sweep) and made again when they change (NULL
** if there is no memory for it: the sweep then picks each kind as it
** goes, the same sequence) */
static const unsigned char *plan_for(unsigned char **plan, long plan_want[TT_NMOVE],
                                     const long want[TT_NMOVE]) {
  if (*plan && !memcmp(plan_want, want, sizeof(long) * TT_NMOVE)) return *plan;
  long total = want[0] + want[1] + want[2];
  unsigned char *p = realloc(*plan, (size_t)(total > 0 ? total : 1));
  if (!p) return NULL;
  long done[TT_NMOVE] = {0, 0, 0};
  for (long i = 0; i < total; i++) p[i] = (unsigned char)next_kind(want, done);
  *plan = p;
  memcpy(plan_want, want, sizeof(long) * TT_NMOVE);
  return p;
}

/* the attempts of quotas want through the queue, kinds in the order of
** plan (NULL: picked as they go); split constant, so the serial sweep
** has its own copy without the split sweep's tests */
TT_HOT void attempts(tt_sim *s, ctx *c, int split, const long want[TT_NMOVE],
                     const unsigned char *plan) {
  long total = want[0] + want[1] + want[2], done[TT_NMOVE] = {0, 0, 0};
  pending q[AHEAD];
  for (long i = 0; i < total + AHEAD; i++) {
    pending *p = q + i % AHEAD;
    if (i >= AHEAD - STAGE2 && i + STAGE2 < total + AHEAD)
      prefetch_ring(s, q + (i + STAGE2) % AHEAD);
    if (i >= AHEAD) run(s, c, split, p);
    if (i < total) draw(s, c, split, plan ? plan[i] : next_kind(want, done), p);
  }
}

/* ---------------------------------------------------------------- */
/* split sweep                                                       */

/*
** With two threads (tt_sim_set_threads) a sweep is split in two halves
** that run at once. The sweep draws a random direction u and offset;
** planes across u cut space into slabs of width w, alternately of side 0
** and side 1, and the band within h of every plane is a buffer. Each
** vertex gets its side from its position when the sweep starts; buffer
** vertices are not moved in that sweep. Half k draws its shift and
** rotation targets uniformly from the movable vertices of side k, and
** its flip targets from the edges with both ends on side k; a shift whose
** new position leaves the side, or a flip with an opposite vertex off it,
** is refused (TT_REJ_REGION). So every vertex stays on its side, the
** sides stay as they were drawn, and the two halves touch disjoint data:
** a move reads and writes nothing beyond two edges from the vertices it
** moves or flips, two vertices on opposite sides are more than 2 h =
** 4 sqrt 3 apart, so more than four edges apart (tethers are shorter
** than sqrt 3), and the cell-list queries of one half skip the other
** half's vertices (tt_cells_clash_except; each half has its own cell
** list, brought up to date when both are done).
**
** Exactness: u and the offset are drawn independently of the state; for
** a given draw the sides are a function of the state that no move of
** the sweep changes, and within each such class every move is a
** symmetric, restricted Metropolis step (the refusals depend on the old
** and new state alike), so the sweep leaves the Boltzmann distribution
** invariant, as a serial sweep does. For each kind the halves split the
** sweep's quota evenly, so that they finish together, when the smaller
** side has at least a third of that kind's targets (each vertex on side
** k then gets N / (2 N_k) shift attempts in expectation), and in
** proportion to their targets otherwise (N / (N_0 + N_1) each: on small
** surfaces, where one side can have a handful of vertices); either rule
** depends only on the sides, so it keeps the sweep exact. Each half keeps
** the plan of its kinds while its quotas stay the same. The halves have their own
** generators (seeded from the sim's), and the trajectory is the same
** for the same seed whatever the timing of the threads. It differs from
** the serial one. Sweeps with a volume or pressure term (a global
** coupling) stay serial.
*/
#define SPLIT_H 3.5 /* > 2 sqrt 3 */

/* what one half writes as it goes, on cache lines of its own */
typedef struct half_state {
  _Alignas(64) ctx c;
  long want[TT_NMOVE];
  long long att[TT_NMOVE], acc[TT_NMOVE];
  double e[TT_NENERGY], area, volume;
  unsigned stamp;
  unsigned char *plan; /* the kinds of this half's attempts, for plan_want */
  long plan_want[TT_NMOVE];
  tt_signal sided;  /* this half has the sides of its share of the vertices */
  tt_signal listed; /* this half has its targets */
  tt_signal ran;    /* this half has made its attempts */
  char pad[64];
} half_state;

struct tt_split {
  half_state h[2];
  tt_sim *s;
  tt_team *team;
  tt_cells cells;      /* side 1's cell list (side 0 uses the sim's) */
  gsl_rng *rng;        /* side 1's generator */
  signed char *side;   /* nv */
  int *verts;          /* nv: side 0's targets from the front, side 1's from the back */
  int *edges;          /* ne: the same for flips */
  long want[TT_NMOVE]; /* the sweep's quotas */
  unsigned long gen;
};

tt_cells *tt_split_cells(tt_split *p) { return &p->cells; }

/* side 0's part of quota q when the sides have n0 and n1 targets: half
** (rounded up) if the smaller side has at least a third of them, else in
** proportion n0 : n1 */
static long share(long q, int n0, int n1) {
  int lo = n0 < n1 ? n0 : n1;
  if (lo > 0 && 3L * lo >= (long)n0 + n1) return q - q / 2;
  return n0 + n1 > 0 ? (long)((double)q * n0 / (n0 + n1) + 0.5) : 0;
}

/* half k of the sweep (the slabs drawn): the sides of its share of the
** vertices, its targets once both halves have the sides (side 0 at the
** front of the target arrays, side 1 at the back), its quotas once both
** halves know their targets, its attempts, then (once the other half is
** done too) its cell list brought up to date with the other half's moves */
static void half(tt_split *p, int k) {
  tt_sim *s = p->s;
  const tt_mesh *m = s->m;
  int nv = m->nv, ne = m->ne, n = 0, ns = 0;
  signed char *side = p->side;
  half_state *me = &p->h[k];
  for (int v = k ? nv / 2 : 0, end = k ? nv : nv / 2; v < end; v++)
    side[v] = (signed char)side_of(&me->c, m->x + 3 * (size_t)v);
  tt_signal_raise(&me->sided, p->gen);
  tt_signal_wait(&p->h[1 - k].sided, p->gen);
  for (int i = 0; i < s->nmovable; i++) {
    int v = s->movable[i];
    if (side[v] == k) p->verts[k ? nv - 1 - n++ : n++] = v;
  }
  for (int e = 0; e < ne; e++)
    if (side[m->he_to[2 * e]] == k && side[m->he_to[2 * e + 1]] == k)
      p->edges[k ? ne - 1 - ns++ : ns++] = e;
  me->c.verts = k ? p->verts + nv - n : p->verts;
  me->c.nverts = n;
  me->c.edges = k ? p->edges + ne - ns : p->edges;
  me->c.nedges = ns;
  tt_signal_raise(&me->listed, p->gen);
  tt_signal_wait(&p->h[1 - k].listed, p->gen);
  const ctx *c0 = &p->h[0].c, *c1 = &p->h[1].c;
  for (int j = 0; j < TT_NMOVE; j++) {
    int a = j == TT_MOVE_FLIP ? c0->nedges : c0->nverts;
    int b = j == TT_MOVE_FLIP ? c1->nedges : c1->nverts;
    long q0 = share(p->want[j], a, b);
    me->want[j] = k == 0 ? q0 : a + b > 0 ? p->want[j] - q0 : 0;
  }
  ctx c = me->c; /* a local copy: nothing the attempts write can alias it */
  attempts(s, &c, 1, me->want, plan_for(&me->plan, me->plan_want, me->want));
  tt_signal_raise(&me->ran, p->gen);
  tt_signal_wait(&p->h[1 - k].ran, p->gen);
  const ctx *o = &p->h[1 - k].c;
  for (int i = 0; i < o->nverts; i++) {
    int v = o->verts[i];
    tt_cells_move(me->c.cells, v, s->m->x + 3 * (size_t)v);
  }
}

static void second_half(void *arg) { half(arg, 1); }

void tt_split_free(tt_split *p) {
  if (!p) return;
  tt_team_free(p->team);
  tt_cells_destroy(&p->cells);
  if (p->rng) gsl_rng_free(p->rng);
  free(p->side);
  free(p->verts);
  free(p->edges);
  free(p->h[0].plan);
  free(p->h[1].plan);
  free(p);
}

size_t tt_split_bytes(const tt_split *p) {
  const tt_mesh *m = p->s->m;
  size_t b = sizeof *p + tt_cells_bytes(&p->cells) + (size_t)m->nv * (1 + sizeof(int)) +
             (size_t)m->ne * sizeof(int);
  for (int k = 0; k < 2; k++)
    if (p->h[k].plan)
      b += (size_t)(p->h[k].plan_want[0] + p->h[k].plan_want[1] + p->h[k].plan_want[2]);
  return b;
}

int tt_split_new(tt_sim *s, tt_split **out) {
  *out = NULL;
  tt_split *p = aligned_alloc(64, (sizeof *p + 63) / 64 * 64);
  if (!p) return TT_ENOMEM;
  memset(p, 0, sizeof *p);
  p->s = s;
  int nv = s->m->nv, ne = s->m->ne;
  p->side = malloc((size_t)nv);
  p->verts = malloc(sizeof(int) * (size_t)nv);
  p->edges = malloc(sizeof(int) * (size_t)ne);
  p->rng = gsl_rng_alloc(gsl_rng_taus2);
  int st = !p->side || !p->verts || !p->edges || !p->rng ? TT_ENOMEM : TT_OK;
  if (st == TT_OK) st = tt_cells_init(&p->cells, nv, s->m->x);
  if (st == TT_OK) {
    for (int k = 0; k < 2; k++) {
      tt_signal_init(&p->h[k].sided);
      tt_signal_init(&p->h[k].listed);
      tt_signal_init(&p->h[k].ran);
    }
    st = tt_team_new(second_half, p, &p->team);
  }
  if (st != TT_OK) {
    tt_split_free(p);
    return st;
  }
  *out = p;
  return TT_OK;
}

static void split_sweep(tt_sim *s, const long want[TT_NMOVE]) {
  tt_split *p = s->split;
  tt_mesh *m = s->m;
  int nv = m->nv, ne = m->ne;
  double u[3];
  gsl_ran_dir_3d(s->rng, &u[0], &u[1], &u[2]);
  double w = 0.36 * sqrt((double)nv);
  if (w < 4 * SPLIT_H) w = 4 * SPLIT_H;
  double off = 2.0 * w * tt_rng_uniform(s->rng);
  gsl_rng_set(p->rng, tt_rng_get(s->rng));
  memcpy(p->want, want, sizeof p->want);
  /* stamps: base + 2, + 4, ... for side 0, base + 3, + 5, ... for side 1
  ** (a move takes at most one), all above every stamp in use; none wraps */
  long total = want[0] + want[1] + want[2];
  if ((unsigned long long)UINT_MAX - s->stamp < 2ULL * (unsigned long long)total + 4) {
    memset(s->emark, 0, sizeof(unsigned) * (size_t)ne);
    s->stamp = 0;
  }
  for (int k = 0; k < 2; k++) {
    half_state *hs = &p->h[k];
    ctx *c = &hs->c;
    memset(c, 0, sizeof *c);
    memcpy(c->u, u, sizeof u);
    c->off = off;
    c->w = w;
    c->h = SPLIT_H;
    c->me = k;
    c->side = p->side;
    hs->stamp = s->stamp + (unsigned)k;
    c->rng = k ? p->rng : s->rng;
    c->cells = k ? &p->cells : &s->cells;
    c->stamp = &hs->stamp;
    c->step = 2;
    memset(hs->e, 0, sizeof hs->e);
    hs->area = hs->volume = 0;
    memset(hs->att, 0, sizeof hs->att);
    memset(hs->acc, 0, sizeof hs->acc);
    c->e = hs->e;
    c->area = &hs->area;
    c->volume = &hs->volume;
    c->att = hs->att;
    c->acc = hs->acc;
  }
  p->gen++;
  tt_team_start(p->team);
  half(p, 0);
  tt_team_finish(p->team);
  for (int k = 0; k < 2; k++) {
    const half_state *hs = &p->h[k];
    for (int j = 0; j < TT_NENERGY; j++) s->e[j] += hs->e[j];
    s->area += hs->area;
    s->volume += hs->volume;
    for (int j = 0; j < TT_NMOVE; j++) {
      s->att[j] += hs->att[j];
      s->acc[j] += hs->acc[j];
    }
  }
  s->stamp = p->h[0].stamp > p->h[1].stamp ? p->h[0].stamp : p->h[1].stamp;
}

void tt_sweep(tt_sim *s) {
  tt_mesh *m = s->m;
  tt_sim_update_movable(s);
  long want[TT_NMOVE];
  want[TT_MOVE_SHIFT] = s->nmovable ? quota(s->weight[TT_MOVE_SHIFT], m->nv) : 0;
  want[TT_MOVE_ROTATE] = s->dir && s->nmovable ? quota(s->weight[TT_MOVE_ROTATE], m->nv) : 0;
  want[TT_MOVE_FLIP] = quota(s->weight[TT_MOVE_FLIP], m->ne);
  if (s->split && !(s->terms & TRACK_VOLUME)) {
    split_sweep(s, want);
  } else {
    ctx c;
    ctx_serial(s, &c);
    attempts(s, &c, 0, want, plan_for(&s->plan, s->plan_want, want));
  }
  s->sweeps++;
}
