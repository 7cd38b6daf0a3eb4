/* bn_stats.h -- order statistics and means of small samples (times, ratios). */
#ifndef BN_STATS_H
#define BN_STATS_H

#include <stddef.h>

/* Median of x[0..n) (mean of the two middle values when n is even); x is
 * sorted in place. NAN when n == 0. */
double bn_median(double *x, size_t n);
/* Geometric mean of x[0..n) (all > 0); NAN when n == 0. */
double bn_geomean(const double *x, size_t n);
/* Smallest and largest of x[0..n); NAN when n == 0. */
double bn_min(const double *x, size_t n);
double bn_max(const double *x, size_t n);

#endif
