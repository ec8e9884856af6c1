"""Running a LAMMPS deck and reading what it prints."""
import os
import re
import subprocess
import sys

from .common import DECKS


def lammps(deck, variables, lmp, tmp):
    """Runs a deck once (cwd tmp); returns (sum of its Loop times, log text)."""
    log = os.path.join(tmp, "log.lammps")
    args = [lmp, "-in", os.path.join(DECKS, deck), "-log", log, "-screen", "none", "-nocite"]
    for k, v in variables.items():
        args += ["-var", k, str(v)]
    res = subprocess.run(args, cwd=tmp, timeout=3600, capture_output=True, text=True)
    text = open(log).read() if os.path.exists(log) else ""
    if res.returncode != 0 or re.search(r"^ERROR", text, re.M):
        sys.exit("LAMMPS failed: %s\n%s\n%s" % (" ".join(args), text[-2000:], res.stderr[-2000:]))
    loops = [float(x) for x in re.findall(r"Loop time of (\S+)", text)]
    return sum(loops), text


def measure(deck, variables, opts, tmp):
    """One run with output (returns its rows and log), then opts.repeat timing runs without."""
    out = os.path.join(tmp, "rows.txt")
    _, text = lammps(deck, dict(variables, out=out, record=1), opts.lmp, tmp)
    rows = [[float(x) for x in l.split()] for l in open(out) if l.strip() and l[0] != "#"]
    best = None
    for _ in range(opts.repeat):
        t, _ = lammps(deck, dict(variables, out="none", record=0), opts.lmp, tmp)
        best = t if best is None else min(best, t)
    return rows, text, best


def result(text, pattern):
    """The numbers of the first log line matching pattern; exits if the deck did not print
    it (a changed deck must not give a page of wrong numbers)."""
    m = re.search("^" + pattern, text, re.M)
    if not m:
        sys.exit("not found in the log: " + pattern)
    return [float(g) for g in m.groups()]
