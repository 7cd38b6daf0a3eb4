"""Helpers of the bench tests: cdt3-bench mesh results compared times aside."""
import json

# Fields that differ from run to run on the same inputs: times, memory, load.
TIMES = {"wall_s", "internal_s", "verify_s", "peak_rss_bytes", "loadavg_start", "loadavg_end",
         "median_time_ratio", "median_internal_time_ratio", "geomean_time_ratio", "timed"}


def strip_times(x):
    """x without the TIMES fields, at any depth."""
    if isinstance(x, dict):
        return {k: strip_times(v) for k, v in x.items() if k not in TIMES}
    if isinstance(x, list):
        return [strip_times(v) for v in x]
    return x


def zero_times(x):
    """x with every TIMES field set to 0, at any depth."""
    if isinstance(x, dict):
        return {k: (0 if k in TIMES else zero_times(v)) for k, v in x.items()}
    if isinstance(x, list):
        return [zero_times(v) for v in x]
    return x


def load(path):
    with open(path) as f:
        return json.load(f)
