/* bn_bar.c -- see bn_bar.h. */
#define _POSIX_C_SOURCE 200809L
#include "bn_bar.h"

#include "bn_cli.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#define BAR_WIDTH 24

void bn_bar_init(bn_bar *b, int fd, size_t total) {
  memset(b, 0, sizeof *b);
  b->fd = fd >= 0 && isatty(fd) ? fd : -1;
  b->shared = fd == 2;
  b->total = total;
  b->t0 = bn_now();
}

static void put(int fd, const char *s) {
  size_t n = strlen(s);
  while (n) {
    ssize_t k = write(fd, s, n);
    if (k <= 0) return;
    s += k, n -= (size_t)k;
  }
}

static void clock_text(char *buf, size_t n, double s) {
  long t = (long)(s + 0.5);
  if (t >= 3600)
    snprintf(buf, n, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    snprintf(buf, n, "%ld:%02ld", t / 60, t % 60);
}

void bn_bar_show(bn_bar *b, size_t done, const char *what) {
  if (b->fd < 0) return;
  double el = bn_now() - b->t0, f = b->total ? (double)done / (double)b->total : 1;
  char bar[BAR_WIDTH + 1], e[48], left[80] = "", line[256];
  int k = (int)(f * BAR_WIDTH);
  for (int i = 0; i < BAR_WIDTH; i++) bar[i] = i < k ? '#' : '.';
  bar[BAR_WIDTH] = 0;
  clock_text(e, sizeof e, el);
  if (done && done < b->total) {
    char l[48];
    clock_text(l, sizeof l, el / (double)done * (double)(b->total - done));
    snprintf(left, sizeof left, ", ~%s left", l);
  }
  snprintf(line, sizeof line, "\r\033[K[%s] %zu/%zu runs, %s%s  %.60s", bar, done, b->total, e, left,
           what ? what : "");
  put(b->fd, line);
  b->shown = 1;
}

void bn_bar_clear(bn_bar *b) {
  if (b->fd >= 0 && b->shown && b->shared) {
    put(b->fd, "\r\033[K");
    b->shown = 0;
  }
}

void bn_bar_end(bn_bar *b) {
  if (b->fd >= 0 && b->shown) put(b->fd, "\r\033[K");
  b->shown = 0;
}
