/*
** bench.c: speed of the sweep, in nanoseconds per vertex per sweep (the
** time of one sweep divided by N). For each case and size: build an
** icosphere, tune the shift step (and rotation step) for the target
** acceptance, warm up, then time 5 runs and print the median, min and max,
** acceptance per move kind, and memory (kernel bytes per vertex and the
** peak resident set of a process that ran that case alone: each timed
** case runs in a child process of its own). Not a test: it prints figures.
**
**   tt_bench [--quick] [--nu K] [--threads T] [--count] [case ...]
**     cases: helfrich, full (default: all); --nu K: only the icosphere of
**     subdivision K (N = 10 K^2 + 2; default 14 and 28, N = 1962 and 7842);
**     --threads T: only serial sweeps (1) or only split sweeps on two
**     threads (2; default: both, serial first);
**     --count: instead of timing, run COUNT_SWEEPS sweeps inside
**     measured() (never in line) after the same tuning and warm-up, for an
**     instruction count under callgrind (scripts/bench --instructions).
*/
#define _POSIX_C_SOURCE 200809L
#include "benchutil.h"
#include "build.h"
#include "energy.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <errno.h>
#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

typedef struct bcase {
  const char *name;
  const char *what;
  void (*setup)(tt_sim *s);
} bcase;

static void setup_helfrich(tt_sim *s) {
  for (int v = 0; v < s->m->nv; v++) s->kappa[v] = 20.0;
  tt_sim_refresh(s);
}

/* the paper's values: kappa 10, kpar 20, kperp 30, c_perp 1, eps_LL 6 */
static void setup_full(tt_sim *s) {
  tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL);
  for (int v = 0; v < s->m->nv; v++) {
    s->kappa[v] = 10.0;
    s->kpar[v] = 20.0;
    s->kperp[v] = 30.0;
    s->c_perp[v] = 1.0;
  }
  s->eps_ll = 6.0;
  tt_sim_refresh(s);
}

static const bcase cases[] = {
    {"helfrich", "kappa 20; sweep = N shifts + N_L flips", setup_helfrich},
    {"full",
     "kappa 10, kpar 20, kperp 30, cperp 1, eps_LL 6; sweep = N shifts + N rotations + N_L flips",
     setup_full},
};

/* the sweeps an instruction count covers (callgrind --toggle-collect) */
#define COUNT_SWEEPS(n) ((n) < 4000 ? 20L : 10L)

__attribute__((noinline)) long measured(tt_sim *s, long sweeps);
__attribute__((noinline)) long measured(tt_sim *s, long sweeps) {
  return tt_sim_run(s, sweeps, 0, NULL);
}

static int run_case(const bcase *c, int nu, int threads, int quick, int count) {
  tt_mesh *m;
  int st = tt_build_icosphere(nu, &m, NULL);
  tt_sim *s;
  if (st || (st = tt_sim_new(m, 2024, &s)) || (st = tt_sim_set_threads(s, threads))) {
    fprintf(stderr, "bench: cannot build N = %d: %s\n", 10 * nu * nu + 2, tt_strerror(st));
    return 1;
  }
  c->setup(s);
  int n = s->m->nv;
  bu_tune(s, quick ? 4 : 10, quick ? 20 : 50);
  tt_sim_run(s, quick ? 20 : 100, 0, NULL); /* warm up at the tuned steps */
  if (count) {
    long k = measured(s, COUNT_SWEEPS(n));
    printf("%-9s N=%-6d threads %d  counted sweeps %ld  vertices %d\n", c->name, n, threads, k, n);
    tt_sim_free(s);
    return 0;
  }
  long sweeps = quick ? 10 : (n < 4000 ? 200 : 60);
  double t[5];
  long long a0[TT_NMOVE], t0[TT_NMOVE];
  bu_time_blocks(s, 5, sweeps, bu_wall, t, a0, t0);
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  printf(
      "%-9s N=%-6d threads %d  ns/vertex/sweep median %7.1f  min %7.1f  max %7.1f  "
      "acc shift %.3f rot %.3f flip %.3f  sigma %.3f  kernel %4.0f B/vertex  peak RSS %ld KiB\n",
      c->name, n, threads, t[2], t[0], t[4], bu_rate(s, TT_MOVE_SHIFT, a0, t0),
      bu_rate(s, TT_MOVE_ROTATE, a0, t0), bu_rate(s, TT_MOVE_FLIP, a0, t0), s->sigma,
      (double)tt_sim_bytes(s) / n, ru.ru_maxrss);
  tt_sim_free(s);
  return 0;
}

/* a timed case in a child process, so that its peak RSS is its own; an
   instruction count stays in this process (callgrind writes one file) */
static int run_alone(const bcase *c, int nu, int threads, int quick, int count) {
  if (count) return run_case(c, nu, threads, quick, count);
  fflush(stdout);
  pid_t pid = fork();
  if (pid < 0) {
    perror("tt_bench: fork");
    return 1;
  }
  if (pid == 0) {
    int bad = run_case(c, nu, threads, quick, count);
    fflush(stdout);
    _exit(bad);
  }
  int ws;
  while (waitpid(pid, &ws, 0) < 0) {
    if (errno == EINTR) continue;
    perror("tt_bench: waitpid");
    return 1;
  }
  if (!WIFEXITED(ws) || WEXITSTATUS(ws)) {
    fprintf(stderr, "tt_bench: the %s case at N = %d failed\n", c->name, 10 * nu * nu + 2);
    return 1;
  }
  return 0;
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  int quick = 0, count = 0, nu = 0, ncase = (int)(sizeof cases / sizeof cases[0]), want = 0,
      bad = 0, threads = 0;
  for (int a = 1; a < argc; a++) {
    if (strcmp(argv[a], "--quick") == 0) {
      quick = 1;
      continue;
    }
    if (strcmp(argv[a], "--count") == 0) {
      count = 1;
      continue;
    }
    if (strcmp(argv[a], "--nu") == 0) {
      char *end = NULL;
      long k = a + 1 < argc ? strtol(argv[a + 1], &end, 10) : 0;
      if (a + 1 >= argc || *end || k < 1 || k > 100) {
        fprintf(stderr, "tt_bench: --nu needs a subdivision from 1 to 100\n");
        return 2;
      }
      nu = (int)k;
      a++;
      continue;
    }
    if (strcmp(argv[a], "--threads") == 0) {
      if (a + 1 >= argc || (strcmp(argv[a + 1], "1") && strcmp(argv[a + 1], "2"))) {
        fprintf(stderr, "tt_bench: --threads needs 1 or 2\n");
        return 2;
      }
      threads = argv[++a][0] - '0';
      continue;
    }
    int found = 0;
    for (int i = 0; i < ncase; i++) found |= strcmp(argv[a], cases[i].name) == 0;
    if (!found) {
      fprintf(stderr, "tt_bench: unknown case '%s' (cases:", argv[a]);
      for (int i = 0; i < ncase; i++) fprintf(stderr, " %s", cases[i].name);
      fprintf(stderr, ")\n");
      return 2;
    }
    want++;
  }
  printf(
      "# one sweep = N shift attempts + N rotation attempts (with directors) + N_L flip "
      "attempts\n");
  printf("# threads 1: serial sweeps; threads 2: each sweep split in two halves on two threads\n");
  for (int i = 0; i < ncase; i++) {
    int sel = !want;
    for (int a = 1; a < argc; a++) sel |= strcmp(argv[a], cases[i].name) == 0;
    if (!sel) continue;
    printf("# %s: %s\n", cases[i].name, cases[i].what);
    for (int t = 1; t <= 2; t++) {
      if (threads && t != threads) continue;
      if (nu) {
        bad |= run_alone(&cases[i], nu, t, quick, count);
        continue;
      }
      bad |= run_alone(&cases[i], 14, t, quick, count); /* N = 1962 */
      bad |= run_alone(&cases[i], 28, t, quick, count); /* N = 7842 */
    }
  }
  return bad;
}
