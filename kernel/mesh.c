/*
** mesh.c: construction of the half-edge mesh from a face list, the
** topological edge flip, one-ring queries and the invariant checker.
*/
#include "mesh.h"
#include "fileio.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- */
/* construction                                                      */

typedef struct {
  int lo, hi, he;
} dedge; /* directed edge, sort key */

static int dedge_cmp(const void *pa, const void *pb) {
  const dedge *a = pa, *b = pb;
  if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
  if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
  return 0;
}

static tt_mesh *mesh_alloc(int nv, int nf, int ne) {
  tt_mesh *m = calloc(1, sizeof *m);
  if (!m) return NULL;
  m->nv = nv;
  m->nf = nf;
  m->ne = ne;
  m->x = calloc(3 * (size_t)nv, sizeof(double));
  m->he_to = malloc(sizeof(int) * 2 * (size_t)ne);
  m->he_next = malloc(sizeof(int) * 2 * (size_t)ne);
  m->he_face = malloc(sizeof(int) * 2 * (size_t)ne);
  m->v_he = malloc(sizeof(int) * (size_t)nv);
  m->f_he = malloc(sizeof(int) * (size_t)nf);
  m->deg = calloc((size_t)nv, sizeof(int));
  m->tag = calloc((size_t)nv, 1);
  m->ring = malloc(sizeof(int) * TT_DEG_MAX * (size_t)nv);
  if (!m->x || !m->he_to || !m->he_next || !m->he_face || !m->v_he || !m->f_he || !m->deg ||
      !m->tag || !m->ring) {
    tt_mesh_free(m);
    return NULL;
  }
  for (size_t i = 0; i < TT_DEG_MAX * (size_t)nv; i++) m->ring[i] = -1; /* unused slots */
  return m;
}

int tt_mesh_new(int nv, const double *x, int nf, const int *faces, tt_mesh **out) {
  *out = NULL;
  if (nv < 4 || nf < 4 || (nf & 1) || !x || !faces) return TT_EINVAL;
  for (int i = 0; i < 3 * nf; i++)
    if (faces[i] < 0 || faces[i] >= nv) return TT_EINVAL;
  if (3 * nf % 2) return TT_ETOPO;
  int ne = 3 * nf / 2;
  if (nv - ne + nf != 2) return TT_ETOPO;
  dedge *de = malloc(sizeof *de * 3 * (size_t)nf);
  tt_mesh *m = mesh_alloc(nv, nf, ne);
  if (!de || !m) {
    free(de);
    tt_mesh_free(m);
    return TT_ENOMEM;
  }
  memcpy(m->x, x, sizeof(double) * 3 * (size_t)nv);
  for (int f = 0; f < nf; f++)
    for (int k = 0; k < 3; k++) {
      int a = faces[3 * f + k], b = faces[3 * f + (k + 1) % 3];
      dedge *d = &de[3 * f + k];
      d->lo = a < b ? a : b;
      d->hi = a < b ? b : a;
      d->he = 3 * f + k; /* provisional: face slot */
    }
  qsort(de, 3 * (size_t)nf, sizeof *de, dedge_cmp);
  /* each undirected edge must appear exactly twice, once each way */
  int *slot_he = malloc(sizeof(int) * 3 * (size_t)nf);
  if (!slot_he) {
    free(de);
    tt_mesh_free(m);
    return TT_ENOMEM;
  }
  int st = TT_OK, e = 0;
  for (int i = 0; i < 3 * nf; i += 2, e++) {
    if (i + 1 >= 3 * nf || dedge_cmp(&de[i], &de[i + 1]) != 0 ||
        (i + 2 < 3 * nf && dedge_cmp(&de[i], &de[i + 2]) == 0) || de[i].lo == de[i].hi) {
      st = TT_ETOPO;
      break;
    }
    int s0 = de[i].he, s1 = de[i + 1].he;
    int a0 = faces[s0], a1 = faces[s1];
    if (a0 == a1) {
      st = TT_ETOPO;
      break;
    } /* inconsistent orientation */
    slot_he[s0] = 2 * e;
    slot_he[s1] = 2 * e + 1;
  }
  if (st == TT_OK && e != ne) st = TT_ETOPO;
  if (st == TT_OK) {
    for (int f = 0; f < nf; f++) {
      for (int k = 0; k < 3; k++) {
        int h = slot_he[3 * f + k];
        int b = faces[3 * f + (k + 1) % 3];
        m->he_to[h] = b;
        m->he_next[h] = slot_he[3 * f + (k + 1) % 3];
        m->he_face[h] = f;
        m->v_he[faces[3 * f + k]] = h;
        m->deg[faces[3 * f + k]]++;
      }
      m->f_he[f] = slot_he[3 * f];
    }
    /* every vertex used, a single umbrella around it, degree in range */
    for (int v = 0; v < nv && st == TT_OK; v++) {
      if (m->deg[v] == 0 || m->deg[v] > TT_DEG_MAX) {
        st = TT_ETOPO;
        break;
      }
      int h0 = m->v_he[v], h = h0, n = 0;
      do {
        if (n < TT_DEG_MAX) TT_RING(m, v)[n] = h;
        n++;
        h = tt_he_rot(m, h);
      } while (h != h0 && n <= m->deg[v]);
      if (n != m->deg[v]) st = TT_ETOPO;
    }
  }
  free(slot_he);
  free(de);
  if (st != TT_OK) {
    tt_mesh_free(m);
    return st;
  }
  *out = m;
  return TT_OK;
}

int tt_mesh_clone(const tt_mesh *m, tt_mesh **out) {
  tt_mesh *c = mesh_alloc(m->nv, m->nf, m->ne);
  *out = NULL;
  if (!c) return TT_ENOMEM;
  size_t nh = 2 * (size_t)m->ne;
  memcpy(c->x, m->x, sizeof(double) * 3 * (size_t)m->nv);
  memcpy(c->he_to, m->he_to, sizeof(int) * nh);
  memcpy(c->he_next, m->he_next, sizeof(int) * nh);
  memcpy(c->he_face, m->he_face, sizeof(int) * nh);
  memcpy(c->v_he, m->v_he, sizeof(int) * (size_t)m->nv);
  memcpy(c->f_he, m->f_he, sizeof(int) * (size_t)m->nf);
  memcpy(c->deg, m->deg, sizeof(int) * (size_t)m->nv);
  memcpy(c->tag, m->tag, (size_t)m->nv);
  memcpy(c->ring, m->ring, sizeof(int) * TT_DEG_MAX * (size_t)m->nv);
  *out = c;
  return TT_OK;
}

void tt_mesh_free(tt_mesh *m) {
  if (!m) return;
  free(m->x);
  free(m->he_to);
  free(m->he_next);
  free(m->he_face);
  free(m->v_he);
  free(m->f_he);
  free(m->deg);
  free(m->tag);
  free(m->ring);
  free(m);
}

size_t tt_mesh_bytes(const tt_mesh *m) {
  return sizeof *m + (size_t)m->nv * (3 * sizeof(double) + (2 + TT_DEG_MAX) * sizeof(int) + 1) +
         (size_t)m->ne * 6 * sizeof(int) + (size_t)m->nf * sizeof(int);
}

/* ---------------------------------------------------------------- */
/* queries                                                           */

void tt_mesh_faces(const tt_mesh *m, int *faces) {
  for (int f = 0; f < m->nf; f++) {
    int h = m->f_he[f];
    faces[3 * f] = tt_he_from(m, h);
    faces[3 * f + 1] = m->he_to[h];
    faces[3 * f + 2] = m->he_to[m->he_next[h]];
  }
}

int tt_mesh_find_he(const tt_mesh *m, int a, int b) {
  const int *r = TT_RING(m, a);
  for (int k = 0; k < m->deg[a]; k++)
    if (m->he_to[r[k]] == b) return r[k];
  return -1;
}

int tt_mesh_ring(const tt_mesh *m, int v, int *nb) {
  const int *r = TT_RING(m, v);
  for (int k = 0; k < m->deg[v]; k++) nb[k] = m->he_to[r[k]];
  return m->deg[v];
}

/* ---------------------------------------------------------------- */
/* flip                                                              */

static void ring_remove(tt_mesh *m, int v, int h) {
  int *r = TT_RING(m, v), n = m->deg[v], k = 0;
  while (r[k] != h) k++;
  for (; k < n - 1; k++) r[k] = r[k + 1];
  r[n - 1] = -1;
  m->deg[v] = n - 1;
}

static void ring_insert_after(tt_mesh *m, int v, int after, int h) {
  int *r = TT_RING(m, v), n = m->deg[v], k = 0;
  while (r[k] != after) k++;
  for (int j = n; j > k + 1; j--) r[j] = r[j - 1];
  r[k + 1] = h;
  m->deg[v] = n + 1;
}

void tt_mesh_flip(tt_mesh *m, int e) {
  int h = 2 * e, t = h ^ 1;
  int h1 = m->he_next[h], h2 = m->he_next[h1];
  int t1 = m->he_next[t], t2 = m->he_next[t1];
  int a = m->he_to[t], b = m->he_to[h];
  int c = m->he_to[h1], d = m->he_to[t1];
  int f1 = m->he_face[h], f2 = m->he_face[t];
  /* f1 = (d, c, a): h d->c, h2 c->a, t1 a->d */
  m->he_to[h] = c;
  m->he_next[h] = h2;
  m->he_next[h2] = t1;
  m->he_next[t1] = h;
  m->he_face[t1] = f1;
  /* f2 = (c, d, b): t c->d, t2 d->b, h1 b->c */
  m->he_to[t] = d;
  m->he_next[t] = t2;
  m->he_next[t2] = h1;
  m->he_next[h1] = t;
  m->he_face[h1] = f2;
  m->f_he[f1] = h;
  m->f_he[f2] = t;
  ring_remove(m, a, h);
  ring_remove(m, b, t);
  ring_insert_after(m, c, h2, t); /* c: ..., c->a, c->d, c->b, ... */
  ring_insert_after(m, d, t2, h); /* d: ..., d->b, d->c, d->a, ... */
  m->v_he[a] = TT_RING(m, a)[0];
  m->v_he[b] = TT_RING(m, b)[0];
  m->v_he[c] = TT_RING(m, c)[0];
  m->v_he[d] = TT_RING(m, d)[0];
}

/* ---------------------------------------------------------------- */
/* invariant checker                                                 */


static double dist2(const double *p, const double *q) {
  double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return dx * dx + dy * dy + dz * dz;
}

static void face_normal(const tt_mesh *m, int f, double n[3]) {
  int h = m->f_he[f];
  const double *a = m->x + 3 * tt_he_from(m, h);
  const double *b = m->x + 3 * m->he_to[h];
  const double *c = m->x + 3 * m->he_to[m->he_next[h]];
  double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  n[0] = u[1] * w[2] - u[2] * w[1];
  n[1] = u[2] * w[0] - u[0] * w[2];
  n[2] = u[0] * w[1] - u[1] * w[0];
  double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (l > 0) {
    n[0] /= l;
    n[1] /= l;
    n[2] /= l;
  }
}

typedef struct {
  double x;
  int v;
} xkey;
static int by_x(const void *pa, const void *pb) {
  double a = ((const xkey *)pa)->x, b = ((const xkey *)pb)->x;
  return a < b ? -1 : a > b;
}

int tt_mesh_check(const tt_mesh *m, int geom, char *msg, size_t len) {
  int nv = m->nv, nf = m->nf, ne = m->ne, nh = 2 * ne;
  if (msg && len) msg[0] = 0;
  if (nv - ne + nf != 2)
    return tt_msg(msg, len, TT_ETOPO, "Euler characteristic %d, not 2", nv - ne + nf);
  if (3 * nf != 2 * ne)
    return tt_msg(msg, len, TT_ETOPO, "3 faces != 2 edges (%d faces, %d edges)", nf, ne);
  for (int h = 0; h < nh; h++) {
    int n1 = m->he_next[h];
    if (n1 < 0 || n1 >= nh || m->he_to[h] < 0 || m->he_to[h] >= nv || m->he_face[h] < 0 ||
        m->he_face[h] >= nf)
      return tt_msg(msg, len, TT_ETOPO, "half-edge %d has an index out of range", h);
    if (m->he_next[m->he_next[n1]] != h)
      return tt_msg(msg, len, TT_ETOPO, "face of half-edge %d is not a triangle", h);
    if (m->he_face[n1] != m->he_face[h])
      return tt_msg(msg, len, TT_ETOPO, "half-edge %d and its next lie in different faces", h);
    if (tt_he_from(m, n1) != m->he_to[h])
      return tt_msg(msg, len, TT_ETOPO, "half-edge %d: next does not start at its head", h);
    if (m->he_face[h] == m->he_face[h ^ 1])
      return tt_msg(msg, len, TT_ETOPO, "edge %d has the same face on both sides", h >> 1);
    if (m->he_to[h] == m->he_to[h ^ 1])
      return tt_msg(msg, len, TT_ETOPO, "edge %d is a loop", h >> 1);
  }
  for (int f = 0; f < nf; f++)
    if (m->he_face[m->f_he[f]] != f)
      return tt_msg(msg, len, TT_ETOPO, "face %d: its half-edge lies in another face", f);
  int *cnt = calloc((size_t)nv, sizeof(int));
  int *mark = malloc(sizeof(int) * (size_t)nv);
  if (!cnt || !mark) {
    free(cnt);
    free(mark);
    return TT_ENOMEM;
  }
  int st = TT_OK;
  for (int h = 0; h < nh; h++) cnt[tt_he_from(m, h)]++;
  for (int v = 0; v < nv; v++) mark[v] = -1;
  for (int v = 0; v < nv && st == TT_OK; v++) {
    if (tt_he_from(m, m->v_he[v]) != v) {
      st = tt_msg(msg, len, TT_ETOPO, "vertex %d: its half-edge does not leave it", v);
      break;
    }
    int h0 = m->v_he[v], h = h0, n = 0;
    do {
      int w = m->he_to[h];
      if (mark[w] == v) {
        st = tt_msg(msg, len, TT_ETOPO, "duplicate edge %d-%d", v, w);
        break;
      }
      mark[w] = v;
      n++;
      h = tt_he_rot(m, h);
    } while (h != h0 && n <= cnt[v]);
    if (st != TT_OK) break;
    if (n != cnt[v])
      st = tt_msg(msg, len, TT_ETOPO,
                  "vertex %d is not a single umbrella (%d of %d edges on its ring)", v, n, cnt[v]);
    else if (m->deg[v] != n)
      st = tt_msg(msg, len, TT_ETOPO, "vertex %d: stored degree %d, actual %d", v, m->deg[v], n);
    else if (n < TT_DEG_MIN || n > TT_DEG_MAX)
      st = tt_msg(msg, len, TT_ETOPO, "vertex %d has degree %d, outside [%d, %d]", v, n, TT_DEG_MIN,
                  TT_DEG_MAX);
    else {
      const int *r = TT_RING(m, v);
      for (int k = 0; k < n; k++)
        if (r[k] < 0 || r[k] >= nh || tt_he_from(m, r[k]) != v ||
            (k > 0 && tt_he_rot(m, r[k - 1]) != r[k]) || (k == 0 && r[0] != m->v_he[v])) {
          st = tt_msg(msg, len, TT_ETOPO, "vertex %d: ring entry %d is out of order", v, k);
          break;
        }
      for (int k = n; k < TT_DEG_MAX && st == TT_OK; k++) /* the moves rely on it */
        if (r[k] != -1)
          st = tt_msg(msg, len, TT_ETOPO, "vertex %d: unused ring slot %d is %d, not -1", v, k,
                      r[k]);
    }
  }
  free(cnt);
  free(mark);
  if (st != TT_OK || !geom) return st;
  for (int v = 0; v < 3 * nv; v++)
    if (!isfinite(m->x[v]))
      return tt_msg(msg, len, TT_EGEOM, "vertex %d has a non-finite coordinate", v / 3);
  for (int e = 0; e < ne; e++) {
    int a = m->he_to[2 * e + 1], b = m->he_to[2 * e];
    double l2 = dist2(m->x + 3 * a, m->x + 3 * b);
    if (l2 < TT_TETHER_MIN2 || l2 >= TT_TETHER_MAX2)
      return tt_msg(msg, len, TT_EGEOM, "tether %d-%d has length %.6f, outside [1, sqrt 3)", a, b,
                    sqrt(l2));
    double n1[3], n2[3];
    face_normal(m, m->he_face[2 * e], n1);
    face_normal(m, m->he_face[2 * e + 1], n2);
    double dot = n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2];
    if (dot < TT_HINGE_MIN)
      return tt_msg(msg, len, TT_EGEOM, "hinge %d-%d folded: face normals dot %.4f < %.2f", a, b,
                    dot, TT_HINGE_MIN);
  }
  xkey *ord = malloc(sizeof *ord * (size_t)nv);
  if (!ord) return TT_ENOMEM;
  for (int v = 0; v < nv; v++) {
    ord[v].x = m->x[3 * v];
    ord[v].v = v;
  }
  qsort(ord, (size_t)nv, sizeof *ord, by_x);
  for (int i = 0; i < nv && st == TT_OK; i++) {
    const double *p = m->x + 3 * ord[i].v;
    for (int j = i + 1; j < nv; j++) {
      const double *q = m->x + 3 * ord[j].v;
      if (q[0] - p[0] >= 1.0) break;
      if (dist2(p, q) < TT_BEAD2) {
        st = tt_msg(msg, len, TT_EGEOM, "vertices %d and %d are %.6f apart, closer than 1",
                    ord[i].v, ord[j].v, sqrt(dist2(p, q)));
        break;
      }
    }
  }
  free(ord);
  return st;
}

/* ---------------------------------------------------------------- */
/* graph rings                                                       */

int tt_mesh_rings(const tt_mesh *m, int v, int k, int *dist, int *queue) {
  for (int w = 0; w < m->nv; w++) dist[w] = -1;
  int head = 0, tail = 0;
  dist[v] = 0;
  queue[tail++] = v;
  while (head < tail) {
    int w = queue[head++];
    if (dist[w] >= k) continue;
    const int *r = TT_RING(m, w);
    for (int j = 0; j < m->deg[w]; j++) {
      int x = m->he_to[r[j]];
      if (dist[x] < 0) {
        dist[x] = dist[w] + 1;
        queue[tail++] = x;
      }
    }
  }
  return tail;
}
