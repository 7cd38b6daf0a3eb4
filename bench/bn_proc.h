/* bn_proc.h -- running a program as a subprocess with a wall-clock timeout,
 * its output to files, and its own resource usage. POSIX only. */
#ifndef BN_PROC_H
#define BN_PROC_H

#include <stddef.h>
#include <stdint.h>

typedef enum bn_proc_state {
  BN_PROC_EXITED = 0,   /* exited; code holds the exit status */
  BN_PROC_SIGNALED = 1, /* killed by signal sig (a crash) */
  BN_PROC_TIMEOUT = 2,  /* still running at the timeout: its process group was killed */
  BN_PROC_NOSTART = 3   /* could not be started (fork or exec failed; msg says why) */
} bn_proc_state;

typedef struct bn_proc_result {
  bn_proc_state state;
  int code, sig;
  double wall_s;         /* from before the fork to the reaped exit */
  uint64_t maxrss_bytes; /* the child's peak resident set (wait4) */
  char msg[256];
} bn_proc_result;

/* Runs argv (argv[0] looked up in PATH) in directory cwd (NULL: the current
 * one), stdout to out_path and stderr to err_path (NULL: /dev/null), in its own
 * process group; kills the group after timeout_s seconds (<= 0: no limit).
 * Returns 0 when the program ran (whatever its outcome, see r->state), -1 when
 * it could not be started. */
int bn_proc_run(char *const argv[], const char *cwd, const char *out_path, const char *err_path,
                double timeout_s, bn_proc_result *r);

/* One program of bn_proc_run_many: what bn_proc_run takes, and its result. */
typedef struct bn_proc_job {
  char *const *argv;
  const char *cwd, *out_path, *err_path;
  bn_proc_result r;
} bn_proc_job;
#define BN_PROC_MAXJOBS 64
/* Runs the n jobs as bn_proc_run would, at most k (<= BN_PROC_MAXJOBS) at a
 * time, in order of the array, each with its own timeout from its start. */
void bn_proc_run_many(bn_proc_job *jobs, size_t n, int k, double timeout_s);

#endif
