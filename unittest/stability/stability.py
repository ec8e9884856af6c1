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

# the packings of the timestep validation (docs/stability.md): the three (a bonded
# monodisperse hexagonal packing, an unbonded one with a large disc, a bonded one with radius
# ratio 1:10) and the dashpots' extremes
THRESHOLD_PACKINGS = [
    ("bonded monodisperse hexagonal patch (zeta 0.1)", {}),
    ("bonded, one disc 10 times larger (zeta 0.1)", {"ratio": "10"}),
    ("unbonded (T = 0), one disc 4 times larger, undamped", {"T": "0", "ratio": "4", "zeta": "0"}),
    ("unbonded (T = 0), one disc 4 times larger (zeta 0.1)", {"T": "0", "ratio": "4"}),
    ("unbonded (T = 0) monodisperse (zeta 0.1)", {"T": "0"}),
    ("bonded monodisperse, undamped", {"zeta": "0"}),
    ("bonded monodisperse, critical dashpots (zeta 1)", {"zeta": "1"}),
]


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


def threshold(variables, lo=0.2, hi=8.0, steps="3000"):
    """The fraction of the estimate at which the patch diverges (bisection in log dt): its energy
    grows within 3000 steps by more than ten times the vibration's kinetic energy at the start.
    (The stored energy of the bonds' formation is far larger than that of small vibrations; a
    growth measured against it would take an unstable mode many more steps to show.)"""
    def diverges(frac):
        v = dict(variables, frac=repr(frac), steps=steps)
        args = [LMP, "-in", PATCH, "-log", "none", "-nocite", "-echo", "none"]
        for k, x in v.items():
            args += ["-var", k, x]
        with tempfile.TemporaryDirectory() as tmp:
            p = subprocess.run(args, cwd=tmp, capture_output=True, text=True, timeout=600)
        text = p.stdout + p.stderr
        m = re.search(r"RESULT e0 (\S+) e1 (\S+)", text)
        first = None    # the first thermo row of the run: step ke pe c_rot v_etot ...
        for line in text.split("Step ")[-1].splitlines()[1:]:
            w = line.split()
            if len(w) >= 5 and w[0].isdigit():
                first = [float(x) for x in w[:5]]
                break
        if not m or first is None:
            return True
        e0, e1 = float(m.group(1)), float(m.group(2))
        vibration = first[1] + 1.25 * first[3]
        return not (math.isfinite(e1) and e1 - e0 <= 10 * vibration)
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
    speeds = ("0.05", "0.005", "0.00005")
    th = ["| packing | diverges at (x the estimate), vibrations 0.05 m/s | 0.005 m/s | 5e-5 m/s |",
          "| --- | --- | --- | --- |"]
    measured = []    # (packing, speed, threshold or None below 0.2 or inf above 8)
    for label, v in THRESHOLD_PACKINGS:
        cells = []
        for speed in speeds:
            t = threshold(dict(v, speed=speed))
            measured.append((label, speed, t))
            cells.append("below 0.2" if t is None else ("above 8" if t == math.inf else f"{t:.2f}"))
        th.append(f"| {label} | " + " | ".join(cells) + " |")
        print(th[-1], flush=True)
    safe = all(t is not None for _, _, t in measured)
    lowest = min((t for _, _, t in measured if t is not None), default=math.nan)
    loose = [f"{p} at {sp} m/s ({t:.2f})" for p, sp, t in measured
             if t is not None and round(t, 2) > 1.5]
    summary = (f"Reading it: the lowest threshold is {lowest:.2f}, so the estimate is safe on "
               f"every packing and vibration here" if safe and lowest >= 1 else
               "Reading it: the estimate is NOT safe everywhere") + (
        "; it is within 1.5 everywhere." if not loose else
        f"; it is within 1.5 except for {len(loose)} of the {len(measured)} cells: " +
        "; ".join(loose) + ".")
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

The fraction of `compute pair` entry 6 (taken after setup) at which the patch diverges: its energy
grows within 3000 steps by more than ten times the kinetic energy of the vibration it started
with (bisection in log dt). The vibrations are random velocities up to 0.05 m/s (the suite's own,
about ten formation overlaps), 0.005 m/s (about one) and 5e-5 m/s (a hundredth: the contacts
as at rest). The estimate is safe where the threshold is at least 1, and useful where it is at
most 1.5.

{chr(10).join(th)}

{summary}

How the estimate is built (docs/model.md, `src/core/stable_timestep.h`): Gershgorin's bound on
the rows of the assembly's mass-scaled stiffness matrix K and dashpot matrix C, disc by disc,
with velocity Verlet's condition dt^2 K + 2 dt C <= 4 (the dashpots read from the half-step
velocity); every contact's stiffness is that of the overlap its present relative normal speed
would carry it to if it ran into that contact alone, shortened as a damped oscillator's peak is.

Against the exact limit: on the linearised periodic hexagonal patch, the largest dt at which the
scheme's amplification matrix has no eigenvalue beyond 1 is 1.200 (undamped), 1.308 (zeta 0.1),
1.435 (zeta 1) and 1.440 (zeta 5) times the estimate (`bench/timestep_patch.py`, a dense
computation; unit test `StableTimestep.OnAHexagonalPatchTheEstimateIsSafeAndWithinOneAndAHalf`
runs the scheme on it: bounded at the estimate, diverging at 1.5 times it, for zeta 0, 0.1, 1
and 5). The bonded packings' column at 5e-5 m/s measures the same ratios through LAMMPS.

Where it is above 1.5:
- **Under vibrations** (the 0.05 and 0.005 m/s columns, with dashpots or without bonds): the
  reach of each contact assumes it takes the whole relative kinetic energy of its two discs; in
  a packing that energy is shared, so the bound is cautious there. Without the reach (Gershgorin's
  rows alone, session 6, branch `tight-timestep`) the undamped bonded patch diverged at 0.82 of
  the bound under 0.05 m/s vibrations, because contacts stiffen when pressed further (their
  regions widen): the reach is what makes it safe there.
- **Unbonded with dashpots and a disc 4 times larger, at rest**: the monodisperse unbonded patch
  gives the bonded ratios (the row above it), so it is the large disc, not the lack of bonds. The
  law's dashpots take the mean mass of the pair, so the contacts of a small disc with the large
  one are damped as if the small disc were 8.5 times heavier; Gershgorin's row of such a disc
  combines that damping with the lattice's highest stiffness, which no single mode has. It is
  safe, and cautious there.

Before this estimate (the per-disc sum of each contact's two-body eigenvalue, with the largest
pair damping ratio), the thresholds at 5e-5 m/s, measured with a tenfold growth of the whole
energy as the criterion, were 1.19 (bonded), 1.19 (one disc 10 times larger), 1.91 (unbonded,
undamped), 1.66 (unbonded, zeta 0.1) and 1.65 (bonded, undamped), and 0.68 with critical
dashpots: unsafe, because a disc's dashpots add up over its contacts as its springs do, and that
estimate took only the largest pair damping ratio.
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
