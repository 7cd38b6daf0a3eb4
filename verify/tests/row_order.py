#!/usr/bin/python3
"""row_order.py -- the verdict depends on the mesh, never on the order of its
rows, nor on whether the mesher's claims are used.

For at least --count meshes (cdt3's and TetGen 1.5 -pO0 outputs of the valid
generated PLCs of corpora/generate, of examples/ and two generated surfaces,
then of the team corpora when $CDT3_CORPORA is set): the verifier's per-check results (PASS/FAIL/SKIP of
V T S F D N R) on the mesh as written must equal those on the same mesh with
its .ele and .face rows shuffled (and each row's vertices rotated by an even
permutation), for two seeds; for cdt3's meshes also with --ignore-claims (the
search for foreign meshes) on the original and on a shuffled copy. Every
cdt3 mesh must be certified both ways.

usage: row_order.py --bin DIR [--count N] [--work DIR] [-v]
exit 0 when every verdict agrees, 1 otherwise, 77 when a tool is missing.
"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import meshset as ms  # noqa: E402
import tgmesh as tg  # noqa: E402


def results(verify, plc, prefix, extra):
    r = subprocess.run([verify, "--plc", plc, prefix] + extra, capture_output=True, text=True)
    st = dict(re.findall(r"^([VTSFDNR]) (PASS|FAIL|SKIP)", r.stdout, re.M))
    return r.returncode, "".join(c + st.get(c, "?")[0] for c in "VTSFDNR")


def main():
    st = ms.start("cdt3-order.", count=100)
    if not st:
        return 77
    a, (cdt3, verify, tetgen), work = st
    # the repository's own examples and two generated surfaces (a bumpy
    # icosphere; a UV sphere repeating its poles), there without the team
    # corpora too
    inputs = ms.inputs(work, (("bumpy_2.off", ["bumpy", "2"]), ("uv_16x8.off", ["uv", "16", "8"])))
    meshes, bad, nmesh = 0, 0, 0
    for k, plc in enumerate(inputs):
        if meshes >= a.count:
            break
        runs = ms.meshes(cdt3, tetgen, plc, os.path.join(work, "m%03d" % k))
        for mesher, p, prefix, extra in runs:
            meshes += 1
            m = tg.Mesh.read(prefix)
            want_rc, want = results(verify, p, prefix, extra)
            got = []
            for seed in (1, 2):
                sp = "%s_s%d" % (prefix, seed)
                m.shuffle(seed).write(sp)
                got.append(("shuffled %d" % seed, results(verify, p, sp, extra)))
            if mesher == "cdt3":
                got.append(("search", results(verify, p, prefix, extra + ["--ignore-claims"])))
                got.append(("search shuffled", results(verify, p, prefix + "_s1",
                                                      extra + ["--ignore-claims"])))
            diff = [(t, g) for t, g in got if g != (want_rc, want)]
            if mesher == "cdt3" and want_rc != 0:
                diff.append(("claims", (want_rc, want)))
            nmesh += 1
            if diff:
                bad += 1
                print("FAIL %s %s: %s %s; %s" % (mesher, os.path.basename(p), want_rc, want,
                                              "; ".join("%s: %s %s" % (t, g[0], g[1]) for t, g in diff)))
            elif a.v:
                print("ok   %s %s: %s %s" % (mesher, os.path.basename(plc), want_rc, want))
    print("row_order: %d meshes, %d whose verdict changed with the row order or the claims"
          % (nmesh, bad))
    if not a.work:
        shutil.rmtree(work, ignore_errors=True)
    if nmesh < a.count:
        print("FAIL: only %d meshes (want %d)" % (nmesh, a.count))
        return 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
