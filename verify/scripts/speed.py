#!/usr/bin/python3
"""Speed of cdt3-verify against the mesher that built the mesh (issue 4, item 7).

Generates N uniform random points in the unit cube (seeded; N = 160000 gives
about 1.07M tets), builds their Delaunay tetrahedralization with cdt3
(`cdt3 mesh`, when its Delaunay phase works) and with TetGen (`tetgen -Q`),
verifies each output in --hull mode, and prints the times and the ratios
verify time / build time (wall clock, and CPU = user + sys), best of --repeat
runs. The targets: within 1.0 x cdt3's build time for cdt3's mesh (it carries
cdt3's claims), within 3 x for TetGen's. Times are noisy
on a shared machine: the ratios of one run are what counts.

usage: speed.py --verify BIN [--cdt3 BIN] [--points N] [--repeat K] [--work DIR]
                [--threads LIST] [--baseline BIN]
--threads: the verifier's thread counts to time (default "1,2"; its output does
not depend on them). --baseline: another cdt3-verify to time the same way (for
before/after figures in one run).
exit 0 when every run worked (whatever the ratio), 1 when a run failed.
"""
import os
import random
import resource
import shutil
import subprocess
import sys
import time


def timed(cmd, cwd):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       stdin=subprocess.DEVNULL)
    wall = time.monotonic() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return p.returncode, wall, cpu, p.stdout.decode("utf-8", "replace")


def best(cmd, cwd, k):
    runs = []
    for _ in range(k):
        rc, wall, cpu, out = timed(cmd, cwd)
        if rc != 0:
            return rc, None, None, out
        runs.append((wall, cpu))
    return 0, min(w for w, _ in runs), min(c for _, c in runs), out


def main():
    a = sys.argv[1:]
    opt = {"--verify": None, "--cdt3": None, "--points": "160000", "--repeat": "1",
           "--work": "/tmp/cdt3-verify-speed", "--threads": "1,2", "--baseline": None}
    i = 0
    while i < len(a):
        if a[i] in opt and i + 1 < len(a):
            opt[a[i]] = a[i + 1]
            i += 2
        else:
            print(__doc__)
            return 2
    if not opt["--verify"]:
        print(__doc__)
        return 2
    verify = os.path.abspath(opt["--verify"])
    n, k, work = int(opt["--points"]), int(opt["--repeat"]), opt["--work"]
    os.makedirs(work, exist_ok=True)
    rnd = random.Random(1)
    with open(os.path.join(work, "pts.node"), "w") as f:
        f.write("%d 3 0 0\n" % n)
        for j in range(n):
            f.write("%d %.17g %.17g %.17g\n" % (j + 1, rnd.random(), rnd.random(), rnd.random()))
    ok = True
    rows = []
    builders = []
    if opt["--cdt3"]:
        builders.append(("cdt3", [os.path.abspath(opt["--cdt3"]), "mesh", "pts.node", "-o",
                                  "cdt3out", "-q"], "cdt3out"))
    if shutil.which("tetgen"):
        builders.append(("tetgen", ["tetgen", "-Q", "pts.node"], "pts.1"))
    verifiers = [("verify -t%s" % t, [verify, "--threads", t]) for t in opt["--threads"].split(",")]
    if opt["--baseline"]:
        verifiers.append(("baseline", [os.path.abspath(opt["--baseline"])]))
    for name, cmd, prefix in builders:
        rc, bw, bc, out = best(cmd, work, k)
        if rc != 0:
            print("%s: build failed (exit %d): %s" % (name, rc, out.strip()[-200:]))
            continue
        with open(os.path.join(work, prefix + ".ele")) as f:
            ntets = int(f.readline().split()[0])
        for vname, vcmd in verifiers:
            rc, vw, vc, out = best(vcmd + ["--hull", "-q", "--plc", "pts.node", prefix], work, k)
            if rc != 0:
                print("%s, %s: verification failed (exit %d): %s" % (name, vname, rc, out.strip()[-400:]))
                ok = False
                continue
            rows.append((name, vname, ntets, bw, bc, vw, vc))
    print("points=%d repeat=%d (best of)" % (n, k))
    print()
    print("| mesher | verifier | tets | build wall s | build cpu s | verify wall s | verify cpu s | ratio wall | ratio cpu |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, vname, ntets, bw, bc, vw, vc in rows:
        print("| %s | %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |" % (
            name, vname, ntets, bw, bc, vw, vc, vw / bw, vc / bc if bc > 0 else float("nan")))
    if not rows:
        print("no mesher ran")
        return 1
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
