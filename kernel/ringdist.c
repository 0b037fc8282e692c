/*
** ringdist.c: the heap and the two-ring Dijkstra of ringdist.h.
*/
#include "ringdist.h"

#include <math.h>

static void heap_swap(tt_heap *q, int i, int j) {
  int a = q->h[i], b = q->h[j];
  q->h[i] = b;
  q->h[j] = a;
  q->pos[b] = i;
  q->pos[a] = j;
}

static void heap_up(tt_heap *q, int i) {
  while (i > 0) {
    int p = (i - 1) / 2;
    if (q->d[q->h[p]] <= q->d[q->h[i]]) break;
    heap_swap(q, i, p);
    i = p;
  }
}

static void heap_down(tt_heap *q, int i) {
  for (;;) {
    int l = 2 * i + 1, r = l + 1, b = i;
    if (l < q->n && q->d[q->h[l]] < q->d[q->h[b]]) b = l;
    if (r < q->n && q->d[q->h[r]] < q->d[q->h[b]]) b = r;
    if (b == i) return;
    heap_swap(q, i, b);
    i = b;
  }
}

void tt_heap_push(tt_heap *q, int v) {
  if (q->pos[v] >= 0) {
    heap_up(q, q->pos[v]);
    return;
  }
  q->h[q->n] = v;
  q->pos[v] = q->n++;
  heap_up(q, q->n - 1);
}

int tt_heap_pop(tt_heap *q) {
  int v = q->h[0];
  q->pos[v] = -2; /* done */
  if (--q->n > 0) {
    q->h[0] = q->h[q->n];
    q->pos[q->h[0]] = 0;
    heap_down(q, 0);
  }
  return v;
}

static double dist3(const double *a, const double *b) {
  double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

void tt_ring_dijkstra(const tt_mesh *m, const int *lab, double *dist, tt_heap *q) {
  int *pos = q->pos;
  while (q->n > 0) {
    int v = tt_heap_pop(q);
    const int *r = TT_RING(m, v);
    for (int k = 0; k < m->deg[v]; k++) {
      int w = m->he_to[r[k]];
      if (lab[w] != lab[v]) continue;
      /* w itself, then the two-ring through w */
      for (int k2 = -1; k2 < m->deg[w]; k2++) {
        int u = k2 < 0 ? w : m->he_to[TT_RING(m, w)[k2]];
        if (u == v || lab[u] != lab[v] || pos[u] == -2) continue;
        double nd = dist[v] + dist3(m->x + 3 * v, m->x + 3 * u);
        if (nd < dist[u]) {
          dist[u] = nd;
          tt_heap_push(q, u);
        }
      }
    }
  }
}
