/* bn_proc.c -- fork/exec with SIGCHLD blocked and waited for with
 * sigtimedwait, so the timeout costs no polling and the wall time is exact;
 * several children at once, each with its own deadline. */
#define _POSIX_C_SOURCE 200809L
#include "bn_proc.h"

#include "bn_cli.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* wait4 (BSD, in glibc) returns one child's own rusage; strict POSIX mode
 * hides its declaration. */
pid_t wait4(pid_t pid, int *status, int options, struct rusage *ru);

/* In the child: redirects fd to path (created, truncated), or /dev/null. */
static int redirect(int fd, const char *path) {
  int f = open(path ? path : "/dev/null", path ? O_WRONLY | O_CREAT | O_TRUNC : O_WRONLY, 0644);
  if (f < 0) return -1;
  if (f != fd) {
    if (dup2(f, fd) < 0) return -1;
    close(f);
  }
  return 0;
}

static void child(char *const argv[], const char *cwd, const char *out_path,
                  const char *err_path, const sigset_t *oldmask, int errfd) {
  int err = 0;
  setpgid(0, 0);
  sigprocmask(SIG_SETMASK, oldmask, NULL);
  int nul = open("/dev/null", O_RDONLY);
  if (nul >= 0 && nul != 0) {
    dup2(nul, 0);
    close(nul);
  }
  if (cwd && chdir(cwd)) err = errno;
  if (!err && (redirect(1, out_path) || redirect(2, err_path))) err = errno;
  if (!err) {
    execvp(argv[0], argv);
    err = errno;
  }
  ssize_t w = write(errfd, &err, sizeof err);
  (void)w;
  _exit(127);
}

/* A started job: its pid and start time, or its result when it could not
 * start (then done). */
typedef struct running {
  pid_t pid;
  double t0, deadline;
  int done;
} running;

/* Forks and execs job j (SIGCHLD blocked by the caller); waits only for the
 * exec (the pipe closes on success, carries errno on failure). */
static void start(bn_proc_job *j, double timeout_s, const sigset_t *oldmask, running *rn) {
  bn_proc_result *r = &j->r;
  memset(r, 0, sizeof *r);
  memset(rn, 0, sizeof *rn);
  r->state = BN_PROC_NOSTART;
  rn->done = 1;
  int ep[2] = {-1, -1};
  if (pipe(ep) || fcntl(ep[1], F_SETFD, FD_CLOEXEC)) {
    snprintf(r->msg, sizeof r->msg, "pipe: %s", strerror(errno));
    if (ep[0] >= 0) close(ep[0]);
    if (ep[1] >= 0) close(ep[1]);
    return;
  }
  fflush(NULL);
  double t0 = bn_now();
  pid_t pid = fork();
  if (pid < 0) {
    snprintf(r->msg, sizeof r->msg, "fork: %s", strerror(errno));
    close(ep[0]);
    close(ep[1]);
    return;
  }
  if (pid == 0) {
    close(ep[0]);
    child(j->argv, j->cwd, j->out_path, j->err_path, oldmask, ep[1]);
  }
  setpgid(pid, pid); /* also here: no race with the kill below */
  close(ep[1]);
  int cerr = 0;
  ssize_t got;
  while ((got = read(ep[0], &cerr, sizeof cerr)) < 0 && errno == EINTR) {
  }
  close(ep[0]);
  rn->pid = pid;
  rn->t0 = t0;
  rn->deadline = timeout_s > 0 ? t0 + timeout_s : INFINITY;
  rn->done = 0;
  if (got == (ssize_t)sizeof cerr) { /* reaped below like any other; the message stays */
    snprintf(r->msg, sizeof r->msg, "cannot run %s: %s", j->argv[0], strerror(cerr));
    r->code = -cerr - 1; /* marks "could not start" until reaped */
  }
}

/* Records the exit of job j (status, rusage, timed out or not). */
static void finish(bn_proc_job *j, running *rn, int status, const struct rusage *ru, int timed_out,
                   double timeout_s) {
  bn_proc_result *r = &j->r;
  rn->done = 1;
  r->wall_s = bn_now() - rn->t0;
  r->maxrss_bytes = (uint64_t)ru->ru_maxrss * 1024u;
  if (r->code < 0) { /* exec failed */
    r->code = 0;
    r->state = BN_PROC_NOSTART;
    return;
  }
  if (timed_out) {
    r->state = BN_PROC_TIMEOUT;
    snprintf(r->msg, sizeof r->msg, "timeout after %.0f s", timeout_s);
  } else if (WIFSIGNALED(status)) {
    r->state = BN_PROC_SIGNALED;
    r->sig = WTERMSIG(status);
    snprintf(r->msg, sizeof r->msg, "killed by signal %d (%s)", r->sig, strsignal(r->sig));
  } else {
    r->state = BN_PROC_EXITED;
    r->code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
}

void bn_proc_run_many(bn_proc_job *jobs, size_t n, int k, double timeout_s) {
  if (k < 1) k = 1;
  /* A SIGCHLD set to SIG_IGN would reap the children behind our back. */
  struct sigaction sa, old_sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = SIG_DFL;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGCHLD, &sa, &old_sa);
  sigset_t chld, oldmask;
  sigemptyset(&chld);
  sigaddset(&chld, SIGCHLD);
  sigprocmask(SIG_BLOCK, &chld, &oldmask);
  running rn[BN_PROC_MAXJOBS];
  size_t slot_job[BN_PROC_MAXJOBS];
  int nrun = 0;
  if (k > BN_PROC_MAXJOBS) k = BN_PROC_MAXJOBS;
  size_t next = 0;
  for (;;) {
    while (nrun < k && next < n) { /* start more */
      start(&jobs[next], timeout_s, &oldmask, &rn[nrun]);
      slot_job[nrun] = next++;
      if (!rn[nrun].done) nrun++;
    }
    if (!nrun) break;
    double now = bn_now(), first = INFINITY;
    for (int i = 0; i < nrun; i++) { /* reap what ended, kill what is late */
      int status = 0;
      struct rusage ru;
      memset(&ru, 0, sizeof ru);
      pid_t w;
      while ((w = wait4(rn[i].pid, &status, WNOHANG, &ru)) < 0 && errno == EINTR) {
      }
      if (w == rn[i].pid || w < 0) {
        if (w < 0) snprintf(jobs[slot_job[i]].r.msg, sizeof jobs[slot_job[i]].r.msg, "wait4: %s", strerror(errno));
        finish(&jobs[slot_job[i]], &rn[i], status, &ru, 0, timeout_s);
      } else if (now >= rn[i].deadline) {
        kill(-rn[i].pid, SIGKILL);
        kill(rn[i].pid, SIGKILL);
        while (wait4(rn[i].pid, &status, 0, &ru) < 0 && errno == EINTR) {
        }
        finish(&jobs[slot_job[i]], &rn[i], status, &ru, 1, timeout_s);
      } else if (rn[i].deadline < first) {
        first = rn[i].deadline;
      }
    }
    int m = 0; /* compact the running set */
    for (int i = 0; i < nrun; i++)
      if (!rn[i].done) {
        rn[m] = rn[i];
        slot_job[m++] = slot_job[i];
      }
    int ended = m < nrun;
    nrun = m;
    if (ended || !nrun) continue;
    double left = first - bn_now();
    if (left < 0) left = 0;
    if (left > 3600) left = 3600;
    struct timespec ts;
    ts.tv_sec = (time_t)left;
    ts.tv_nsec = (long)((left - (double)ts.tv_sec) * 1e9);
    sigtimedwait(&chld, NULL, &ts); /* SIGCHLD, a timeout or EINTR: look again */
  }
  /* Drop SIGCHLDs left pending by these children before unblocking. */
  struct timespec zero = {0, 0};
  while (sigtimedwait(&chld, NULL, &zero) > 0) {
  }
  sigprocmask(SIG_SETMASK, &oldmask, NULL);
  sigaction(SIGCHLD, &old_sa, NULL);
}

int bn_proc_run(char *const argv[], const char *cwd, const char *out_path, const char *err_path,
                double timeout_s, bn_proc_result *r) {
  bn_proc_job j = {argv, cwd, out_path, err_path, {0}};
  bn_proc_run_many(&j, 1, 1, timeout_s);
  *r = j.r;
  return r->state == BN_PROC_NOSTART ? -1 : 0;
}
