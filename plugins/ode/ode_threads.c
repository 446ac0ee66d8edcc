/* The plug-in's worker threads (set_threads): a small pool that runs one
 * piece of work split into parts, part 0 on the caller, and returns when
 * every part is done. The tyres of a step are independent (each has its
 * own state; the terrain is read-only), and each tyre is stepped by the
 * same code whichever thread runs it, so the results are bit-identical
 * to one thread.
 *
 * A step's parts take tens of microseconds, about what waking a sleeping
 * thread takes, so both sides spin for a while on the round and the
 * pending count (atomics) before they sleep on the condition variables. */
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdlib.h>

#include "ode_instance.h"

/* Spins before sleeping: 200 000 pauses, 2.4 ms here (12 ns a pause),
 * longer than the part of a step between two rounds (ODE's step, and on
 * soft ground the presses: some 150 us), so that a worker is not put to
 * sleep and woken every step. Without the pause the same count of bare
 * loads lasted less than that on soft ground: skog-sim laden on the soil,
 * 5 m on 2 threads, made 9 300-10 800 context switches and its tyres took
 * 343-383 us a step, against 90-113 and 257-292 us with it. A spin that
 * never gave way was ruinous with more threads than cores: on 3 threads
 * (2 cores) the same run's tyres took 3 419-3 690 us a step; yielding
 * every 256th turn, 292-409 us (and 235-305 us on 2 threads). */
#define SK_ODE_SPIN 200000L

/* One turn of a spin-wait: a hint to the processor, and every 256th turn
 * the core to any other thread that is ready (more threads than cores: the
 * one waited for may be it). */
static inline void spin_pause(long turn) {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
  if ((turn & 255) == 255) sched_yield();
}

struct sk_ode_pool {
  pthread_mutex_t lock;
  pthread_cond_t go, done;
  pthread_t *threads;
  int parts;              /* threads + the caller */
  int started;            /* workers running */
  atomic_ulong round;     /* bumped by each run */
  atomic_int pending;     /* workers still busy this round */
  int stop;
  void (*work)(void *ctx, int part, int parts);
  void *ctx;
};

typedef struct {
  sk_ode_pool *pool;
  int part;
} worker_arg;

static void *worker(void *p) {
  worker_arg arg = *(worker_arg *)p;
  free(p);
  sk_ode_pool *pool = arg.pool;
  unsigned long seen = 0;
  for (;;) {
    for (long spin = 0; spin < SK_ODE_SPIN && atomic_load(&pool->round) == seen; spin++) spin_pause(spin);
    pthread_mutex_lock(&pool->lock);
    while (!pool->stop && atomic_load(&pool->round) == seen) pthread_cond_wait(&pool->go, &pool->lock);
    int stop = pool->stop;
    pthread_mutex_unlock(&pool->lock);
    if (stop) break;
    seen = atomic_load(&pool->round);
    pool->work(pool->ctx, arg.part, pool->parts);
    if (atomic_fetch_sub(&pool->pending, 1) == 1) {
      pthread_mutex_lock(&pool->lock);
      pthread_cond_signal(&pool->done);
      pthread_mutex_unlock(&pool->lock);
    }
  }
  return NULL;
}

int sk_ode_pool_start(sk_ode_pool **out, int parts, void (*work)(void *, int, int), void *ctx) {
  *out = NULL;
  sk_ode_pool *pool = calloc(1, sizeof *pool);
  if (!pool) return SKOG_ENOMEM;
  pool->threads = calloc((size_t)parts, sizeof *pool->threads);
  if (!pool->threads || pthread_mutex_init(&pool->lock, NULL) != 0) {
    free(pool->threads);
    free(pool);
    return SKOG_ENOMEM;
  }
  pthread_cond_init(&pool->go, NULL);
  pthread_cond_init(&pool->done, NULL);
  pool->parts = parts;
  pool->work = work;
  pool->ctx = ctx;
  for (int j = 1; j < parts; j++) {
    worker_arg *arg = malloc(sizeof *arg);
    if (!arg) break;
    arg->pool = pool, arg->part = j;
    if (pthread_create(&pool->threads[j], NULL, worker, arg) != 0) {
      free(arg);
      break;
    }
    pool->started++;
  }
  if (pool->started != parts - 1) {
    sk_ode_pool_stop(pool);
    return SKOG_ENOMEM;
  }
  *out = pool;
  return SKOG_OK;
}

void sk_ode_pool_run(sk_ode_pool *pool) {
  atomic_store(&pool->pending, pool->started);
  pthread_mutex_lock(&pool->lock);
  atomic_fetch_add(&pool->round, 1);
  pthread_cond_broadcast(&pool->go);
  pthread_mutex_unlock(&pool->lock);
  pool->work(pool->ctx, 0, pool->parts);
  for (long spin = 0; spin < SK_ODE_SPIN && atomic_load(&pool->pending) > 0; spin++) spin_pause(spin);
  pthread_mutex_lock(&pool->lock);
  while (atomic_load(&pool->pending) > 0) pthread_cond_wait(&pool->done, &pool->lock);
  pthread_mutex_unlock(&pool->lock);
}

void sk_ode_pool_stop(sk_ode_pool *pool) {
  if (!pool) return;
  pthread_mutex_lock(&pool->lock);
  pool->stop = 1;
  pthread_cond_broadcast(&pool->go);
  pthread_mutex_unlock(&pool->lock);
  for (int j = 1; j <= pool->started; j++) pthread_join(pool->threads[j], NULL);
  pthread_cond_destroy(&pool->go);
  pthread_cond_destroy(&pool->done);
  pthread_mutex_destroy(&pool->lock);
  free(pool->threads);
  free(pool);
}
