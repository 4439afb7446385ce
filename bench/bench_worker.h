/* bench_worker.h - the benches' second thread (bench_cpu, bench_quality):
   made once and handed each piece of work, as a game's job system keeps
   its threads. Making a thread a pass would time the system's thread
   start too (about 0.05 ms a pass here, which made bench_quality's two
   threads slower than one); waking a sleeping one costs about as much,
   so after each piece the worker watches for the next for a millisecond
   (the timing loops hand it work back to back) before it sleeps (so that
   it leaves the core alone while one thread is timed). pthreads and
   gcc/clang atomics: define _POSIX_C_SOURCE 200112L before any include. */
#ifndef BENCH_WORKER_H
#define BENCH_WORKER_H
#include <pthread.h>

typedef void (*bench_task)(void *arg);

static struct {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t wake;
    bench_task task;
    void *arg;
    unsigned posted, finished; /* how many pieces were handed over, and done */
    int running, quit;
} bench_worker;

/* Until bench_worker.posted passes seen: watched a millisecond, then asleep. */
static void bench_worker_wait(unsigned seen)
{
    double t0 = now_ms();
    int i;
    for (;;) {
        for (i = 0; i < 1024; ++i)
            if (__atomic_load_n(&bench_worker.posted, __ATOMIC_ACQUIRE) != seen) return;
        if (now_ms() - t0 > 1.0) break;
    }
    pthread_mutex_lock(&bench_worker.lock);
    while (__atomic_load_n(&bench_worker.posted, __ATOMIC_ACQUIRE) == seen)
        pthread_cond_wait(&bench_worker.wake, &bench_worker.lock);
    pthread_mutex_unlock(&bench_worker.lock);
}

static void *bench_worker_main(void *unused)
{
    unsigned seen = 0;
    (void)unused;
    for (;;) {
        bench_worker_wait(seen);
        seen = __atomic_load_n(&bench_worker.posted, __ATOMIC_ACQUIRE);
        if (bench_worker.quit) return NULL;
        bench_worker.task(bench_worker.arg);
        __atomic_store_n(&bench_worker.finished, seen, __ATOMIC_RELEASE);
    }
}

/* task and arg for the worker, then its wake (quit: its last) */
static void bench_worker_post(bench_task task, void *arg, int quit)
{
    pthread_mutex_lock(&bench_worker.lock);
    bench_worker.task = task;
    bench_worker.arg = arg;
    bench_worker.quit = quit;
    __atomic_store_n(&bench_worker.posted, bench_worker.posted + 1, __ATOMIC_RELEASE);
    pthread_cond_signal(&bench_worker.wake);
    pthread_mutex_unlock(&bench_worker.lock);
}

/* 1 if the second thread runs (else bench_run_both runs both here) */
static int bench_worker_start(void)
{
    bench_worker.posted = bench_worker.finished = 0; /* after a stop: nothing handed over yet */
    bench_worker.quit = 0;
    if (pthread_mutex_init(&bench_worker.lock, NULL) != 0) return 0;
    if (pthread_cond_init(&bench_worker.wake, NULL) != 0) {
        pthread_mutex_destroy(&bench_worker.lock);
        return 0;
    }
    bench_worker.running = pthread_create(&bench_worker.thread, NULL, bench_worker_main, NULL) == 0;
    if (!bench_worker.running) {
        pthread_cond_destroy(&bench_worker.wake);
        pthread_mutex_destroy(&bench_worker.lock);
    }
    return bench_worker.running;
}

static void bench_worker_stop(void)
{
    if (!bench_worker.running) return;
    bench_worker_post(NULL, NULL, 1);
    pthread_join(bench_worker.thread, NULL);
    pthread_cond_destroy(&bench_worker.wake);
    pthread_mutex_destroy(&bench_worker.lock);
    bench_worker.running = 0;
}

/* task(mine) on this thread while the worker runs task(theirs); both are
   done on return (no worker: one after the other, here). mine NULL: the
   worker's piece alone, so that its core's speed shows */
static void bench_run_both(bench_task task, void *mine, void *theirs)
{
    unsigned piece;
    if (!bench_worker.running) {
        if (mine) task(mine);
        task(theirs);
        return;
    }
    bench_worker_post(task, theirs, 0);
    piece = bench_worker.posted;
    if (mine) task(mine);
    while (__atomic_load_n(&bench_worker.finished, __ATOMIC_ACQUIRE) != piece) {
    }
}

#endif
