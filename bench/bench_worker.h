/* bench_worker.h - the benches' second thread (bench_cpu, bench_quality):
   made once and handed each piece of work through two barriers, as a
   game's job system keeps its threads. Making a thread a pass would time
   the system's thread start too (about 0.05 ms a pass here, which made
   bench_quality's two threads slower than one). pthreads: define
   _POSIX_C_SOURCE 200112L before any include. */
#ifndef BENCH_WORKER_H
#define BENCH_WORKER_H
#include <pthread.h>

typedef void (*bench_task)(void *arg);

static struct {
    pthread_t thread;
    pthread_barrier_t go, done;
    bench_task task;
    void *arg;
    int running, quit;
} bench_worker;

static void *bench_worker_main(void *unused)
{
    (void)unused;
    for (;;) {
        pthread_barrier_wait(&bench_worker.go);
        if (bench_worker.quit) return NULL;
        bench_worker.task(bench_worker.arg);
        pthread_barrier_wait(&bench_worker.done);
    }
}

/* 1 if the second thread runs (else bench_run_both runs both here) */
static int bench_worker_start(void)
{
    if (pthread_barrier_init(&bench_worker.go, NULL, 2) != 0) return 0;
    if (pthread_barrier_init(&bench_worker.done, NULL, 2) != 0) {
        pthread_barrier_destroy(&bench_worker.go);
        return 0;
    }
    bench_worker.running = pthread_create(&bench_worker.thread, NULL, bench_worker_main, NULL) == 0;
    if (!bench_worker.running) {
        pthread_barrier_destroy(&bench_worker.go);
        pthread_barrier_destroy(&bench_worker.done);
    }
    return bench_worker.running;
}

static void bench_worker_stop(void)
{
    if (!bench_worker.running) return;
    bench_worker.quit = 1;
    pthread_barrier_wait(&bench_worker.go);
    pthread_join(bench_worker.thread, NULL);
    pthread_barrier_destroy(&bench_worker.go);
    pthread_barrier_destroy(&bench_worker.done);
    bench_worker.running = 0;
}

/* task(mine) on this thread while the worker runs task(theirs); both are
   done on return (no worker: one after the other, here) */
static void bench_run_both(bench_task task, void *mine, void *theirs)
{
    if (!bench_worker.running) {
        task(mine);
        task(theirs);
        return;
    }
    bench_worker.task = task;
    bench_worker.arg = theirs;
    pthread_barrier_wait(&bench_worker.go);
    task(mine);
    pthread_barrier_wait(&bench_worker.done);
}

#endif
