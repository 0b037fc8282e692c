/*
** state.h: the simulation state. A tt_sim owns a mesh, its geometry
** caches, the hashed cell list, the random generator, the per-vertex
** parameters, the directors (only when a nematic term is on), the energy
** caches with their running totals, the move settings and counters, and
** the activity if it has one.
** This header is the bottom layer the energy (energy.h) and the moves
** (moves.h) build on; the life cycle and the setters, which need both,
** are one layer up in sim.h. state.c keeps what the state knows of itself
** without them: the movable list and the totals.
*/
#ifndef TT_STATE_H
#define TT_STATE_H

#include <gsl/gsl_rng.h>
#include <stddef.h>

#include "cells.h"
#include "geometry.h"
#include "mesh.h"

#include "tentacle/tentacle.h"

/* the terms (TT_TERM_*), energy components (TT_E_*) and moves
** (TT_MOVE_*) are in the public header */

typedef struct tt_sim tt_sim;
typedef struct tt_split tt_split;
/* the vertex energies (bending, H_par, H_perp) of v[0..n-1], n <=
** TT_BATCH, into e[0][i], e[1][i], e[2][i] */
typedef void (*tt_vertex_energy_fn)(const tt_sim *s, const int *v, int n, double e[3][TT_BATCH]);

struct tt_sim {
  tt_mesh *m;
  tt_geom g;
  tt_cells cells;
  gsl_rng *rng;
  unsigned terms;
  tt_vertex_energy_fn vertex_energy; /* chosen from the terms that are on */

  /* per-vertex parameters; the anisotropic ones only with TT_TERM_ANISO */
  double *kappa, *kpar, *kperp, *c_par, *c_perp;
  double *dir;           /* 3 nv unit tangent directors, or NULL */
  double *mdir;          /* 3 nv: N_v x n_v with the directors (the second
                               tangent axis the LL bonds use), kept with
                               every change of a normal or director */
  double *pin_dir;       /* 3 nv: frozen directions of pinned vertices
                               (with directors); a pinned director is the
                               tangent projection of its frozen direction */
  unsigned char *pinned; /* nv: no shift, no rotation, no flip */
  unsigned char *held;   /* nv: director held along the tangent projection
                               of its pin_dir; shifts and flips go on, no
                               rotation (with directors; else all 0) */
  int *label;            /* nv: zone label that travels with the vertex
                               (starts as the build tag; set from Lua) */
  double eps_ll;         /* Lebwohl-Lasher coupling */
  double kv, v0, dp;     /* volume modulus, target volume, pressure */
  double beta;           /* 1 / temperature (k_B T = 1 / beta) */
  tt_activity *act;      /* the switching (activity.h), owned, or NULL */
  char errmsg[160];      /* why the last refused call refused (tt_sim_errmsg) */

  /* energy caches and running totals */
  double *eb;           /* nv: bending energy of each vertex */
  double *ea;           /* 2 nv: H_par and H_perp energies, or NULL */
  double *ell;          /* ne: LL energy of each bond, or NULL */
  double e[TT_NENERGY]; /* running totals */
  double area;          /* running total of the area */
  double volume;        /* running total of the volume, kept only while
                               a volume or pressure term is on: read it with
                               tt_sim_volume */

  /* moves */
  double sigma;            /* shift: half width of the cube (a0) */
  double sigma_phi;        /* rotation: half width of the angle (rad) */
  double weight[TT_NMOVE]; /* attempts per sweep: shift, rotate per N, flip per N_L */
  long long att[TT_NMOVE], acc[TT_NMOVE];
  long long sweeps;

  /* scratch */
  unsigned *emark; /* ne: stamps for de-duplicating bonds */
  unsigned stamp;
  int *movable; /* unpinned vertices */
  int nmovable;
  int movable_stale;        /* pins changed: rebuild movable before a sweep */
  unsigned char *plan;      /* the kinds of a sweep's attempts, in order, or NULL */
  long plan_want[TT_NMOVE]; /* the quotas plan was made for */
  tt_split *split;          /* the second thread of split sweeps, or NULL */
};

/* rebuild the list of movable vertices if pins changed (sweeps do it) */
void tt_sim_update_movable(tt_sim *s);
/* write the message of a refusal (printf format) into s->errmsg; st */
int tt_sim_refuse(tt_sim *s, int st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* declared in the public header: tt_sim_energy, tt_sim_volume */

#endif
