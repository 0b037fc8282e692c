/*
** ringdist.h: geodesic distances within labelled regions of the mesh, for
** the analysis (tube lengths, tube axes). An indexed binary min-heap of
** vertices keyed on a distance array, and Dijkstra over one- and two-ring
** neighbours with the same label, weighted by chord length (12 directions
** on a regular lattice: at most 3.5% long, where edges alone give up to
** 15%). Private to the kernel; nothing is allocated here.
*/
#ifndef TT_RINGDIST_H
#define TT_RINGDIST_H

#include "mesh.h"

/* h: the heap's vertices (room for nv); pos[v]: v's place in h, -1 off the
** heap, -2 done; n: its size; d: the keys */
typedef struct tt_heap {
  int *h, *pos, n;
  const double *d;
} tt_heap;

/* insert v, or move it up after its key dropped */
void tt_heap_push(tt_heap *q, int v);
/* remove and return the vertex of least key (q->n > 0); marks it done */
int tt_heap_pop(tt_heap *q);

/* Dijkstra from the sources already in q (dist 0; every other vertex at
** INFINITY with pos -1) over one- and two-ring neighbours u of v with
** lab[u] == lab[v], edge weight |x_u - x_v| */
void tt_ring_dijkstra(const tt_mesh *m, const int *lab, double *dist, tt_heap *q);

#endif
