"""minimize.py -- shrinking a failing PLC to a small reproducer.

fails(plc) -> bool is the test: "the mesher still fails with the same class".
Every call costs a mesher run, so a Probe counts calls and stops the search
(answers False) when its budget is spent; what was reached so far is kept.

  bisect_eps     the smallest perturbation magnitude that still fails (log scale)
  minimize_plc   delta debugging (Zeller's ddmin) over facets, then over
                 vertices (a removed vertex leaves every polygon that had it;
                 polygons left with too few corners and facets left empty go),
                 then volume holes, regions and facet hole points; points no
                 facet uses are dropped and the rest re-indexed in order.
"""
import math

from plc import PLC, Facet, compact


class Probe:
    def __init__(self, fails, budget):
        self.fails, self.budget, self.calls = fails, budget, 0

    def __call__(self, plc):
        if self.calls >= self.budget:
            return False
        self.calls += 1
        return bool(self.fails(plc))

    def spent(self):
        return self.calls >= self.budget


def ddmin(items, test, probe):
    """A 1-minimal sublist of items for which test(sublist) holds, assuming it
    holds for items (chunks alone first, then complements)."""
    n = 2
    while len(items) >= 2 and not probe.spent():
        size = math.ceil(len(items) / n)
        chunks = [items[i:i + size] for i in range(0, len(items), size)]
        reduced = False
        for c in chunks:
            if len(chunks) > 2 and test(c):
                items, n, reduced = c, 2, True
                break
        if not reduced:
            for k in range(len(chunks)):
                comp = [x for j, ch in enumerate(chunks) if j != k for x in ch]
                if test(comp):
                    items, n, reduced = comp, max(n - 1, 2), True
                    break
        if not reduced:
            if n >= len(items):
                break
            n = min(2 * n, len(items))
    return items


def with_facets(plc, keep):
    out = PLC()
    out.points, out.point_markers = plc.points, plc.point_markers
    out.facets = [plc.facets[i] for i in keep]
    out.holes, out.regions = plc.holes, plc.regions
    return compact(out)


def without_points(plc, keep_points):
    keep = set(keep_points)
    facets = []
    for f in plc.facets:
        polys = []
        for p in f.polys:
            q = [v for v in p if v in keep]
            if len(q) == len(p) or len(q) >= 3:
                polys.append(q)
        if polys:
            facets.append(Facet(polys, f.holes, f.marker))
    out = PLC()
    out.points, out.point_markers = plc.points, plc.point_markers
    out.facets, out.holes, out.regions = facets, plc.holes, plc.regions
    return compact(out)


def minimize_plc(plc, fails, budget=300, rounds=3):
    """(smallest failing PLC found, probes used)."""
    probe = Probe(fails, budget)
    cur = compact(plc)
    for _ in range(rounds):
        before = (len(cur.facets), len(cur.points))
        facets = ddmin(list(range(len(cur.facets))), lambda k: probe(with_facets(cur, k)), probe)
        cur = with_facets(cur, facets)
        pts = ddmin(sorted(cur.used_points()), lambda k: probe(without_points(cur, k)), probe)
        cur = without_points(cur, pts)
        if (len(cur.facets), len(cur.points)) == before or probe.spent():
            break
    # Extras last: each removal is tried once.
    for attr in ("holes", "regions"):
        vals = getattr(cur, attr)
        for i in reversed(range(len(vals))):
            cand = compact(cur)
            setattr(cand, attr, vals[:i] + vals[i + 1:])
            if probe(cand):
                cur, vals = cand, getattr(cand, attr)
    for fi in range(len(cur.facets)):
        if cur.facets[fi].holes:
            cand = compact(cur)
            cand.facets[fi] = Facet(cand.facets[fi].polys, (), cand.facets[fi].marker)
            if probe(cand):
                cur = cand
    return cur, probe.calls


def bisect_eps(fails_at, lo, hi, steps=8):
    """Smallest magnitude in [lo, hi] (log scale) at which fails_at holds,
    given that it holds at hi: (eps, probes)."""
    probes = 1
    if fails_at(lo):
        return lo, probes
    a, b = math.log10(lo), math.log10(hi)
    best = hi  # the smallest magnitude seen failing: 10 ** log10(hi) need not be hi
    for _ in range(steps):
        m = 0.5 * (a + b)
        probes += 1
        if fails_at(10 ** m):
            b, best = m, 10 ** m
        else:
            a = m
    return best, probes
