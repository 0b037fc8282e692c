/*
** tentacle/tentacle.h: the public C API of the tentacle kernel, the only
** kernel header a host (the Lua bindings, a C program) includes. A fluid
** triangulated membrane with a nematic director field and active
** switching (docs/model.md), driven by Monte Carlo sweeps.
**
** Handles. tt_sim (the simulation: mesh, parameters, directors, energy
** caches, generator, move settings), tt_activity (the switching on a zone
** of vertices) and tt_mesh (a surface) are opaque: a host reaches them
** only through the functions below. A mesh and an activity are owned by
** the sim they are given to. The structs declared here are plain data
** (options and results) that the caller owns.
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

/* the version of this header (the CMake project's version is read from
** here); tt_version gives the library's as "MAJOR.MINOR.PATCH" */
#define TT_VERSION_MAJOR 0
#define TT_VERSION_MINOR 1
#define TT_VERSION_PATCH 0
const char *tt_version(void);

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

/* Why the last call on s that failed refused, naming the value and its
** domain ("sigma must be in (0, 1], got 2", "c_perp of vertex 17 belongs
** to the activity"); "" before any failure. Every function taking a
** non-const tt_sim writes it when it fails; a successful call leaves it. */
const char *tt_sim_errmsg(const tt_sim *s);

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

/* Geodesic icosphere of frequency nu in [1, TT_ICO_NU_MAX] (the bound
** keeps every count within int): every icosahedron face cut into nu^2
** triangles, the vertices projected to the sphere, N = 10 nu^2 + 2.
** Scaled so the shortest edge has length 1.02 (all edges in [1, sqrt 3));
** subdivision level L is frequency 2^L. Its radius into *radius (may be
** NULL). Tags are TT_TAG_NONE; vertices 0..11 are the icosahedron's
** corners (degree 5). TT_EINVAL for nu out of range. */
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
/*
** The hydra body plan: a cylinder of radius R and length L along +z, a
** hemispherical cap on top, a nearly flat disc at the bottom, built as a
** surface of revolution from rings of vertices. R is chosen from o->n and
** o->length_ratio so the vertex count is near n (within a ring's worth,
** a few percent). Vertices are tagged TT_TAG_APEX (the top vertex),
** TT_TAG_CAP, TT_TAG_CYLINDER or TT_TAG_FOOT (disc and rim).
** Geometry: the foot disc lies flat in z = 0 with a single pole vertex
** (index 0) at the origin, the rim is a quarter circle of radius
** o->corner, the cylinder spans z in [z_foot, z_cap] = [corner,
** corner + L], the cap is the hemisphere of radius R about (0, 0, z_cap)
** and the apex is the last vertex, at z_cap + R. Rings run from the foot
** to the apex in vertex order. TT_EINVAL unless n in [TT_HYDRA_N_MIN,
** TT_HYDRA_N_MAX] and length_ratio in [TT_HYDRA_RATIO_MIN,
** TT_HYDRA_RATIO_MAX]. On any error *out is NULL, the outputs in o are
** untouched and no memory is held.
*/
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
** it: kappa = 10 on every vertex, no other term, beta = 1, sigma = 0.1,
** sigma_phi = 0.5, weights 1, a gsl_rng_taus2 seeded with seed. The
** mesh must pass every check of tt_sim_check (else TT_ETOPO or
** TT_EGEOM). */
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
int tt_sim_held(const tt_sim *s, int v); /* director held (tt_sim_hold) */
/* unit vertex normal into n, the vertex area as the result */
double tt_sim_normal(const tt_sim *s, int v, double n[3]);
/* mean curvature H (1/a0; a sphere of radius R has 1/R) */
double tt_sim_mean_curvature(const tt_sim *s, int v);
/* principal curvatures c1 >= c2, mean H and Gaussian K (any may be NULL) */
void tt_sim_curvatures(const tt_sim *s, int v, double *c1, double *c2, double *h, double *k);
/* 2H and H_par (curvature along the tangent unit vector d) at v */
void tt_sim_curvature_along(const tt_sim *s, int v, const double d[3], double *h2, double *hpar);

/* Switch the terms on (the set given; others off). Turning a nematic term
** on allocates directors (random tangent unit vectors from the sim's
** generator) and the anisotropic parameter arrays (zero); turning all
** nematic terms off frees them. Turning the volume term on with v0 unset
** (0) sets v0 to the enclosed volume. Recomputes every energy. TT_EINVAL
** for unknown bits, or for dropping TT_TERM_ANISO while the sim has an
** activity. */
int tt_sim_set_terms(tt_sim *s, unsigned terms);
unsigned tt_sim_terms(const tt_sim *s);

/* global coefficients and move sizes (plain data) */
#define TT_SIGMA_MAX 1.0 /* the largest shift half width, a0 */
typedef struct tt_sim_globals {
  double eps_ll;     /* Lebwohl-Lasher coupling (finite) */
  double beta;       /* 1 / temperature, in (0, inf) */
  double kv, v0, dp; /* volume modulus >= 0, target volume > 0 (0: unset,
                        only while the volume term is off), pressure */
  double sigma;      /* shift half width, in (0, TT_SIGMA_MAX] a0 */
  double sigma_phi;  /* rotation half width, in (0, pi] rad */
} tt_sim_globals;
void tt_sim_get_globals(const tt_sim *s, tt_sim_globals *g);
/* TT_EINVAL for a value out of its domain; recomputes the energy */
int tt_sim_set_globals(tt_sim *s, const tt_sim_globals *g);
/* move weights (attempts per sweep: shift and rotate per N, flip per edge,
** each in [0, TT_WEIGHT_MAX]); setting them leaves the energy caches alone */
#define TT_WEIGHT_MAX 100
void tt_sim_get_weights(const tt_sim *s, double w[TT_NMOVE]);
int tt_sim_set_weights(tt_sim *s, const double w[TT_NMOVE]);
/* 1: serial sweeps (the default); 2: each sweep split in two halves that
** run at once on two threads (docs/model.md section 8: a different,
** equally exact trajectory; sweeps with a volume or pressure term stay
** serial). TT_EINVAL for other counts, TT_ENOMEM if the thread or its
** cell list cannot be made. */
int tt_sim_set_threads(tt_sim *s, int threads);
int tt_sim_threads(const tt_sim *s);
/* Seed the generator afresh, as tt_sim_new seeds a new sim: the state
** stays, the random numbers from here on are those of seed (a run
** branched from another's checkpoint with a seed of its own). The split
** sweeps' second generator is drawn from this one each sweep, so it
** follows. */
void tt_sim_reseed(tt_sim *s, unsigned long seed);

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
** bytes), then recompute the energy. The kernel's rules: an anisotropic
** parameter needs TT_TERM_ANISO (TT_EINVAL), c_perp_on needs an activity
** (TT_EINVAL), and the c_perp of an activity-zone vertex belongs to the
** activity: setting it on a zone vertex is TT_EOWNED (set c_perp_on
** instead, which active vertices take at once). Changes nothing on error.
*/
int tt_sim_set_vertices(tt_sim *s, const unsigned char *in, const tt_vertex_values *p);

/* Mark vertex v pinned or free. A pinned vertex keeps its position, its
** connectivity (no flip touches it) and, with directors, its frozen
** direction (its current director at the time of pinning). */
int tt_sim_pin(tt_sim *s, int v, int pinned);
/* Hold the director of v along the direction p (p NULL: release it). A
** held director is the unit tangent projection of p after every move that
** changes v's normal and takes no rotation; v still shifts and its edges
** flip (a director constraint, not a pin). Holding snaps the director to
** the projection at once and updates the energy caches and totals
** locally; releasing leaves the director where it is. TT_EINVAL without
** directors, for a bad v or for p (nearly) along v's normal. */
int tt_sim_hold(tt_sim *s, int v, const double p[3]);
/* The tangent projection of d at v, normalized, into out; TT_EINVAL if d
** lies (nearly) along the vertex normal */
int tt_sim_tangent(const tt_sim *s, int v, const double d[3], double out[3]);
/* a uniform random tangent direction at v from the sim's generator */
void tt_sim_random_tangent(tt_sim *s, int v, double out[3]);
/* Set the director of v to the tangent projection of d (renormalized);
** for a pinned or held vertex d also becomes its frozen direction. TT_EINVAL if
** there are no directors or d is along the normal. Call tt_sim_refresh
** after setting directors. */
int tt_sim_set_director(tt_sim *s, int v, const double d[3]);
/* After changing per-vertex parameters or global coefficients directly,
** recompute caches and totals (full recomputation). */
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

/* what tt_sim_run leaves out of a step */
#define TT_RUN_NO_SWITCH 1u /* the activity's switching round */
/*
** Run n steps of the model, stopping early when *cancel (may be NULL)
** becomes nonzero between steps; the number done. A step is one Monte
** Carlo sweep and then, when the sim has an activity
** (tt_sim_set_activity) and flags hold no TT_RUN_NO_SWITCH, one round of
** its switching (tt_activity_step).
*/
long tt_sim_run(tt_sim *s, long n, unsigned flags, const volatile int *cancel);
/* the sweeps done since the sim was made (kept across checkpoints) */
long long tt_sim_sweep_count(const tt_sim *s);
/* move counters since the last reset */
void tt_sim_counters(const tt_sim *s, long long attempts[TT_NMOVE], long long accepted[TT_NMOVE]);
void tt_sim_reset_counters(tt_sim *s);

/* energy: running totals, total, and everything recomputed from scratch */
void tt_sim_energies(const tt_sim *s, double e[TT_NENERGY]);
/* total energy from the running totals */
double tt_sim_energy(const tt_sim *s);
/* total of every component from scratch (fresh geometry, no caches);
** TT_ENOMEM if scratch space cannot be had */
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
/* the table of switchable terms; *n gets its length */
const tt_term *tt_energy_terms(int *n);

/* ====================================================================== */
/* activity (docs/model.md section 5)                                      */

/* L(x) = 1 / (1 + e^x) for any x, without overflow: exactly 1 and 0 in the
** limits, never NaN for finite or infinite x (NaN in gives NaN out) */
double tt_activity_logistic(double x);
typedef struct tt_activity_params {
  double n0plus;   /* target N0+, in [0, N] (A0 = 2 N0+ - N) */
  double mu;       /* steepness of the global factor, >= 0 */
  double f_switch; /* fraction of the zone tried per sweep, in [0, 1] */
  int local;       /* 1: include n+/n, n-/n; 0: mean field */
} tt_activity_params;
/* Make an activity for s on zone (n distinct vertex indices): every
** vertex inactive, c_perp = 1, the parameters p (NULL: n0plus = 0, mu =
** 10 / n, f_switch = 0.1, local = 1). s is not changed: give the
** activity to it with tt_sim_set_activity. TT_EINVAL for an empty zone,
** bad index, duplicate, a parameter out of its domain, or a sim without
** TT_TERM_ANISO. */
int tt_activity_new(tt_sim *s, const int *zone, int n, const tt_activity_params *p,
                    tt_activity **out);
/* free an activity that was not given to a sim */
void tt_activity_free(tt_activity *a);
/*
** Give a to s, which owns it from then on (also on failure) and frees it
** with itself; tt_sim_run runs its switching round after each sweep. The
** zone of a gets c_perp 0; an activity s had before is replaced: its
** zone's vertices outside a's zone become inactive (c_perp 0) and it is
** freed. a NULL removes the activity (its zone's vertices get c_perp 0).
** TT_EINVAL if a was made for a mesh of another size or s has no
** TT_TERM_ANISO (s is then unchanged).
*/
int tt_sim_set_activity(tt_sim *s, tt_activity *a);

/* The functions below act on the activity of s. Without one the queries
** give 0 (tt_activity_states NULL) and the setters TT_EINVAL. */
void tt_activity_get_params(const tt_sim *s, tt_activity_params *p);
int tt_activity_set_params(tt_sim *s, const tt_activity_params *p);

int tt_activity_size(const tt_sim *s);  /* N */
int tt_activity_nplus(const tt_sim *s); /* N+ */
int tt_activity_member(const tt_sim *s, int v);
int tt_activity_active(const tt_sim *s, int v);
const unsigned char *tt_activity_states(const tt_sim *s); /* nv: 1 active */
/* the c_perp of v when active; setting it updates an active vertex's
** c_perp and energy at once */
double tt_activity_c_perp(const tt_sim *s, int v);
int tt_activity_set_c_perp(tt_sim *s, int v, double c);
void tt_activity_counters(const tt_sim *s, long long *tries, long long *on, long long *off);
void tt_activity_reset_counters(tt_sim *s);

/* set one zone vertex active (1) or inactive (0); updates c_perp, energy */
int tt_activity_set(tt_sim *s, int v, int active);
/* make k vertices of pool (npool zone vertices) active, a uniform
** k-subset drawn with the sim's generator (partial Fisher-Yates: pool is
** shuffled in place, the chosen ones first); the others keep their state */
int tt_activity_activate(tt_sim *s, int *pool, int npool, int k);
/* replace the zone (re-applying a geometric rule): vertices that leave
** become inactive (c_perp 0), vertices that join start inactive */
int tt_activity_set_zone(tt_sim *s, const int *zone, int n);
/* switching probabilities of zone vertex v in the current state */
double tt_activity_p_on(const tt_sim *s, int v);
double tt_activity_p_off(const tt_sim *s, int v);
/* one round of switching (tt_sim_run does one after each sweep) */
void tt_activity_step(tt_sim *s);

/* ====================================================================== */
/* analysis: charges, defects, tubes (docs/model.md section 7)             */

/*
** Per-face charge of the nematic director field, from a discrete
** connection whose holonomy around each face is that face's share of the
** Gaussian curvature (Crane, Desbrun & Schroeder 2010; Knoeppel et al.
** 2013). Each vertex v has a chart: its corner angles theta (between
** consecutive ring edges) rescaled by 2 pi / Theta_v, Theta_v their sum,
** so that the ring edges sit at chart angles phi_vk from 0 (ring edge 0)
** around to 2 pi. A director's chart angle u_v maps its angle about N_v
** (from the tangent projection of ring edge 0) sector by sector onto the
** chart, the projected ring edges onto their phi, symmetrized so n and
** -n give the same line (the projected angle itself where the projected
** ring folds over). Along edge i -> j the transport rho_ij = phi_ji + pi
** - phi_ij takes chart angle a at i to a + rho_ij at j; its holonomy
** around a face is, modulo 2 pi, Omega_f = sum over the face's corners
** of theta (2 pi - Theta_v) / Theta_v: the angle defects of the vertices
** shared among their faces in proportion to the corner angles, summing
** to 2 pi chi = 4 pi over the surface. Angles run counter-clockwise
** about the outward normals, so an aster is positive.
**
** The charge of face f is (sum over its edges of the nematic difference
** u_j - u_i - rho_ij wrapped into [-pi/2, pi/2), plus Omega_f, not
** wrapped) / 2 pi. The wraps are counted as integers: each edge is
** taken once, i -> j along its even half-edge, with k_e half-turns, and
** negated against it; then
**   q[f] = sum over f's half-edges of +-k_e + 2 (w_f + r_f - 2),
** w_f the number of f's corners where a chart wraps (the corner after a
** vertex's last ring edge), r_f the number of f's half-edges against
** their edge. The edge terms cancel in pairs, every vertex wraps once
** and every edge is reversed once, so the total is 2 (V + E - 2 F) = +4
** (charge 2) exactly, on every closed triangulation of genus 0 and for
** every field; |q[f]| <= 1 wherever |Omega_f| < pi / 2 (the three
** wrapped differences stay within 3 pi / 2), as on every mesh and frame
** in the tests but the regular tetrahedron (Omega_f = pi: a face can
** carry +2 there, the total staying +4).
**
** q: nf entries (caller's), 2 x each face's charge; *total (may be
** NULL) gets their sum. Returns TT_EINVAL without directors, TT_EGEOM
** for a degenerate corner or an edge along its vertex normal (q is then
** unspecified), TT_ENOMEM. Uses the sim's cached normals: they are
** current between moves.
*/
int tt_face_charges(const tt_sim *s, signed char *q, int *total);

typedef struct tt_defect {
  int charge2; /* sum of the faces' charges, in half-units */
  int nfaces;  /* charged faces in the cluster */
  double x[3]; /* mean of the faces' centroids */
} tt_defect;
#define TT_DEFECT_LINK 2.5 /* default linking distance, a0 */
/*
** Cluster the charged faces (q from tt_face_charges): two faces with
** nonzero charge whose centroids are at most link apart are in the same
** defect (union-find). Every cluster is reported, neutral ones (a
** +1/2, -1/2 pair) included; clusters come in the order of their
** lowest-numbered face. *n gets the number of clusters; the first
** min(*n, max) are written to out (out may be NULL when max is 0).
** TT_EINVAL unless link > 0 and max >= 0, TT_ENOMEM.
*/
int tt_defects(const tt_sim *s, const signed char *q, double link, tt_defect *out, int max, int *n);
/* the same clustering on plain arrays (a frame read back): nv vertices
** x, nf faces (3 nf indices) with charges q in half-units */
int tt_defects_faces(int nv, const double *x, int nf, const int *faces, const signed char *q,
                     double link, tt_defect *out, int max, int *n);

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
/* TT_OK if every option of o is in its domain (as tt_tubes says), else
** TT_EINVAL with msg (may be NULL) naming it, e.g. "seed must be >= grow
** (0.4), got 0.3" */
int tt_tube_opts_check(const tt_tube_opts *o, char *msg, size_t msglen);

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
/*
** Find the tubes (docs/model.md section 7): elongated protrusions, each with a
** tip, whatever the size of the body they stand on (or none at all).
**
** Candidates. Per vertex the shape operator is smoothed o->smooth times
** over the closed one-ring (each neighbour's operator rotated by the
** minimal rotation taking its normal onto the vertex's, so cylinders and
** spheres are left exact), and its principal curvatures c1 >= c2 are
** taken in the vertex's tangent plane. Seeds have c1 > seed c_ref and
** |c2| < aniso c1; a component is a connected set (over edges) of
** vertices with c1 > grow c_ref holding a seed (hysteresis: cylinders
** seed, the umbilic tip and the neck join through the lower threshold).
** The rest of the surface falls into connected sets; the largest stays
** rest, and any other set enclosed by a single component with at most a
** quarter of its vertices is a hole and joins it.
**
** Branches. Geodesic distance from the base of each component (its
** vertices next to the rest; the component's flattest vertex when it
** touches none, as when the whole surface is tubular): Dijkstra over
** one- and two-ring neighbours within the component, weighted by chord
** length (12 directions on a regular lattice: at most 3.5% long, where
** edges alone give up to 15%). Vertices are then taken from the farthest
** down, each joining the branch of its already-taken neighbours; a
** vertex with none starts a branch (a tip). Where two branches meet, the
** one whose tip is lower ends there when its tip stands at least
** o->branch / c_ref above the junction (a side tube, branching off the
** other), else it is a bump and joins the other. Each branch that ends,
** and the one that reaches the base, is a tube. A merged network of
** tubes thus splits into its arms, however little of the surface is
** left as body.
**
** Measures, per tube. Its base ring is its vertices next to the rest or
** to the tube it branches off (the flattest vertex for a base-less main
** branch); distance is measured again within the tube from there (same
** Dijkstra). length is the largest distance, the tip the vertex that has
** it. Two radii, over the band of distances from max(0.3 length, 1.5
** radius_c1) (clear of the neck) to length - 1.7 radius_c1 (clear of the
** tip's cap, a quarter circle of 1.57 radii):
**   radius     circumference / 2 pi: the band is cut in bins of about
**              1 a0, each bin's area is the exact area of the piecewise
**              linear distance field between its levels, and the median
**              bin's area over its width is the circumference. It is the
**              mean radius of the cross-section; a flattened (elliptic)
**              tube has it above radius_c1.
**   radius_c1  1 / the mean smoothed c1 over the band (iterated with the
**              band three times): the radius of curvature across the
**              tube, what c_perp acts on. On a coarse cylinder (a few
**              vertices around) the discrete shape operator runs a little
**              high: built tubes of radius 1, 1.25, 1.5 with 9 vertices
**              around give radius_c1 13%, 6%, 5% above the radius.
** When the band is shorter than 1 a0 both are 1 / the mean c1 over the
** whole tube. Tubes with fewer than min_nv vertices, no base, or length
** < min_aspect radius are dropped. Charges: the sums of d[].charge2 (nd
** defects; d may be NULL when nd is 0) within reach x radius of the
** tip, and of the base centroid (a short tube may count a defect at
** both).
**
** Tubes come longest first. *n gets their number; the first min(*n, max)
** go to out. vtube (nv, may be NULL) gets each vertex's tube index in
** that order, or -1. TT_EINVAL for bad options (c_ref, grow or aniso not
** positive, seed below grow, smooth outside [0, 100], negative reach,
** min_aspect or branch) or arguments, TT_ENOMEM.
*/
int tt_tubes(const tt_sim *s, const tt_tube_opts *o, const tt_defect *d, int nd, tt_tube *out,
             int max, int *n, int *vtube);

/* ====================================================================== */
/* observables (docs/model.md section 7)                                   */

/*
** The body axis from a stiff part of the body: the vertices with in[v]
** nonzero (e.g. the foot of the body plan). *origin gets their centroid;
** *axis the unit vector along minus the sum of the area vectors (area x
** outward normal) of the faces whose three vertices are all in the set:
** for the flat foot disc of the body plan that is +z, from the foot into
** the body, and it turns with the foot when the body rotates. TT_EINVAL
** when the set holds no face or its area vectors cancel (a closed or
** symmetric set has no direction).
*/
int tt_obs_axis(const tt_sim *s, const unsigned char *in, double origin[3], double axis[3]);

typedef struct tt_obs_frame {
  double centre[3]; /* where polar angles are measured from */
  double axis[3];   /* unit: polar angle 0 */
  double ref[3];    /* unit, normal to axis: azimuth 0 */
  double ref2[3];   /* axis x ref: azimuth pi / 2 */
} tt_obs_frame;
/*
** Fill f from a centre and an axis (need not be unit): ref is the x axis
** made normal to the axis (the y axis when the axis is within 0.1 rad of
** x). TT_EINVAL for a zero or non-finite axis.
*/
int tt_obs_frame_set(tt_obs_frame *f, const double centre[3], const double axis[3]);
/* polar angle of x - centre from the axis in [0, pi], azimuth about it in
** [0, 2 pi) (0 for a point on the axis) */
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
/*
** The observables of tubes t[0..n-1] found by tt_tubes (with vtube, the
** vertices' tube indices it wrote, in the same order) in the frame f.
** Base angles: tt_obs_angles of t[i].base. The region of tube i is every
** face with a vertex in the tube, plus every face whose centroid lies
** within reach x t[i].radius of t[i].base and that has no vertex in
** another tube; its charge is the sum of q over those faces (a tube with
** a +1 tip and two -1/2 defects at its neck has 0). A face with vertices
** in two tubes, or near the bases of two, counts for the lower-numbered
** one. q (face charges from
** tt_face_charges) may be NULL: charges 0, region_faces still counted.
** Local axis: the distance from the tube's base ring (its vertices with
** a neighbour outside the tube) over one- and two-ring neighbours within
** the tube (as in tt_tubes); at each vertex the area-weighted mean
** gradient of that distance over its faces within the tube, averaged
** once more over the vertex's one-ring within the tube and projected
** onto the tangent plane, is the local axis (it points from the base to
** the tip, along the tube even where it bends). Band: the vertices with
** distance in [max(0.3 L, 1.5 rc), L - 1.7 rc] (L length, rc radius_c1:
** clear of neck and tip cap, as tt_tubes' radius band), or in [0, L -
** rc] when that band is empty. dir_angle: the median over the band of
** acos |n . axis| (n the director). TT_EINVAL for bad arguments (n < 0,
** t or vtube or f NULL with n > 0, reach negative), TT_ENOMEM.
*/
int tt_obs_tubes(const tt_sim *s, const signed char *q, const tt_tube *t, int n, const int *vtube,
                 const tt_obs_frame *f, double reach, tt_obs_tube *out);
/*
** *charge2 = the sum of q over the faces whose centroid is within radius
** of x (half-units); *nfaces (may be NULL) their number. TT_EINVAL for a
** negative radius.
*/
int tt_obs_charge_near(const tt_mesh *m, const signed char *q, const double x[3], double radius,
                       int *charge2, int *nfaces);
/*
** Connected components (over edges) of the vertices with on[v] nonzero.
** *n gets their number; the first min(*n, max) sizes go to size, largest
** first. vcl (nv, may be NULL) gets each vertex's cluster index in that
** order (ties by lowest vertex), -1 off the set. TT_EINVAL for max < 0
** or size NULL with max > 0, TT_ENOMEM.
*/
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
/*
** Spherical-harmonic coefficients of u = r / R - 1, r the distance of a
** vertex from the centre, for l = 0 .. lmax:
**   a_lm = sum_v w_v u_v Y_lm(direction of v from the centre),
** w_v = a third of the signed solid angles of its faces seen from the
** centre (each face's from Van Oosterom & Strackee's formula; they sum
** to 4 pi). This is the lumped quadrature of the integral of u Y_lm over
** the sphere of directions: exact for the constant, accurate for
** harmonics whose wavelength spans several vertices. A face seen from
** inside (a fold at the mesh scale, which thermal meshes have now and
** then: the hinge rule allows 120 degrees between neighbouring normals)
** counts with its negative solid angle, so the directions it covers are
** counted once in all (info->nback counts such faces). The surface must
** wind exactly once around its centre (signed solid angles summing to 4
** pi within 1e-6 relative), else TT_EGEOM (the radius is no function of
** direction), with info filled.
**
** a: (lmax + 1)^2 doubles (caller's); info may be NULL. TT_EINVAL unless
** 0 <= lmax <= TT_SHAPE_LMAX and the volume is positive, TT_EGSL if a
** Legendre evaluation fails, TT_ENOMEM.
*/
int tt_shape_modes(const tt_mesh *m, int lmax, double *a, tt_shape_info *info);
/*
** Angular power per mode: p[l] = (1 / (2l + 1)) sum_m a_lm^2 for l = 0
** .. lmax (the estimate of <|u_lm|^2> from one shape), from the
** coefficients of tt_shape_modes.
*/
void tt_shape_power(const double *a, int lmax, double *p);

/* ====================================================================== */
/* frames, checkpoints, pictures                                           */

/* VTU frames and the PVD collection; files are written atomically and
** errors carry a message naming the file */
/* 1 when binary output is zlib-compressed (the kernel has zlib), else 0 */
int tt_vtu_compressed(void);
/*
** Write the current state of s to path; face_charge2 (nf entries, may
** be NULL: all 0) is each face's charge in half units (written as
** charge / 2, so 0, +-0.5). ascii nonzero writes inline ASCII arrays
** instead of appended binary. Point arrays: activity (UInt8, the states
** of the sim's activity, 0 without one), activity_zone (UInt8: 1 for
** the activity zone's vertices), zone (Int32, the label), pinned
** (UInt8), kappa, cperp (the sim's c_perp, 0 without directors; the
** array name is part of the file format), H, K, c1, c2
** (Float64), director and normal (Float64, 3 components; director 0
** without directors). Cell array: charge (Float64). Returns TT_OK,
** TT_ENOMEM or TT_EIO (msg says which file and why).
*/
int tt_vtu_write(const tt_sim *s, const signed char *face_charge2, const char *path, int ascii,
                 char *msg, size_t msglen);
/*
** Write the ParaView collection at path listing n frames: files[i] (as
** given, normally relative to the .pvd's directory) at timestep times[i]
** (the sweep), in part parts[i] (NULL: all in part 0; ParaView shows
** each part as its own block over time). Atomic like tt_vtu_write.
*/
int tt_vtu_write_pvd(const char *path, const char *const *files, const double *times,
                     const int *parts, int n, char *msg, size_t msglen);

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
/*
** Read a .vtu of triangles as tt_vtu_write writes it (ASCII, raw or
** zlib-compressed appended data, UInt32 or UInt64 headers, this
** machine's byte order). Anything else, and anything malformed or
** truncated, is refused with TT_ECORRUPT and a message (TT_EIO if the
** file cannot be read, TT_ENOMEM); *out is NULL then. Caller frees *out
** with tt_vtu_free.
*/
int tt_vtu_read(const char *path, tt_vtu **out, char *msg, size_t msglen);
void tt_vtu_free(tt_vtu *f);
/* the array called name (cell 0: point data, 1: cell data), or NULL */
const tt_vtu_array *tt_vtu_find(const tt_vtu *f, const char *name, int cell);

/*
** Save s (its activity included) and the host's nextra bytes at extra
** (may be NULL when nextra is 0) to path. TT_OK, TT_EINVAL, TT_ENOMEM or
** TT_EIO, with a message.
*/
int tt_checkpoint_save(const tt_sim *s, const void *extra, size_t nextra, const char *path,
                       char *msg, size_t msglen);
/*
** Load path into a new sim *s (with its activity if the file has one)
** and a malloc'd copy of the host's blob *extra (NULL when empty) of
** *nextra bytes; extra and nextra may be NULL together to ignore the
** blob. The loaded sim continues exactly as the saved one would have:
** same future random numbers, same positions bit for bit. A truncated,
** corrupted or inconsistent file gives TT_ECORRUPT with a message saying
** what was wrong (else TT_EIO, TT_ENOMEM); on any error nothing is held
** and every output is NULL / 0.
*/
int tt_checkpoint_load(const char *path, tt_sim **s, void **extra, size_t *nextra, char *msg,
                       size_t msglen);

/* PNG pictures of a surface given as plain arrays (cairo) */
enum { TT_VIEW_FRONT, TT_VIEW_SIDE, TT_VIEW_TOP, TT_VIEW_ISO, TT_NVIEW };
/* a defect marker: the glyph and colour follow the charge (+1 red disc,
** +1/2 magenta triangle, -1/2 cyan inverted triangle, -1 black square,
** any other charge a grey disc), each with a white rim; drawn over the
** surface when the vertex nearest to it faces the viewer */
typedef struct tt_render_mark {
  double x[3]; /* position */
  int charge2; /* charge in half-units (2 is +1) */
} tt_render_mark;

typedef struct tt_render_opts {
  int width, height; /* pixels (default 800 x 800; each in [16, 8192]) */
  int view;          /* TT_VIEW_* (default TT_VIEW_ISO) */
  double fill;       /* fraction of the frame the object spans along its
                          tighter direction (default 0.8; in [0.1, 1]) */
  double vmin, vmax; /* scalar range; an end that is NaN (the default)
                          is the data's; one end given beyond the data's
                          other keeps the data's spread */
  const char *label; /* colour bar title, units included (may be NULL) */
  int edges;         /* nonzero: draw the triangle edges thinly */
  /* the camera: by default it fits the object (fill); span > 0 fixes the
  ** world length (a0) across the picture's room instead, center (all
  ** three finite) the world point at its middle, so that pictures of one
  ** run line up; zoom (default 1, in [0.05, 100]) magnifies either */
  double span;
  double center[3];
  double zoom;
  const char *caption;         /* text at the top left, lines split at '\n' */
  const tt_render_mark *marks; /* nmarks defect markers (may be NULL) */
  int nmarks;
  const double *dirs; /* 3 nv directors drawn as short lines at the
                                  vertices facing the viewer, at most one per
                                  dir_spacing pixels (may be NULL) */
  double dir_spacing; /* pixels (default 16; >= 2) */
  int legend;         /* nonzero with activity colours: a key of
                                  the two colours */
} tt_render_opts;
void tt_render_defaults(tt_render_opts *o);
/* the view called name ("front", "side", "top", "iso"), or -1 */
int tt_render_view(const char *name);
/* 1 if the kernel was built with cairo (else tt_render_png fails) */
int tt_render_available(void);
/* the camera that would fit nv vertices x in view: the world point at
** the picture's middle (center) and the world length across its room
** (*span) for o's size, view, fill and colour bar; tt_render_png with
** these as o->center and o->span draws the same picture */
int tt_render_fit(int nv, const double *x, const tt_render_opts *o, double center[3], double *span);
/*
** Draw nv vertices x (3 nv) and nf triangles faces (3 nf indices,
** counter-clockwise from outside) to a PNG at path. Colours: by scalar
** (nv values, may be NULL) if given, else by active (nv flags, may be
** NULL), else a uniform grey-blue. Front view looks along +y with z up,
** side along -x with z up, top down -z with y up, iso from azimuth 45
** degrees and elevation 30 degrees. White background. Returns TT_OK,
** TT_EINVAL (bad sizes or indices), TT_ENOMEM or TT_EIO with a message.
*/
int tt_render_png(int nv, const double *x, int nf, const int *faces, const double *scalar,
                  const unsigned char *active, const tt_render_opts *o, const char *path, char *msg,
                  size_t msglen);

#endif
