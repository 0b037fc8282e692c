/*
** cells.h: the hashed cell list behind self-avoidance. Space is cut into
** cubes of side TT_CELL = 2 (twice the bead diameter: the unit ball around
** a point meets at most 2 cubes along each axis, so a query probes 8
** cubes, never 27); cube coordinates are hashed into a table of 2^k
** buckets, each a doubly linked list threaded through per-vertex arrays.
** Unbounded: the surface may go anywhere, nothing to outgrow.
*/
#ifndef TT_CELLS_H
#define TT_CELLS_H

#include <stddef.h>

#define TT_CELL 2.0

typedef struct tt_cells {
  int nv;
  unsigned mask;    /* buckets - 1 */
  int *head;        /* buckets: first vertex, -1 if empty */
  int *next, *prev; /* nv: list links, -1 at the ends */
  unsigned *bucket; /* nv: the bucket each vertex is in */
} tt_cells;

int tt_cells_init(tt_cells *c, int nv, const double *x);
void tt_cells_destroy(tt_cells *c);
unsigned tt_cells_bucket(const tt_cells *c, const double p[3]);
/* move vertex v to position p's bucket (no-op if the bucket is the same) */
void tt_cells_move(tt_cells *c, int v, const double p[3]);
/* 1 if some vertex other than skip is closer than 1 to p, else 0 */
int tt_cells_clash(const tt_cells *c, const double *x, const double p[3],
                   int skip);
size_t tt_cells_bytes(const tt_cells *c);

#endif
