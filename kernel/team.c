/*
** team.c: the worker thread of a split sweep (see team.h). POSIX threads
** (rather than C11's <threads.h>, which ThreadSanitizer cannot follow:
** the split sweep is checked under it, docs/testing.md) and C11 atomics.
*/
#define _POSIX_C_SOURCE 200809L
#include "team.h"
#include "status.h"

#include <pthread.h>
#include <sched.h>
#include <stdlib.h>

/* spins before the worker sleeps (a few milliseconds), and between
** yields while a thread waits for the other inside a job */
#define IDLE_SPINS 200000
#define WAIT_SPINS 4096

static inline void relax(void) {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

struct tt_team {
  tt_job_fn fn;
  void *arg;
  pthread_t th;
  pthread_mutex_t mx;
  pthread_cond_t cv;
  atomic_ulong go;   /* generation of the latest start (quit: ~0) */
  atomic_ulong done; /* generation of the latest finished job */
  unsigned long gen; /* the caller's count of starts */
};

#define QUIT (~0UL)

static void *loop(void *p) {
  tt_team *t = p;
  unsigned long seen = 0;
  for (;;) {
    unsigned long g = atomic_load_explicit(&t->go, memory_order_acquire);
    for (int i = 0; g == seen && i < IDLE_SPINS; i++) {
      relax();
      g = atomic_load_explicit(&t->go, memory_order_acquire);
    }
    if (g == seen) {
      pthread_mutex_lock(&t->mx);
      while ((g = atomic_load(&t->go)) == seen) pthread_cond_wait(&t->cv, &t->mx);
      pthread_mutex_unlock(&t->mx);
    }
    if (g == QUIT) return NULL;
    seen = g;
    t->fn(t->arg);
    atomic_store_explicit(&t->done, g, memory_order_release);
  }
}

int tt_team_new(tt_job_fn fn, void *arg, tt_team **out) {
  *out = NULL;
  tt_team *t = calloc(1, sizeof *t);
  if (!t) return TT_ENOMEM;
  t->fn = fn;
  t->arg = arg;
  atomic_init(&t->go, 0);
  atomic_init(&t->done, 0);
  if (pthread_mutex_init(&t->mx, NULL)) {
    free(t);
    return TT_ENOMEM;
  }
  if (pthread_cond_init(&t->cv, NULL)) {
    pthread_mutex_destroy(&t->mx);
    free(t);
    return TT_ENOMEM;
  }
  if (pthread_create(&t->th, NULL, loop, t)) {
    pthread_cond_destroy(&t->cv);
    pthread_mutex_destroy(&t->mx);
    free(t);
    return TT_ENOMEM;
  }
  *out = t;
  return TT_OK;
}

/* under the lock, so a worker between its last look at go and its wait
** cannot miss the signal */
static void post(tt_team *t, unsigned long g) {
  pthread_mutex_lock(&t->mx);
  atomic_store_explicit(&t->go, g, memory_order_release);
  pthread_cond_signal(&t->cv);
  pthread_mutex_unlock(&t->mx);
}

void tt_team_start(tt_team *t) { post(t, ++t->gen); }

void tt_team_finish(tt_team *t) {
  for (int i = 0; atomic_load_explicit(&t->done, memory_order_acquire) != t->gen; i++)
    if (i % WAIT_SPINS == WAIT_SPINS - 1) sched_yield();
    else relax();
}

void tt_team_free(tt_team *t) {
  if (!t) return;
  post(t, QUIT);
  pthread_join(t->th, NULL);
  pthread_cond_destroy(&t->cv);
  pthread_mutex_destroy(&t->mx);
  free(t);
}

void tt_signal_init(tt_signal *f) { atomic_init(&f->gen, 0); }

void tt_signal_raise(tt_signal *f, unsigned long g) {
  atomic_store_explicit(&f->gen, g, memory_order_release);
}

void tt_signal_wait(tt_signal *f, unsigned long g) {
  for (int i = 0; atomic_load_explicit(&f->gen, memory_order_acquire) < g; i++)
    if (i % WAIT_SPINS == WAIT_SPINS - 1) sched_yield();
    else relax();
}
