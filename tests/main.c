/*
** main.c: the unit-test runner. `tt_tests NAME` runs one test, `tt_tests`
** runs all of them; the exit status is the number of failures.
*/
#include "test.h"

#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <string.h>

typedef struct {
  const char *name;
  int (*fn)(void);
} entry;

static const entry tests[] = {
#define TT_TEST(name) {#name, test_##name},
#include "test_list.h"
#undef TT_TEST
};

int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  int n = (int)(sizeof tests / sizeof tests[0]), failed = 0, ran = 0;
  for (int i = 0; i < n; i++) {
    int want = argc < 2;
    for (int a = 1; a < argc; a++) want |= strcmp(argv[a], tests[i].name) == 0;
    if (!want) continue;
    int r = tests[i].fn();
    ran++;
    failed += r != 0;
    printf("%s %s\n", r ? "FAIL" : "ok  ", tests[i].name);
  }
  if (!ran) {
    fprintf(stderr, "no test matched\n");
    return 2;
  }
  printf("%d passed, %d failed\n", ran - failed, failed);
  return failed;
}
