/*
** activity.h: the non-equilibrium switching of docs/model.md section 5. An
** activity zone is a set of vertices, each '+' (active: the sim's c_perp
** is the activity's c_perp of the vertex) or '-' (inactive: c_perp = 0).
** After every sweep a fraction f_switch of the zone's vertices is drawn
** at random (with replacement) and each is switched with probability
**   P(-+) = (N+/N) L(mu (A - A0))  * n+/n
**   P(+-) = (N-/N) L(-mu (A - A0)) * n-/n
** where L(x) = 1 / (1 + e^x), N = zone size, A = N+ - N-, A0 = 2 N0+ - N,
** n = degree of the vertex, n+ its active neighbours (only zone members
** can be active), n- = n - n+. With local = 0 the factor n+/n (n-/n) is
** left out: the mean-field limit. The rates ignore energy on purpose.
** Switching sets c_perp and updates the vertex's energy and the running
** totals exactly. Needs the anisotropic term (TT_TERM_ANISO). The sim owns
** its activity (tt_sim->act) and frees it with itself.
*/
#ifndef TT_ACTIVITY_H
#define TT_ACTIVITY_H

#include "state.h"

typedef struct tt_activity {
  int nv;                   /* vertices of the mesh */
  int n;                    /* zone size N */
  int *zone;                /* n vertex indices */
  unsigned char *member;    /* nv: 1 for zone members */
  unsigned char *state;     /* nv: 1 active, 0 inactive (0 outside the zone) */
  double *c_perp;           /* nv: c_perp of the vertex when active */
  int nplus;                /* N+, exact */
  double n0plus;            /* target N0+ (A0 = 2 N0+ - N) */
  double mu;                /* steepness of the global factor (default 10 / N) */
  double f_switch;          /* fraction of the zone tried per sweep (default 0.1) */
  int local;                /* 1: include n+/n, n-/n (default); 0: mean field */
  long long tries, on, off; /* counters */
} tt_activity;

/* p into a's parameters, refused on s (TT_EINVAL, tt_sim_errmsg) when a
** value is out of its domain */
int tt_activity_put_params(tt_sim *s, tt_activity *a, const tt_activity_params *p);

/* make exactly k zone vertices of s's activity active, chosen uniformly
** at random from the zone with the sim's generator, the rest inactive */
int tt_activity_randomize(tt_sim *s, int k);

/* declared in the public header: tt_activity_logistic, tt_activity_new,
** tt_activity_free, tt_sim_set_activity, tt_activity_set,
** tt_activity_set_zone, tt_activity_p_on, tt_activity_p_off,
** tt_activity_step */

#endif
