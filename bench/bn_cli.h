/* bn_cli.h -- the subcommands of cdt3-bench and their shared helpers. */
#ifndef BN_CLI_H
#define BN_CLI_H

#include <stdint.h>

/* `cdt3-bench dt ...` and `cdt3-bench mesh ...`; argv[0] is the subcommand.
 * Return the exit code. */
int bn_dt_main(int argc, char **argv);
int bn_mesh_main(int argc, char **argv);

/* Prints "cdt3-bench: MESSAGE" on stderr and returns code. */
int bn_fail(int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Strict parsers: 0 on success, 1 on anything but a whole number. */
int bn_parse_u64(const char *s, uint64_t *out);
int bn_parse_double(const char *s, double *out);
/* Monotonic seconds. */
double bn_now(void);
/* The 1-minute load average from /proc/loadavg (Linux), NAN when unknown:
 * recorded beside the times, which a loaded machine stretches. */
double bn_loadavg(void);
/* Online processors (>= 1). */
int bn_ncpu(void);

#endif
