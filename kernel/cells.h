/*
** cells.h: the hashed cell list behind self-avoidance. Space is cut into
** cubes of side TT_CELL = 2 (twice the bead diameter: the unit ball around
** a point meets at most 2 cubes along each axis, so a query probes 8
** cubes, never 27); cube coordinates are hashed into a table of 2^k
** buckets. A bucket holds TT_SLOTS vertices in place, each with a float
** copy of its position, so a query reads 8 buckets front to back with no
** pointer chasing and no branch per vertex; the float test only filters
** (its margin covers float rounding at any coordinate the surface has
** reached), every candidate it passes is decided in double precision.
** More vertices than slots in a bucket go to an overflow list threaded
** through per-vertex arrays. Unbounded: the surface may go anywhere.
*/
#ifndef TT_CELLS_H
#define TT_CELLS_H

#include <stddef.h>

#define TT_CELL 2.0
#define TT_SLOTS 8

typedef struct tt_bucket {
  float x[TT_SLOTS], y[TT_SLOTS], z[TT_SLOTS]; /* free slots: far away */
  int id[TT_SLOTS];                            /* vertex, -1 if free */
} tt_bucket;

typedef struct tt_cells {
  int nv;
  unsigned mask;     /* buckets - 1 */
  tt_bucket *b;      /* buckets */
  int *head;         /* buckets: first overflow vertex, -1 if none */
  int *next, *prev;  /* nv: overflow links, -1 at the ends */
  unsigned *bucket;  /* nv: the bucket each vertex is in */
  signed char *slot; /* nv: its slot there, -1 if on the overflow list */
  double reach;      /* bound on |coordinate| of every position stored */
} tt_cells;

int tt_cells_init(tt_cells *c, int nv, const double *x);
void tt_cells_destroy(tt_cells *c);
unsigned tt_cells_bucket(const tt_cells *c, const double p[3]);
/* vertex v is now at p (its bucket entry and float copy follow) */
void tt_cells_move(tt_cells *c, int v, const double p[3]);
/* 1 if some vertex other than skip is closer than 1 to p, else 0 */
int tt_cells_clash(const tt_cells *c, const double *x, const double p[3], int skip);
/* the same, leaving out every vertex w with side[w] == other: their
** positions are not read (a split sweep's other thread may be writing
** them; it never brings them near p) */
int tt_cells_clash_except(const tt_cells *c, const double *x, const double p[3], int skip,
                          const signed char *side, int other);
size_t tt_cells_bytes(const tt_cells *c);

#endif
