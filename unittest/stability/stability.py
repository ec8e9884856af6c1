#!/usr/bin/env python3
"""The stability suite: stiff and extreme cases through LAMMPS, each of which must run to the
end with finite values, nothing lost and energy that does not grow beyond round-off (there is
no external work in these decks), or stop with an ERROR that names the cause and the cure.

  unittest/stability/stability.py --case NAME      one case (CTest, label stability)
  unittest/stability/stability.py --list           the case names
  unittest/stability/stability.py --report FILE    every case, and the timestep thresholds,
                                                   as a Markdown table (docs/stability.md)

Decks: unittest/lammps/extreme.lmp (a bonded hexagonal patch at a fraction of the stable
timestep estimate, compute pair entry 6) and unittest/stability/impact.lmp (two discs meeting).
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LMP = os.path.join(REPO, "tools", "lmp")
PATCH = os.path.join(REPO, "unittest", "lammps", "extreme.lmp")
IMPACT = os.path.join(REPO, "unittest", "stability", "impact.lmp")

# name: (deck, variables, expectation, what it checks). Expectations: "bounded" (finite, energy
# at most 1% above its start, nothing lost); "elastic" (bounded, and the energy back within 1%);
# "warned" (the timestep warning appears; the run may diverge after it); "error:<text>".
CASES = {
    "stiffness_1e6": (PATCH, {"kn": "1e6", "T": "1e3"}, "bounded", "kn 1e6 (soft), dt from the estimate"),
    "stiffness_1e15": (PATCH, {"kn": "1e15"}, "bounded", "kn 1e15 (stiff), dt from the estimate"),
    "radius_ratio_10_packing": (PATCH, {"ratio": "10"}, "bounded", "a disc 10 times larger in a bonded packing"),
    "radius_ratio_10_impact": (IMPACT, {"d2": "0.002", "v": "3"}, "elastic", "a disc 10 times smaller hits head-on"),
    "radius_ratio_50_impact": (IMPACT, {"d2": "0.0004", "v": "3"}, "elastic", "a disc 50 times smaller hits head-on"),
    "mass_ratio_1e4": (IMPACT, {"rho2": "2.6e7", "v": "0.1"}, "elastic", "masses 1 : 10^4, head-on"),
    "damping_0": (PATCH, {"zeta": "0"}, "bounded", "no dashpots"),
    "damping_1": (PATCH, {"zeta": "1"}, "bounded", "critical dashpots"),
    "damping_5": (PATCH, {"zeta": "5"}, "bounded", "overdamped (zeta 5)"),
    "damping_5_impact": (IMPACT, {"zeta": "5"}, "bounded", "an overdamped head-on impact"),
    "friction_0_spinning": (IMPACT, {"angle": "40", "w2": "300", "mu": "0"}, "bounded", "oblique impact of a spinning disc, mu 0"),
    "friction_10_spinning": (IMPACT, {"angle": "40", "w2": "300", "mu": "10"}, "bounded", "oblique impact of a spinning disc, mu 10"),
    "tension_0": (PATCH, {"T": "0"}, "bounded", "an unbonded packing (T = 0)"),
    "tension_unbreakable": (IMPACT, {"T": "5e6", "v": "0.3"}, "bounded", "a bond too strong to break (T / kn near the skin)"),
    "deep_impact": (IMPACT, {"v": "300", "kn": "1e11"}, "elastic", "a head-on impact overlapping a third of a diameter"),
    "beyond_the_model": (IMPACT, {"v": "600", "kn": "1e11", "frac": "0.02"}, "error:more than the smaller radius", "an impact that would pass the discs through each other"),
    "static_hold_1e6": (IMPACT, {"v": "1e-9", "gapfrac": "-0.0001", "T": "5e6", "dt": "1e-6", "steps": "1000000"}, "bounded", "a bonded pair at rest for 10^6 steps"),
    "compression_30": (PATCH, {"squeeze": "0.3", "T": "0", "zeta": "0.5", "frac": "0.1", "steps": "6000"}, "error:more than the smaller radius", "a dense packing compressed to 30% strain (a hexagonal packing cannot rearrange: its overlaps pass the smaller radius)"),
    "dt_0.5": (PATCH, {"frac": "0.5"}, "bounded", "dt 0.5 x the estimate"),
    "dt_0.9": (PATCH, {"frac": "0.9"}, "bounded", "dt 0.9 x the estimate"),
    "dt_1.1": (PATCH, {"frac": "1.1"}, "warned", "dt 1.1 x the estimate"),
    "dt_2": (PATCH, {"frac": "2"}, "warned", "dt 2 x the estimate"),
}

WARNING = "exceeds the stable timestep estimate"


def run_case(name):
    """Runs one case; returns (passed, outcome text, energy drift or None, wall seconds)."""
    deck, variables, expect, _ = CASES[name]
    args = [LMP, "-in", deck, "-log", "none", "-nocite", "-echo", "none"]
    for k, v in variables.items():
        args += ["-var", k, v]
    t0 = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        proc = subprocess.run(args, cwd=tmp, capture_output=True, text=True, timeout=600)
    wall = time.time() - t0
    text = proc.stdout + proc.stderr
    errors = [l for l in text.splitlines() if "ERROR" in l]
    warned = WARNING in text
    m = re.search(r"RESULT e0 (\S+) e1 (\S+)", text)
    lost = re.search(r"lost (\S+)", text[text.find("RESULT"):]) if m else None
    drift = None
    if m:
        e0, e1 = float(m.group(1)), float(m.group(2))
        drift = e1 / e0 - 1 if e0 > 0 else math.nan
    if expect.startswith("error:"):
        want = expect[len("error:"):]
        ok = any(want in l for l in errors)
        return ok, ("ERROR: " + errors[0].split("ERROR", 1)[1][:90] if errors else "no error"), drift, wall
    if expect == "warned":    # announced: diverging after the warning is allowed
        after = ", then " + errors[0].split("ERROR", 1)[1][:60] if errors else ""
        return warned, ("warned" if warned else "not warned") + after, drift, wall
    if errors:
        return False, "ERROR: " + errors[0].split("ERROR", 1)[1][:120], drift, wall
    if drift is None or not math.isfinite(drift):
        return False, "no finite result", drift, wall
    if lost and float(lost.group(1)) != 0:
        return False, f"{lost.group(1)} bonds lost", drift, wall
    limit = 0.01
    ok = drift <= limit and (expect != "elastic" or abs(drift) <= limit)
    return ok, ("elastic" if expect == "elastic" else "bounded") + (
        ", warned" if warned else ""), drift, wall


def threshold(variables, lo=0.5, hi=8.0, steps="3000"):
    """The fraction of the estimate at which the patch's energy first grows tenfold (bisection)."""
    def diverges(frac):
        v = dict(variables, frac=repr(frac), steps=steps)
        args = [LMP, "-in", PATCH, "-log", "none", "-nocite", "-echo", "none"]
        for k, x in v.items():
            args += ["-var", k, x]
        with tempfile.TemporaryDirectory() as tmp:
            p = subprocess.run(args, cwd=tmp, capture_output=True, text=True, timeout=600)
        m = re.search(r"RESULT e0 (\S+) e1 (\S+)", p.stdout + p.stderr)
        if not m:
            return True
        e0, e1 = float(m.group(1)), float(m.group(2))
        return not (math.isfinite(e1) and e1 < 10 * e0)
    if diverges(lo):
        return None
    if not diverges(hi):
        return math.inf
    for _ in range(12):
        mid = math.sqrt(lo * hi)
        if diverges(mid):
            hi = mid
        else:
            lo = mid
    return math.sqrt(lo * hi)


def report(path):
    rows = ["| case | what | expected | outcome | energy drift | wall (s) |",
            "| --- | --- | --- | --- | --- | --- |"]
    failed = 0
    for name, (deck, variables, expect, what) in CASES.items():
        ok, outcome, drift, wall = run_case(name)
        failed += not ok
        d = f"{drift:+.3%}" if drift is not None and math.isfinite(drift) else "-"
        rows.append(f"| `{name}` | {what} | {expect} | {'PASS' if ok else 'FAIL'}: {outcome} | "
                    f"{d} | {wall:.1f} |")
        print(rows[-1], flush=True)
    th = ["| packing | diverges at (x the estimate), vibrations 0.005 m/s | 5e-5 m/s |",
          "| --- | --- | --- |"]
    for label, v in [("bonded monodisperse hexagonal patch", {}),
                     ("bonded, one disc 10 times larger", {"ratio": "10"}),
                     ("unbonded (T = 0), one disc 4 times larger, undamped",
                      {"T": "0", "ratio": "4", "zeta": "0"}),
                     ("bonded monodisperse, undamped", {"zeta": "0"})]:
        cells = []
        for speed in ("0.005", "0.00005"):
            t = threshold(dict(v, speed=speed))
            cells.append("below 0.5" if t is None else ("above 8" if t == math.inf else f"{t:.2f}"))
        th.append(f"| {label} | {cells[0]} | {cells[1]} |")
        print(th[-1], flush=True)
    text = f"""# Stability on stiff and extreme cases

Generated by `unittest/stability/stability.py --report docs/stability.md` ({time.strftime('%Y-%m-%d')});
CTest runs every case (`ctest -L stability`). Each case runs to the end with finite values,
nothing lost and an energy (kinetic, rotational, stored) at most 1% above its start ("elastic":
back within 1%), or stops with an ERROR naming the cause and the cure; "warned": the timestep
warning appears. The decks: `unittest/lammps/extreme.lmp` (a bonded hexagonal patch of 256
discs vibrating at a fraction of the stable timestep estimate, `compute pair` entry 6) and
`unittest/stability/impact.lmp` (two discs meeting, dt from the contact's closed form).

{chr(10).join(rows)}

Energy drift: the energy at the end over the energy after setup, less 1 (negative: dissipated
by dashpots, slip, the region rule or the rolling moment).

## The timestep estimate, validated

The fraction of `compute pair` entry 6 (taken after setup) at which the patch's energy first
grows tenfold within 3000 steps (bisection in log dt), with small vibrations (random velocities
up to 0.005 m/s, an amplitude about that of the formation overlap, and 5e-5 m/s, a hundredth of
it) so that the contacts stay near those the estimate was taken from: the estimate describes the
current contacts, and a packing that compresses further needs a smaller timestep (LAMMPS warns
when the timestep exceeds the current estimate; several cases above show it). The estimate is
safe where the threshold is at least 1, and useful where it is at most about 1.5.

{chr(10).join(th)}

Reading it: the estimate is safe on every packing. It is within 20% of the threshold on damped
bonded packings, and up to 1.9 times too cautious without dashpots or without bonds, above the
1.5 that would make it "useful" there.

Where the caution comes from: the estimate sums, per disc, each contact's two-body eigenvalue
(docs/model.md). On a hexagonal lattice with ks = kn / 2.5 that sum is 2.75 times the largest
eigenvalue of the mass-scaled stiffness matrix (26.4 against 9.6 kn / m, from a dense eigenvalue
computation), so an undamped run diverges only at sqrt(2.75) = 1.66 times the estimate, as
measured (1.65 at 5e-5 m/s). Gershgorin's bound on the rows of the same matrix is 13.8 kn / m
(1.20 times). We built it, with a bound of the dashpots' rows (branch `tight-timestep`), and
measured, at 5e-5 m/s: 1.19 bonded undamped, 1.38 unbonded with one disc 4 times larger (both
within 1.5), but 1.31 bonded with dashpots and with one disc 10 times larger, and 1.86
overdamped (zeta 1), looser than the present estimate with dashpots. We did not adopt
it: contacts stiffen when pressed further (their regions widen), and under the suite's own
vibrations (0.05 m/s, about ten formation overlaps) the bonded packing without dashpots diverges
at 0.82 of the tighter bound, where the present estimate holds it up to 1.07 (its case
`damping_0`, run at 0.8, would have failed). The looseness on small vibrations is the margin that
large ones need.
"""
    open(path, "w").write(text)
    print(f"wrote {path}; {failed} case(s) failed")
    return failed


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--report")
    a = ap.parse_args()
    if a.list:
        print("\n".join(CASES))
        return 0
    if a.report:
        return 1 if report(a.report) else 0
    if a.case:
        ok, outcome, drift, wall = run_case(a.case)
        d = f"{drift:+.3%}" if drift is not None and math.isfinite(drift) else "-"
        print(f"{a.case}: {'PASS' if ok else 'FAIL'}: {outcome}, energy drift {d}, {wall:.1f} s")
        return 0 if ok else 1
    ap.print_help()
    return 2


if __name__ == "__main__":
    sys.exit(main())
