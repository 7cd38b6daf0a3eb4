"""meshers.py -- running a mesher on a PLC and classifying the outcome.

Classes (one per run):
  ok          exit 0 and cdt3-verify passed every check on the output
  error       a clean refusal: a documented exit code with a message
              (cdt3: 1-5 and a line on stderr; TetGen 1.5: its error exit, an
              uncaught `int` exception, i.e. SIGABRT after "terminate called
              after throwing an instance of 'int'")
  crash       a signal, or an undocumented exit code, or a documented one
              without a message, or exit 0 without the output files
  timeout     still running after the time limit (its process group is killed)
  invalid     exit 0, but cdt3-verify rejected the output (exit 1) or could
              not read it (exit 3); a cdt3 mesh of the convex hull (its stats
              say it kept the hull: no enclosed volume) is verified with --hull;
              TetGen's with --merge-angle 0.1 when cdt3-verify has it (TetGen
              -p merges facets within its own dihedral tolerance)
  unverified  exit 0, but no verifier verdict: cdt3-verify is absent or
              failed itself (exit 2, 4, a signal) -- never counted as ok
BAD = crash, timeout, invalid.

A custom mesher (--mesher-cmd NAME=CMD) is run as `CMD IN.poly PREFIX` and
follows cdt3's conventions: outputs PREFIX.node/.ele[/.face/.edge], exit codes
0-5 with a message on stderr for 1-5.
"""
import json
import os
import re
import shutil
import signal
import subprocess
import time

CLASSES = ("ok", "error", "crash", "timeout", "invalid", "unverified")
BAD = ("crash", "timeout", "invalid")
TETGEN_ERROR = "terminate called after throwing an instance of 'int'"


class Mesher:
    """name, and how to build its command for IN (absolute) and a work folder."""

    def __init__(self, name, kind, exe, extra=()):
        self.name, self.kind, self.exe, self.extra = name, kind, exe, list(extra)

    def command(self, inp, work):
        """(argv, cwd, prefix of the output files)."""
        if self.kind == "tetgen":
            local = os.path.join(work, "in.poly")
            if os.path.abspath(inp) != local:
                shutil.copyfile(inp, local)
            return [self.exe, "-pO0", "-Q", "in.poly"], work, os.path.join(work, "in.1")
        prefix = os.path.join(work, "out")
        if self.kind == "cdt3":
            return ([self.exe, "mesh", inp, "-o", prefix, "-q", "--stats", prefix + ".stats.json"]
                    + self.extra, work, prefix)
        return [self.exe, inp, prefix], work, prefix

    def reproduce(self, inp):
        """A shell command line that reruns this mesher on inp by hand."""
        if self.kind == "tetgen":
            return "%s -pO0 -Q %s" % (self.exe, inp)
        if self.kind == "cdt3":
            return " ".join([self.exe, "mesh", inp, "-o", inp[:-5] + ".out", "-q"] + self.extra)
        return "%s %s %s" % (self.exe, inp, inp[:-5] + ".out")

    def available(self):
        return bool(self.exe) and os.access(self.exe, os.X_OK)


def standard_meshers(bindir):
    tetgen = shutil.which("tetgen") or ""
    cdt3 = os.path.join(bindir, "cdt3")
    return {
        "cdt3-new": Mesher("cdt3-new", "cdt3", cdt3, ["--algo", "new"]),
        "cdt3-classic": Mesher("cdt3-classic", "cdt3", cdt3, ["--algo", "classic"]),
        "tetgen": Mesher("tetgen", "tetgen", tetgen),
    }


def _kill_group(p):
    try:
        os.killpg(p.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def run_limited(argv, cwd, timeout):
    """Runs argv in its own process group: (returncode or None on timeout,
    stdout+stderr text, seconds). The group is killed when the time is up,
    and when the fuzzer itself is interrupted (Ctrl-C, or SIGTERM turned into
    SystemExit by scripts/fuzz): its own session does not get the terminal's
    signal, and would run on alone."""
    t0 = time.monotonic()
    p = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
        rc = p.returncode
    except subprocess.TimeoutExpired:
        _kill_group(p)
        out, _ = p.communicate()
        rc = None
    except BaseException:
        _kill_group(p)
        p.wait()
        raise
    return rc, out.decode("utf-8", "replace"), time.monotonic() - t0


def tail(text, n=3):
    lines = [l for l in text.strip().splitlines() if l.strip()]
    return " | ".join(lines[-n:])[:800]


def classify_exit(mesher, rc, out, prefix):
    """The class of a finished mesher run before verification ('ran' for a
    successful exit with output files)."""
    if rc is None:
        return "timeout", "killed after the time limit"
    if rc < 0:
        sig = -rc
        if mesher.kind == "tetgen" and sig == signal.SIGABRT and TETGEN_ERROR in out:
            return "error", "TetGen error exit"
        try:
            name = signal.Signals(sig).name
        except ValueError:
            name = "signal %d" % sig
        return "crash", name
    if rc == 0:
        if os.path.isfile(prefix + ".node") and os.path.isfile(prefix + ".ele"):
            return "ran", ""
        return "crash", "exit 0 without %s.node/.ele" % os.path.basename(prefix)
    if mesher.kind == "tetgen":
        return "crash", "exit %d" % rc
    if 1 <= rc <= 5:
        if out.strip():
            return "error", "exit %d" % rc
        return "crash", "exit %d without a message" % rc
    return "crash", "undocumented exit %d" % rc


def kept_hull(mesher, prefix):
    """cdt3 kept the convex hull's CDT (its facets enclose no volume, or there
    are none): its stats say so, and such a mesh is certified in the
    verifier's --hull mode (as cdt3-bench does). Other meshers carve."""
    if mesher.kind != "cdt3":
        return False
    try:
        with open(prefix + ".stats.json") as fh:
            st = json.load(fh)
    except (OSError, ValueError):
        return False
    return st.get("events", {}).get("carve.no_volume", 0) == 1 or st.get("facets_in", -1) == 0


_MERGE_ANGLE = {}


def merge_angle_ok(verifier):
    """cdt3-verify knows --merge-angle (TetGen's dihedral facet merging)."""
    if verifier not in _MERGE_ANGLE:
        try:
            r = subprocess.run([verifier, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30)
            _MERGE_ANGLE[verifier] = b"--merge-angle" in r.stdout
        except (OSError, subprocess.SubprocessError):
            _MERGE_ANGLE[verifier] = False
    return _MERGE_ANGLE[verifier]


def verify_argv(verifier, plc, prefix, hull, mesher=None):
    """The verifier's command line: --hull for a kept hull; for TetGen, whose
    -p merges adjacent facets within a dihedral angle tolerance of its own,
    --merge-angle 0.1 (as cdt3-bench does) when this verifier knows it."""
    extra = ["--hull"] if hull else []
    if mesher is not None and mesher.kind == "tetgen" and verifier and merge_angle_ok(verifier):
        extra += ["--merge-angle", "0.1"]
    return [verifier or "cdt3-verify", "--plc", plc, prefix] + extra


def verify(verifier, plc, prefix, timeout, hull=False, mesher=None):
    """(class, note) of the output at prefix against plc."""
    if not verifier or not os.access(verifier, os.X_OK):
        return "unverified", "no cdt3-verify"
    rc, out, _ = run_limited(verify_argv(verifier, plc, prefix, hull, mesher), os.path.dirname(prefix), timeout)
    if rc == 0:
        return "ok", "verified"
    if rc in (1, 3):
        return "invalid", "cdt3-verify exit %d: %s" % (rc, tail(out, 2))
    return "unverified", "cdt3-verify %s: %s" % ("timeout" if rc is None else "exit %s" % rc,
                                                 tail(out, 2))


def signature(res):
    """What must stay the same while a failing input is minimized: the class,
    and for a crash its signal or exit and the failed assertion (if one is
    printed), for an invalid output the checks that failed. Without it a
    minimizer drifts to a different failure of the same class."""
    sig = [res["cls"]]
    if res["cls"] == "crash":
        sig.append(res["note"])
        m = re.search(r"(\w+)\([^)]*\)[^`]*: Assertion `([^']*)' failed", res["output"])
        if m:
            sig.append("%s: %s" % (m.group(1), m.group(2)))
    elif res["cls"] == "invalid":
        m = re.search(r"failed ([A-Z,]+)", res["note"])
        sig.append(m.group(1) if m else res["note"][:40])
    elif res["cls"] == "error":
        sig += [res["note"], error_pattern(res)]
    return tuple(sig)


def error_pattern(res):
    """A clean error's message with its numbers and FILE:LINE prefix taken out:
    'facets # and # intersect (...)'. Two errors with one pattern are one
    failure (one reproducer); an error that changes its pattern while being
    minimized has become another failure."""
    lines = [l for l in res.get("output", "").split(" | ") if l.strip()]
    msg = lines[-1] if lines else ""
    msg = re.sub(r"^\S*?:\d+: ", "", msg.strip())
    msg = re.sub(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", "#", msg)
    return msg[:160]


def error_kind(res, base_res):
    """For a clean error of a mesher with cdt3's exit codes: 'base-invalid'
    when it refused the input as invalid (exit 3) and refuses the unperturbed
    base the same way (the right answer: the base itself is the reproducer);
    'rejected' for exit 3 on a perturbed input whose base it accepted; 'failed'
    for any other error (meshing failed, a limit). TetGen's errors: 'failed'."""
    if res["rc"] == 3 and base_res is not None and base_res["cls"] == "error" and base_res["rc"] == 3:
        return "base-invalid"
    return "rejected" if res["rc"] == 3 else "failed"


def run_case(mesher, inp, work, verifier, timeout):
    """Meshes inp in the (empty) folder work and classifies: a dict with cls,
    note, rc, seconds, the exact command line and the output tail."""
    os.makedirs(work, exist_ok=True)
    inp = os.path.abspath(inp)
    argv, cwd, prefix = mesher.command(inp, work)
    rc, out, secs = run_limited(argv, cwd, timeout)
    cls, note = classify_exit(mesher, rc, out, prefix)
    vcmd, hull = "", False
    if cls == "ran":
        vplc = os.path.join(work, "in.poly") if mesher.kind == "tetgen" else inp
        hull = kept_hull(mesher, prefix)
        cls, note = verify(verifier, vplc, prefix, timeout, hull, mesher)
        vcmd = " ".join(verify_argv(verifier, vplc, prefix, hull, mesher))
    return {"mesher": mesher.name, "cls": cls, "note": note, "rc": rc, "seconds": round(secs, 3),
            "command": " ".join(argv), "cwd": cwd, "verify_command": vcmd, "hull": hull,
            "output": tail(out)}
