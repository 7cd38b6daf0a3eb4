/* bn_bar.h -- a progress bar for cdt3-bench on a terminal: one line redrawn
 * in place ("\r", erase line) with the runs done, the elapsed time and an
 * estimate of the time left; nothing at all when its fd is not a terminal. */
#ifndef BN_BAR_H
#define BN_BAR_H

#include <stddef.h>

typedef struct bn_bar {
  int fd;       /* where it draws; -1: off (not a terminal) */
  int shared;   /* fd is also where the run lines go (stderr) */
  size_t total; /* runs */
  double t0;
  int shown;    /* a bar is on the line */
} bn_bar;

/* A bar for total runs on fd (2: stderr), off unless fd is a terminal. */
void bn_bar_init(bn_bar *b, int fd, size_t total);
/* Draws the bar: done of total runs, and what runs next. */
void bn_bar_show(bn_bar *b, size_t done, const char *what);
/* Before a line is printed to stderr: erases the bar when it is there. */
void bn_bar_clear(bn_bar *b);
/* Erases the bar for good. */
void bn_bar_end(bn_bar *b);

#endif
