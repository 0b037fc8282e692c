/*
** rng.h: the draws of the moves, from the sim's GSL generator. For
** gsl_rng_taus2 (L'Ecuyer's maximally equidistributed combined Tausworthe
** generator, the default) the step is computed here, in line, on GSL's
** own state: the same numbers gsl_rng_get, gsl_rng_uniform and
** gsl_rng_uniform_int return (tested), without the call through GSL's
** function pointer, which cost a tenth of a sweep. Any other generator
** (a checkpoint may name one) goes through GSL.
*/
#ifndef TT_RNG_H
#define TT_RNG_H

#include <gsl/gsl_rng.h>

/* the layout of GSL's taus2 state (rng/taus.c) */
typedef struct {
  unsigned long s1, s2, s3;
} tt_taus_state;

#define TT_TAUS_MASK 0xffffffffUL
#define TT_TAUS(s, a, b, c, d) \
  ((((s) & (c)) << (d)) & TT_TAUS_MASK) ^ (((((s) << (a)) & TT_TAUS_MASK) ^ (s)) >> (b))

static inline unsigned long tt_rng_get(const gsl_rng *r) {
  if (r->type == gsl_rng_taus2) {
    tt_taus_state *t = (tt_taus_state *)r->state;
    t->s1 = TT_TAUS(t->s1, 13, 19, 4294967294UL, 12);
    t->s2 = TT_TAUS(t->s2, 2, 25, 4294967288UL, 4);
    t->s3 = TT_TAUS(t->s3, 3, 11, 4294967280UL, 17);
    return t->s1 ^ t->s2 ^ t->s3;
  }
  return gsl_rng_get(r);
}

/* uniform on [0, 1) */
static inline double tt_rng_uniform(const gsl_rng *r) {
  if (r->type == gsl_rng_taus2) return (double)tt_rng_get(r) / 4294967296.0;
  return gsl_rng_uniform(r);
}

/* uniform on {0, ..., n - 1}, 0 < n <= the generator's range: GSL's
** rejection rule (scale = range / n, redraw while the quotient is >= n) */
static inline unsigned long tt_rng_int(const gsl_rng *r, unsigned long n) {
  if (r->type == gsl_rng_taus2) {
    unsigned scale = (unsigned)(TT_TAUS_MASK / n), k;
    do k = (unsigned)tt_rng_get(r) / scale;
    while (k >= n);
    return k;
  }
  return gsl_rng_uniform_int(r, n);
}

#endif
