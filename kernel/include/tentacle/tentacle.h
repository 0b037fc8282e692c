/*
** tentacle/tentacle.h: the public C API of the tentacle kernel, the only
** kernel header a host (the Lua bindings, a C program) includes. A fluid
** triangulated membrane with a nematic director field and active
** switching (docs/model.md), driven by Monte Carlo sweeps.
**
** Handles. tt_sim (the simulation: mesh, parameters, directors, energy
** caches, generator, move settings), tt_activity (the switching on a zone
** of vertices) and tt_mesh (a surface, owned by a sim once given to it)
** are opaque: a host reaches them only through the functions below. The
** structs declared here are plain data (options and results) that the
** caller owns.
**
** Indices are 0-based vertex, face and edge numbers. Functions that can
** fail return a status (TT_OK is 0, the others below; tt_strerror names
** them) and change nothing on failure unless said otherwise. Arrays
** passed in are the caller's and are not kept; pointers returned by the
** view accessors (tt_sim_positions, ...) point into the sim, are
** read-only, and stay valid until the next call that changes the sim.
** Units: lengths in a0 (the tether bead diameter), energies in k_B T.
**
** Threads: one sim (and its activity) is used by one thread at a time;
** distinct sims share nothing and may run on different threads at once.
** A sim with tt_sim_set_threads(s, 2) runs each sweep on two threads
** itself.
**
** docs/c-api.md describes the API as a whole.
*/
#ifndef TENTACLE_TENTACLE_H
#define TENTACLE_TENTACLE_H

#include <stddef.h>

/* ====================================================================== */
/* status codes                                                            */

enum {
  TT_OK = 0,
  TT_ENOMEM,   /* allocation failed */
  TT_EINVAL,   /* argument out of its domain */
  TT_ETOPO,    /* topology is not a closed orientable 2-manifold */
  TT_EGEOM,    /* a hard geometric constraint is violated */
  TT_EIO,      /* reading or writing a file failed */
  TT_ECORRUPT, /* data failed a format or checksum test */
  TT_EGSL,     /* a GSL routine returned an error status */
  TT_EOWNED,   /* the value belongs to another object (an activity-zone
                   vertex's c_perp belongs to the activity) */
  TT_NSTATUS
};

/* a short name of a status ("out of memory", ...), never NULL */
const char *tt_strerror(int status);

/* ====================================================================== */
/* handles and constants                                                   */

typedef struct tt_sim tt_sim;
typedef struct tt_activity tt_activity;
typedef struct tt_mesh tt_mesh;

/* the largest vertex degree: room for a vertex's neighbours */
#define TT_DEG_MAX 9

/* build tags: the part of the body plan a vertex was built in */
enum { TT_TAG_NONE = 0, TT_TAG_APEX, TT_TAG_CAP, TT_TAG_CYLINDER, TT_TAG_FOOT, TT_NTAG };

/* energy terms beyond isotropic bending (always on; kappa may be 0) */
enum {
  TT_TERM_ANISO = 1u << 0,    /* kpar/2 (H_par - cpar)^2 + kperp/2 (H_perp - c_perp)^2 */
  TT_TERM_LL = 1u << 1,       /* -eps_LL sum cos^2 phi_ij */
  TT_TERM_VOLUME = 1u << 2,   /* K_V / (2 V0) (V - V0)^2 */
  TT_TERM_PRESSURE = 1u << 3, /* -dP V */
  TT_TERM_ALL = 15u
};
#define TT_TERM_NEMATIC (TT_TERM_ANISO | TT_TERM_LL)

/* components of the energy, in k_B T */
enum { TT_E_BEND, TT_E_PAR, TT_E_PERP, TT_E_LL, TT_E_VOLUME, TT_E_PRESSURE, TT_NENERGY };

/* the kinds of Monte Carlo move */
enum { TT_MOVE_SHIFT, TT_MOVE_ROTATE, TT_MOVE_FLIP, TT_NMOVE };

/* per-vertex parameters (the anisotropic ones exist with TT_TERM_ANISO) */
enum { TT_PARAM_KAPPA, TT_PARAM_KPAR, TT_PARAM_KPERP, TT_PARAM_CPAR, TT_PARAM_CPERP, TT_NPARAM };

/* ====================================================================== */
/* builders                                                                */

/* Geodesic icosphere of frequency nu in [1, TT_ICO_NU_MAX]: N = 10 nu^2 +
** 2 vertices, shortest edge 1.02; its radius into *radius (may be NULL) */
#define TT_ICO_NU_MAX 4096
int tt_build_icosphere(int nu, tt_mesh **out, double *radius);

/* The hydra body plan (docs/model.md section 6); tt_hydra_defaults fills
** the options, tt_build_hydra writes the outputs. */
#define TT_HYDRA_N_MIN 200
#define TT_HYDRA_N_MAX 1000000
#define TT_HYDRA_RATIO_MIN 0.25
#define TT_HYDRA_RATIO_MAX 10.0
typedef struct tt_hydra_opts {
  int n;               /* approximate vertex count (>= 200) */
  double length_ratio; /* cylinder length over radius, L / R (default 1.5) */
  /* outputs, written by tt_build_hydra */
  double radius; /* R, in a0 */
  double length; /* L, in a0 */
  double z_cap;  /* z of the cap's base (top of the cylinder) */
  double z_foot; /* z of the foot's rim (bottom of the cylinder) */
  double corner; /* radius of the rounded rim joining disc and cylinder */
  int apex;      /* index of the head apex vertex (top of the cap) */
} tt_hydra_opts;
void tt_hydra_defaults(tt_hydra_opts *o);
int tt_build_hydra(tt_hydra_opts *o, tt_mesh **out);

/* free a mesh that was not given to a sim */
void tt_mesh_free(tt_mesh *m);

/* Graph distances from v up to k links into dist (nv ints, -1 beyond k),
** the reached vertices in breadth-first order (v first, each ring in the
** order its vertices were found) into queue (room for nv); returns how
** many were reached */
int tt_mesh_rings(const tt_mesh *m, int v, int k, int *dist, int *queue);

/* ====================================================================== */
/* the simulation                                                          */

/* Take ownership of mesh m (also on failure) and build the state around
** it: kappa = 10 everywhere, no other term, beta = 1, sigma = 0.1,
** sigma_phi = 0.5, move weights 1, the generator seeded with seed.
** TT_EGEOM unless the mesh satisfies every hard constraint. */
int tt_sim_new(tt_mesh *m, unsigned long seed, tt_sim **out);
void tt_sim_free(tt_sim *s);

/* sizes and read-only views */
int tt_sim_nv(const tt_sim *s);
int tt_sim_ne(const tt_sim *s);
int tt_sim_nf(const tt_sim *s);
const tt_mesh *tt_sim_mesh(const tt_sim *s);
const double *tt_sim_positions(const tt_sim *s); /* 3 nv */
const double *tt_sim_directors(const tt_sim *s); /* 3 nv, NULL without */
const double *tt_sim_frozen(const tt_sim *s);    /* 3 nv frozen directions
                                                     of pinned vertices, NULL
                                                     without directors */
/* the faces as 3 nf vertex indices, counter-clockwise from outside */
void tt_sim_faces(const tt_sim *s, int *faces);
/* the neighbours of v counter-clockwise into nb (TT_DEG_MAX); the degree */
int tt_sim_neighbours(const tt_sim *s, int v, int *nb);
/* every mesh invariant, hard constraints included: TT_OK, or TT_ETOPO /
** TT_EGEOM / TT_ENOMEM with the first failing one named in msg */
int tt_sim_check(const tt_sim *s, char *msg, size_t msglen);

/* per-vertex queries (v a valid index) */
int tt_sim_tag(const tt_sim *s, int v);   /* TT_TAG_* */
int tt_sim_label(const tt_sim *s, int v); /* zone label (starts as the tag) */
int tt_sim_degree(const tt_sim *s, int v);
int tt_sim_pinned(const tt_sim *s, int v);
/* unit vertex normal into n, the vertex area as the result */
double tt_sim_normal(const tt_sim *s, int v, double n[3]);
/* mean curvature H (1/a0; a sphere of radius R has 1/R) */
double tt_sim_mean_curvature(const tt_sim *s, int v);
/* principal curvatures c1 >= c2, mean H and Gaussian K (any may be NULL) */
void tt_sim_curvatures(const tt_sim *s, int v, double *c1, double *c2, double *h, double *k);
/* 2H and H_par (curvature along the tangent unit vector d) at v */
void tt_sim_curvature_along(const tt_sim *s, int v, const double d[3], double *h2, double *hpar);

/* terms: exactly the set given is on (others off). Turning a nematic term
** on makes random tangent directors and zero anisotropic parameters;
** turning both nematic terms off discards them. Recomputes the energy. */
int tt_sim_set_terms(tt_sim *s, unsigned terms);
unsigned tt_sim_terms(const tt_sim *s);

/* global coefficients and move sizes (plain data) */
typedef struct tt_sim_globals {
  double eps_ll;     /* Lebwohl-Lasher coupling (finite) */
  double beta;       /* 1 / temperature, > 0 */
  double kv, v0, dp; /* volume modulus >= 0, target volume >= 0, pressure */
  double sigma;      /* shift half width, in (0, 1] a0 */
  double sigma_phi;  /* rotation half width, in (0, pi] rad */
} tt_sim_globals;
void tt_sim_get_globals(const tt_sim *s, tt_sim_globals *g);
/* TT_EINVAL for a value out of its domain; recomputes the energy */
int tt_sim_set_globals(tt_sim *s, const tt_sim_globals *g);
/* move weights (attempts per sweep: shift and rotate per N, flip per edge,
** each in [0, 100]); setting them leaves the energy caches alone */
void tt_sim_get_weights(const tt_sim *s, double w[TT_NMOVE]);
int tt_sim_set_weights(tt_sim *s, const double w[TT_NMOVE]);
/* 1: serial sweeps (the default); 2: each sweep in two halves at once */
int tt_sim_set_threads(tt_sim *s, int threads);
int tt_sim_threads(const tt_sim *s);

/* Per-vertex parameters. tt_sim_param: the value of parameter p
** (TT_PARAM_*) at v, NaN for an anisotropic one without TT_TERM_ANISO;
** tt_sim_has_param: whether p exists now. */
double tt_sim_param(const tt_sim *s, int p, int v);
int tt_sim_has_param(const tt_sim *s, int p);

/* What tt_sim_set_vertices sets: the bits of has name the values given. */
#define TT_SET_PARAM(p) (1u << (p))              /* value[p] */
#define TT_SET_LABEL (1u << TT_NPARAM)           /* label */
#define TT_SET_C_PERP_ON (1u << (TT_NPARAM + 1)) /* c_perp_on (activity) */
typedef struct tt_vertex_values {
  unsigned has;
  double value[TT_NPARAM]; /* kappa, kpar, kperp >= 0; cpar, c_perp finite */
  int label;
  double c_perp_on; /* the activity's c_perp of an active vertex */
} tt_vertex_values;
/*
** Set the values of p on every vertex v with in[v] nonzero (in: nv
** bytes), then recompute the energy. a is the sim's activity (NULL when
** it has none). The kernel's rules: an anisotropic parameter needs
** TT_TERM_ANISO (TT_EINVAL), c_perp_on needs an activity (TT_EINVAL), and
** the c_perp of an activity-zone vertex belongs to the activity: setting
** it on a zone vertex is TT_EOWNED (set c_perp_on instead, which active
** vertices take at once). Changes nothing on error.
*/
int tt_sim_set_vertices(tt_sim *s, tt_activity *a, const unsigned char *in,
                        const tt_vertex_values *p);

/* Pin (pinned nonzero) or free vertex v: a pinned vertex keeps its
** position, its connectivity and its frozen direction (its director now) */
int tt_sim_pin(tt_sim *s, int v, int pinned);
/* The tangent projection of d at v, normalized, into out; TT_EINVAL if d
** lies (nearly) along the vertex normal */
int tt_sim_tangent(const tt_sim *s, int v, const double d[3], double out[3]);
/* a uniform random tangent direction at v from the sim's generator */
void tt_sim_random_tangent(tt_sim *s, int v, double out[3]);
/* Set the director of v to the tangent projection of d (for a pinned
** vertex its frozen direction too); TT_EINVAL without directors or with
** d along the normal. Call tt_sim_refresh after setting directors. */
int tt_sim_set_director(tt_sim *s, int v, const double d[3]);
/* recompute every cache and running total from scratch */
void tt_sim_refresh(tt_sim *s);

/* The head patterns of docs/model.md section 6 on the apex and every
** vertex within rings links of it (the head). */
enum { TT_HEAD_ASTER, TT_HEAD_RING, TT_HEAD_NONE };
/*
** TT_HEAD_ASTER: each ring director along the link to the apex, projected
** on its tangent plane; TT_HEAD_RING: along the link to its neighbour on
** the same ring most along N x r (azimuthal); the apex (a singularity)
** gets the tangent projection of x (or y). Then the energy is recomputed
** and, with pin, the head pinned. TT_HEAD_NONE changes nothing. The head
** into verts (room for nv, breadth-first order, apex first), its size
** into *n. TT_EINVAL for a bad apex, rings < 0 or a pattern without
** directors; TT_EGEOM when a director would lie along its normal (*bad
** gets the vertex, the sim is unchanged); TT_ENOMEM.
*/
int tt_sim_head(tt_sim *s, int apex, int rings, int pattern, int pin, int *verts, int *n, int *bad);

/* the Monte Carlo sweeps: n of them, stopping early when *cancel (may be
** NULL) becomes nonzero between sweeps; the number done */
long tt_sweeps(tt_sim *s, long n, const volatile int *cancel);
long long tt_sim_sweeps(const tt_sim *s);
/* move counters since the last reset */
void tt_sim_counters(const tt_sim *s, long long attempts[TT_NMOVE], long long accepted[TT_NMOVE]);
void tt_sim_reset_counters(tt_sim *s);

/* energy: running totals, total, and everything recomputed from scratch */
void tt_sim_energies(const tt_sim *s, double e[TT_NENERGY]);
double tt_sim_energy(const tt_sim *s);
int tt_energy_full(const tt_sim *s, double e[TT_NENERGY]);
/* enclosed volume: the running total when a volume term keeps it, else
** computed */
double tt_sim_volume(const tt_sim *s);
/* area and enclosed volume summed from the current geometry */
double tt_sim_area_now(const tt_sim *s);
double tt_sim_volume_now(const tt_sim *s);

/* a switchable term, by name (the names the Lua API uses) */
typedef struct tt_term {
  const char *name;
  unsigned bit;
  int nematic; /* needs directors */
  const char *what;
} tt_term;
const tt_term *tt_energy_terms(int *n);

/* ====================================================================== */
/* activity (docs/model.md section 5)                                      */

/* L(x) = 1 / (1 + e^x), exact 0 and 1 in the limits */
double tt_activity_logistic(double x);
/* Activity on zone (n distinct vertices), every vertex inactive, c_perp
** when active 1, n0plus 0, mu 10 / n, f_switch 0.1, local; sets c_perp = 0
** on the zone. TT_EINVAL for an empty or bad zone or without TT_TERM_ANISO. */
int tt_activity_new(tt_sim *s, const int *zone, int n, tt_activity **out);
void tt_activity_free(tt_activity *a);
/* the old activity's zone vertices outside next's zone become inactive
** (c_perp 0): call before replacing old by next */
void tt_activity_handover(tt_activity *old, tt_sim *s, const tt_activity *next);

typedef struct tt_activity_params {
  double n0plus;   /* target N0+, in [0, N] (A0 = 2 N0+ - N) */
  double mu;       /* steepness of the global factor, >= 0 */
  double f_switch; /* fraction of the zone tried per sweep, in [0, 1] */
  int local;       /* 1: include n+/n, n-/n; 0: mean field */
} tt_activity_params;
void tt_activity_get_params(const tt_activity *a, tt_activity_params *p);
int tt_activity_set_params(tt_activity *a, const tt_activity_params *p);

int tt_activity_size(const tt_activity *a);  /* N */
int tt_activity_nplus(const tt_activity *a); /* N+ */
int tt_activity_member(const tt_activity *a, int v);
int tt_activity_active(const tt_activity *a, int v);
const unsigned char *tt_activity_states(const tt_activity *a); /* nv: 1 active */
/* the c_perp of v when active; setting it updates an active vertex's
** c_perp and energy at once */
double tt_activity_c_perp(const tt_activity *a, int v);
int tt_activity_set_c_perp(tt_activity *a, tt_sim *s, int v, double c);
void tt_activity_counters(const tt_activity *a, long long *tries, long long *on, long long *off);
void tt_activity_reset_counters(tt_activity *a);

/* set one zone vertex active (1) or inactive (0) */
int tt_activity_set(tt_activity *a, tt_sim *s, int v, int active);
/* make k vertices of pool (npool zone vertices) active, a uniform
** k-subset drawn with the sim's generator (partial Fisher-Yates: pool is
** shuffled in place, the chosen ones first); the others keep their state */
int tt_activity_activate(tt_activity *a, tt_sim *s, int *pool, int npool, int k);
/* replace the zone: leavers become inactive, joiners start inactive */
int tt_activity_set_zone(tt_activity *a, tt_sim *s, const int *zone, int n);
/* switching probabilities of zone vertex v now */
double tt_activity_p_on(const tt_activity *a, const tt_sim *s, int v);
double tt_activity_p_off(const tt_activity *a, const tt_sim *s, int v);
/* one round of switching (after each sweep) */
void tt_activity_step(tt_activity *a, tt_sim *s);

/* ====================================================================== */
/* analysis: charges, defects, tubes (docs/model.md section 7)             */

/* per-face charge of the director field in half-units into q (nf), their
** sum into *total (may be NULL); TT_EGEOM for a degenerate corner */
int tt_face_charges(const tt_sim *s, signed char *q, int *total);

typedef struct tt_defect {
  int charge2; /* sum of the faces' charges, in half-units */
  int nfaces;  /* charged faces in the cluster */
  double x[3]; /* mean of the faces' centroids */
} tt_defect;
#define TT_DEFECT_LINK 2.5 /* default linking distance, a0 */
int tt_defects(const tt_sim *s, const signed char *q, double link, tt_defect *out, int max, int *n);

typedef struct tt_tube_opts {
  double c_ref;      /* reference curvature, 1 / a0: the curvature of the
                         tubes looked for (e.g. 1 / preferred radius, or
                         c_perp); must be > 0 (default 1) */
  double seed;       /* a seed has smoothed c1 > seed c_ref ... (0.6) */
  double aniso;      /* ... and |smoothed c2| < aniso smoothed c1 (0.5) */
  double grow;       /* a tube grows over smoothed c1 > grow c_ref (0.4) */
  int smooth;        /* one-ring smoothing passes of the shape operator
                         (1) */
  int min_nv;        /* least vertices of a tube (20) */
  double min_aspect; /* least length / radius of a tube (1) */
  double reach;      /* defects within reach x radius of the tip (or of
                         the base ring's centre) count as the tip's (the
                         base's) charge (2) */
  double branch;     /* least height of a side branch above its junction,
                         in units of 1 / c_ref (2) */
} tt_tube_opts;
void tt_tube_defaults(tt_tube_opts *o);

typedef struct tt_tube {
  int nv;           /* vertices */
  int nbase;        /* vertices of its base ring */
  double length;    /* largest geodesic distance from the base ring */
  double radius;    /* circumference / 2 pi along the cylinder */
  double radius_c1; /* 1 / mean smoothed c1 along the cylinder */
  double tip[3];    /* position of the vertex farthest from the base */
  double base[3];   /* centroid of the base ring */
  int tip_vertex;   /* its index */
  int tip_charge2;  /* charge near the tip, half-units */
  int base_charge2; /* charge near the base, half-units */
  int parent;       /* the tube this one branches off (its index in the
                         output), or -1: it stands on the body (or its
                         parent was dropped) */
} tt_tube;
int tt_tubes(const tt_sim *s, const tt_tube_opts *o, const tt_defect *d, int nd, tt_tube *out,
             int max, int *n, int *vtube);

/* ====================================================================== */
/* observables (docs/model.md section 7)                                   */

int tt_obs_axis(const tt_sim *s, const unsigned char *in, double origin[3], double axis[3]);

typedef struct tt_obs_frame {
  double centre[3]; /* where polar angles are measured from */
  double axis[3];   /* unit: polar angle 0 */
  double ref[3];    /* unit, normal to axis: azimuth 0 */
  double ref2[3];   /* axis x ref: azimuth pi / 2 */
} tt_obs_frame;
int tt_obs_frame_set(tt_obs_frame *f, const double centre[3], const double axis[3]);
void tt_obs_angles(const tt_obs_frame *f, const double x[3], double *polar, double *azimuth);

typedef struct tt_obs_tube {
  double polar;       /* of the base centroid, rad */
  double azimuth;     /* of the base centroid, rad */
  int region_charge2; /* charge of the tube's region, half-units */
  int region_faces;   /* faces in the region */
  double dir_angle;   /* median angle between director and local axis,
                          rad in [0, pi/2]; NaN without directors or
                          without a vertex in the band */
  int nband;          /* vertices the median is taken over */
} tt_obs_tube;
int tt_obs_tubes(const tt_sim *s, const signed char *q, const tt_tube *t, int n, const int *vtube,
                 const tt_obs_frame *f, double reach, tt_obs_tube *out);
int tt_obs_charge_near(const tt_mesh *m, const signed char *q, const double x[3], double radius,
                       int *charge2, int *nfaces);
int tt_obs_clusters(const tt_mesh *m, const unsigned char *on, int *size, int max, int *n,
                    int *vcl);

/* ====================================================================== */
/* shape modes                                                             */

#define TT_SHAPE_LMAX 64 /* largest lmax accepted */
typedef struct tt_shape_info {
  double centre[3]; /* centroid of the enclosed solid (a0) */
  double radius;    /* R = (3 V / 4 pi)^(1/3), V the enclosed volume */
  double volume;    /* V (a0^3) */
  double solid;     /* sum of the faces' signed solid angles seen from
                        the centre (4 pi when the surface winds once
                        around it) */
  int nback;        /* faces seen from inside (negative solid angle) */
} tt_shape_info;
int tt_shape_modes(const tt_mesh *m, int lmax, double *a, tt_shape_info *info);
void tt_shape_power(const double *a, int lmax, double *p);

/* ====================================================================== */
/* frames, checkpoints, pictures                                           */

/* VTU frames and the PVD collection; files are written atomically and
** errors carry a message naming the file */
int tt_vtu_compressed(void);
int tt_vtu_write(const tt_sim *s, const unsigned char *active, const signed char *face_charge2,
                 const char *path, int ascii, char *msg, size_t msglen);
int tt_vtu_write_pvd(const char *path, const char *const *files, const double *times, int n,
                     char *msg, size_t msglen);

/* a frame read back: positions, triangles and every data array */
#define TT_VTU_NAME_MAX 64
typedef struct tt_vtu_array {
  char name[TT_VTU_NAME_MAX];
  int ncomp; /* components per tuple */
  int cell;  /* 0: point data (nv tuples), 1: cell data (nf tuples) */
  double *v; /* ncomp * (nv or nf) values */
} tt_vtu_array;
typedef struct tt_vtu {
  int nv, nf;
  double *x;  /* 3 nv positions */
  int *faces; /* 3 nf vertex indices */
  int narray;
  tt_vtu_array *array; /* point data first, then cell data, file order */
} tt_vtu;
int tt_vtu_read(const char *path, tt_vtu **out, char *msg, size_t msglen);
void tt_vtu_free(tt_vtu *f);
const tt_vtu_array *tt_vtu_find(const tt_vtu *f, const char *name, int cell);

/* checkpoints: the whole state of s and a (may be NULL) with the host's
** bytes extra; load makes a new sim (and activity, NULL if none saved) and
** a malloc'ed copy of extra (the caller frees all three) */
int tt_checkpoint_save(const tt_sim *s, const tt_activity *a, const void *extra, size_t nextra,
                       const char *path, char *msg, size_t msglen);
int tt_checkpoint_load(const char *path, tt_sim **s, tt_activity **a, void **extra, size_t *nextra,
                       char *msg, size_t msglen);

/* PNG pictures of a surface given as plain arrays (cairo) */
enum { TT_VIEW_FRONT, TT_VIEW_SIDE, TT_VIEW_TOP, TT_VIEW_ISO, TT_NVIEW };
typedef struct tt_render_opts {
  int width, height; /* pixels (default 800 x 800; each in [16, 8192]) */
  int view;          /* TT_VIEW_* (default TT_VIEW_ISO) */
  double fill;       /* fraction of the frame the object spans along its
                          tighter direction (default 0.8; in [0.1, 1]) */
  double vmin, vmax; /* scalar range; an end that is NaN (the default)
                          is the data's; one end given beyond the data's
                          other keeps the data's spread */
  const char *label; /* colour bar title (may be NULL) */
  int edges;         /* nonzero: draw the triangle edges thinly */
} tt_render_opts;
void tt_render_defaults(tt_render_opts *o);
int tt_render_view(const char *name);
int tt_render_available(void);
int tt_render_png(int nv, const double *x, int nf, const int *faces, const double *scalar,
                  const unsigned char *active, const tt_render_opts *o, const char *path, char *msg,
                  size_t msglen);

#endif
