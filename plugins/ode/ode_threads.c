/* The plug-in's worker threads (set_threads): a small pool that runs one
 * piece of work split into parts, part 0 on the caller, and returns when
 * every part is done. The tyres of a step are independent (each has its
 * own state; the terrain is read-only), and each tyre is stepped by the
 * same code whichever thread runs it, so the results are bit-identical
 * to one thread. */
#include <pthread.h>
#include <stdlib.h>

#include "ode_instance.h"

struct sk_ode_pool {
  pthread_mutex_t lock;
  pthread_cond_t go, done;
  pthread_t *threads;
  int parts;              /* threads + the caller */
  int started;            /* workers running */
  unsigned long round;    /* bumped by each run */
  int pending;            /* workers still busy this round */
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
  pthread_mutex_lock(&pool->lock);
  for (;;) {
    while (!pool->stop && pool->round == seen) pthread_cond_wait(&pool->go, &pool->lock);
    if (pool->stop) break;
    seen = pool->round;
    pthread_mutex_unlock(&pool->lock);
    pool->work(pool->ctx, arg.part, pool->parts);
    pthread_mutex_lock(&pool->lock);
    if (--pool->pending == 0) pthread_cond_signal(&pool->done);
  }
  pthread_mutex_unlock(&pool->lock);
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
  pthread_mutex_lock(&pool->lock);
  pool->pending = pool->started;
  pool->round++;
  pthread_cond_broadcast(&pool->go);
  pthread_mutex_unlock(&pool->lock);
  pool->work(pool->ctx, 0, pool->parts);
  pthread_mutex_lock(&pool->lock);
  while (pool->pending > 0) pthread_cond_wait(&pool->done, &pool->lock);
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
