/*
** team.h: one worker thread beside the caller's, for the two halves of a
** split sweep (moves.c). The worker runs a job function when started and
** reports when it has returned; between jobs it spins for a while (the
** next sweep usually follows at once), then sleeps. POSIX threads and
** C11 atomics; the job function and its argument are fixed at creation.
*/
#ifndef TT_TEAM_H
#define TT_TEAM_H

#include <stdatomic.h>

typedef struct tt_team tt_team;
typedef void (*tt_job_fn)(void *arg);

/* start the worker thread (TT_ENOMEM if it cannot be made) */
int tt_team_new(tt_job_fn fn, void *arg, tt_team **out);
/* the worker begins fn(arg); the previous job must have finished */
void tt_team_start(tt_team *t);
/* wait until the worker's job has returned; its writes are then visible */
void tt_team_finish(tt_team *t);
/* stop and join the worker (no job running); NULL is fine */
void tt_team_free(tt_team *t);

/* a signal from one thread to the other inside a job: raise(g) publishes
** the raiser's writes, wait(g) returns once raise(g') with g' >= g has
** happened and sees them. Generations only grow, so it needs no reset. */
typedef struct tt_signal {
  atomic_ulong gen;
} tt_signal;
void tt_signal_init(tt_signal *f);
void tt_signal_raise(tt_signal *f, unsigned long g);
void tt_signal_wait(tt_signal *f, unsigned long g);

#endif
