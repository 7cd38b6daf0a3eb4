/* bn_stats.c -- median, geometric mean, min, max. */
#include "bn_stats.h"

#include <math.h>
#include <stdlib.h>

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

double bn_median(double *x, size_t n) {
  if (!n) return NAN;
  qsort(x, n, sizeof *x, cmp_double);
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

double bn_geomean(const double *x, size_t n) {
  if (!n) return NAN;
  double l = 0;
  for (size_t i = 0; i < n; i++) l += log(x[i]);
  return exp(l / (double)n);
}

double bn_min(const double *x, size_t n) {
  double m = n ? x[0] : NAN;
  for (size_t i = 1; i < n; i++)
    if (x[i] < m) m = x[i];
  return m;
}

double bn_max(const double *x, size_t n) {
  double m = n ? x[0] : NAN;
  for (size_t i = 1; i < n; i++)
    if (x[i] > m) m = x[i];
  return m;
}
