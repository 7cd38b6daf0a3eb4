#!/usr/bin/python3
"""Speed of cdt3-verify against the mesher that built the mesh (issue 4, item 7).

Generates N uniform random points in the unit cube (seeded; N = 160000 gives
about 1.07M tets), builds their Delaunay tetrahedralization with cdt3
(`cdt3 mesh`, when its Delaunay phase works) and with TetGen (`tetgen -Q`),
verifies each output in --hull mode, and prints the times and the ratios
verify time / build time (wall clock, and CPU = user + sys), best of --repeat
runs, in rounds (one build, then every verifier once, so that a change of load
touches all alike). The targets: within 1.0 x cdt3's build time for cdt3's
mesh (it carries cdt3's claims), within 3 x TetGen's for TetGen's mesh. Times
are noisy on a shared machine: the ratios of one run are what counts.

usage: speed.py --verify BIN [--cdt3 BIN] [--points N] [--repeat K] [--work DIR]
                [--threads LIST] [--baseline BIN]
--threads: the verifier's thread counts to time (default "1,2"; its output does
not depend on them). --baseline: another cdt3-verify timed the same way, with
the same thread counts, in the same rounds (before/after figures in one run).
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
    if opt["--baseline"]:  # timed with the same thread counts
        verifiers += [("baseline -t%s" % t, [os.path.abspath(opt["--baseline"]), "--threads", t])
                      for t in opt["--threads"].split(",")]
    for name, cmd, prefix in builders:
        # rounds: one build, then every verifier once, so that a change of
        # the machine's load touches all of them alike; best of k per command
        bt, vt, failed, bfail = [], {v: [] for v, _ in verifiers}, {}, None
        for _ in range(k):
            rc, w, c, out = timed(cmd, work)
            if rc != 0:
                bfail = (rc, out)
                break
            bt.append((w, c))
            for vname, vcmd in verifiers:
                if vname in failed:
                    continue
                rc, w, c, out = timed(vcmd + ["--hull", "-q", "--plc", "pts.node", prefix], work)
                if rc != 0:
                    failed[vname] = (rc, out)
                else:
                    vt[vname].append((w, c))
        if bfail:
            print("%s: build failed (exit %d): %s" % (name, bfail[0], bfail[1].strip()[-200:]))
            continue
        with open(os.path.join(work, prefix + ".ele")) as f:
            ntets = int(f.readline().split()[0])
        bw, bc = min(w for w, _ in bt), min(c for _, c in bt)
        for vname, _ in verifiers:
            if vname in failed:
                rc, out = failed[vname]
                print("%s, %s: verification failed (exit %d): %s" % (name, vname, rc, out.strip()[-400:]))
                ok = False
                continue
            vw, vc = min(w for w, _ in vt[vname]), min(c for _, c in vt[vname])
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
