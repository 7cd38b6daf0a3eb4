"""report.py -- outcome rates of a fuzz run, per mesher, by perturbation mode and
by decade of E (float32 has no E: decade '-')."""
from meshers import BAD, CLASSES


def _bump(table, mesher, key, cls):
    row = table.setdefault(mesher, {}).setdefault(key, {c: 0 for c in CLASSES})
    row[cls] += 1


def _rates(table):
    for rows in table.values():
        for row in rows.values():
            n = sum(row[c] for c in CLASSES)
            row["n"] = n
            row["bad_rate"] = round(sum(row[c] for c in BAD) / n, 4) if n else 0.0
            row["ok_rate"] = round(row["ok"] / n, 4) if n else 0.0
    return table


def summarize(cases, mesher_names):
    by_mode, by_decade, total = {}, {}, {}
    for c in cases:
        for r in c.get("results", []):
            _bump(by_mode, r["mesher"], c["mode"], r["cls"])
            _bump(by_decade, r["mesher"], c["decade"], r["cls"])
            _bump(total, r["mesher"], "all", r["cls"])
    perturb_errors = sum(1 for c in cases if "perturb_error" in c)
    return {"meshers": mesher_names, "by_mode": _rates(by_mode), "by_decade": _rates(by_decade),
            "total": _rates(total), "perturb_errors": perturb_errors, "errors": _errors(cases)}


def _errors(cases):
    """Per mesher: its clean errors by kind (base-invalid, rejected, failed;
    TetGen's are not sorted), the distinct failures (one reproducer each),
    how many were minimized and how many minimized reproducers still fail."""
    out = {}
    for c in cases:
        for r in c.get("results", []):
            if r["cls"] != "error":
                continue
            e = out.setdefault(r["mesher"], {"base-invalid": 0, "rejected": 0, "failed": 0, "unsorted": 0,
                                             "distinct": 0, "minimized": 0, "confirmed": 0})
            e[r.get("error_kind", "unsorted")] += 1
            if r.get("saved") and r.get("reproducer") == r.get("saved"):
                e["distinct"] += 1
                if r.get("minimized"):
                    e["minimized"] += 1
                    e["confirmed"] += bool(r["minimized"].get("confirmed"))
    return out


def _decade_key(k):
    return (1, 0) if k == "-" else (0, int(k[2:]))


def render(summary):
    cols = list(CLASSES)
    head = "%-14s %-8s %5s " % ("mesher", "", "n") + " ".join("%10s" % c for c in cols) + "   bad%"
    lines = []
    for title, key, order in (("by mode", "by_mode", None), ("by decade of E", "by_decade", _decade_key),
                              ("total", "total", None)):
        lines.append("== %s" % title)
        lines.append(head)
        for m in summary["meshers"]:
            rows = summary[key].get(m, {})
            for k in sorted(rows, key=order) if order else sorted(rows):
                r = rows[k]
                lines.append("%-14s %-8s %5d " % (m, k, r["n"]) + " ".join("%10d" % r[c] for c in cols)
                             + "  %5.1f" % (100 * r["bad_rate"]))
    errs = summary.get("errors", {})
    if errs:
        keys = ("base-invalid", "rejected", "failed", "unsorted", "distinct", "minimized", "confirmed")
        lines.append("== clean errors (base-invalid: the base is refused too; distinct: one reproducer each, "
                     "under failures/)")
        lines.append("%-14s " % "mesher" + " ".join("%12s" % k for k in keys))
        for m in summary["meshers"]:
            if m in errs:
                lines.append("%-14s " % m + " ".join("%12d" % errs[m][k] for k in keys))
    if summary["perturb_errors"]:
        lines.append("(%d cases where cdt3 perturb refused the input)" % summary["perturb_errors"])
    return "\n".join(lines)
