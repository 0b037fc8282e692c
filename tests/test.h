/*
** test.h: assertions for the unit tests. A test is `int test_NAME(void)`
** returning 0 on success; a failed ASSERT prints file:line and returns 1.
*/
#ifndef TT_TEST_H
#define TT_TEST_H

#include <math.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdio.h>

#define ASSERT(c)                                                               \
  do {                                                                          \
    if (!(c)) {                                                                 \
      fprintf(stderr, "%s:%d: assertion failed: %s\n", __FILE__, __LINE__, #c); \
      return 1;                                                                 \
    }                                                                           \
  } while (0)

#define ASSERT_OK(expr)                                                           \
  do {                                                                            \
    int st_ = (expr);                                                             \
    if (st_ != 0) {                                                               \
      fprintf(stderr, "%s:%d: %s returned %d\n", __FILE__, __LINE__, #expr, st_); \
      return 1;                                                                   \
    }                                                                             \
  } while (0)

/* |a - b| <= tol, printing both numbers on failure */
#define ASSERT_NEAR(a, b, tol)                                                                  \
  do {                                                                                          \
    double a_ = (a), b_ = (b), t_ = (tol);                                                      \
    if (!(fabs(a_ - b_) <= t_)) {                                                               \
      fprintf(stderr, "%s:%d: |%s - %s| = |%.12g - %.12g| = %.3g > %.3g\n", __FILE__, __LINE__, \
              #a, #b, a_, b_, fabs(a_ - b_), t_);                                               \
      return 1;                                                                                 \
    }                                                                                           \
  } while (0)

/* |a - b| <= rel * |b| */
#define ASSERT_REL(a, b, rel) ASSERT_NEAR(a, b, (rel)*fabs((double)(b)))

#define TT_TEST(name) int test_##name(void);
#include "test_list.h"
#undef TT_TEST

#endif
