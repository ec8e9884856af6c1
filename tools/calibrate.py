#!/usr/bin/env python3
"""Calibrate a planedem material (modulus form) to a target Young's modulus, Poisson ratio and
tensile strength, measured on the bonded strip of examples/tension.

  tools/calibrate.py --E 5e8 --nu 0.2 --strength 1e5 [--d 0.01] [--overlap-ratio 2e-4]
                     [--nx 40] [--ny 6] [--name rock] [--out rock.plane] [--report rock.md]

Step 1 starts from the closed forms of the regular triangular packing (docs/calibration.md):
  E = E_micro sqrt(2 delta0 / d) g(kratio) h,   g = 2 sqrt(3) (kratio + 1) / (3 kratio + 1)
  nu = (kratio - 1) / (3 kratio + 1)            (admissible: -1 < nu < 1/3)
  sigma_t = F_b / (a (3 kratio + 1) / (2 sqrt(3) (kratio + 1))) h,  F_b the pull-off force of
  one bond formed at the overlap delta0 (examples/python), h the strip's height factor.
Step 2 runs examples/tension/in.tension through tools/lmp: elastic runs (gauge modulus and
Poisson ratio; E_micro rescaled, kratio by secant on nu) until both are within --tol, then
pulls to failure (peak stress; secant on log T against log sigma) until the strength is, then
one elastic run of the final material to confirm. Output: a .plane file (the modulus line, the
LAMMPS header) and a Markdown report of every run.
"""
import argparse
import datetime
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "examples", "tension", "in.tension")
BRAZILIAN = os.path.join(ROOT, "examples", "brazilian", "in.brazilian")
SQ3 = math.sqrt(3.0)

# the tension deck's settings for sandstone.plane (E_micro 1e10, 10 mm discs, 40 x 6), from
# which the load time and the damping are scaled to the material and the size
REF_D, REF_EMACRO, REF_TLOAD, REF_GAMMA, REF_NX = 0.01, 2.7e8, 0.01, 20.0, 40


# ---------------------------------------------------------------- closed forms (step 1)
def g_lattice(kratio):
    """E / K_n of a triangular lattice of normal (K_n) and shear (K_s = K_n / kratio) springs."""
    return 2 * SQ3 * (kratio + 1) / (3 * kratio + 1)


def nu_lattice(kratio):
    return (kratio - 1) / (3 * kratio + 1)


def kratio_for_nu(nu):
    return (1 + nu) / (1 - 3 * nu)


def height_factor(ny, d, overlap):
    """The deck divides by H + d; a bulk lattice carries the stress over ny row spacings."""
    a = d - overlap / 3    # relaxed spacing: the bond settles at a third of its overlap
    row = a * SQ3 / 2
    return ny * row / ((ny - 1) * row + d)


def e_closed(e_micro, kratio, d, overlap, ny):
    return e_micro * math.sqrt(2 * overlap / d) * g_lattice(kratio) * height_factor(ny, d, overlap)


def bond_strength(e_micro, tension, d, overlap):
    """Peak pull-off force (N/m) of a bond between two discs of diameter d formed at overlap
    delta0 (examples/python/README.md): kn = E / d, kappa = 4 / d, D = T / kn."""
    kn, kappa = e_micro / d, 4.0 / d
    D = tension / kn
    if overlap < D / 2:    # a narrow bond: it breaks before the region shrinks to its best
        return kn * math.sqrt(2 * overlap / kappa) * (2 * D - 4 * overlap / 3)
    return 4.0 / 3.0 * tension * math.sqrt(tension / (kn * kappa))   # = 2/3 T d sqrt(T / E)


def strength_closed(e_micro, kratio, tension, d, overlap, ny):
    """Peak stress of the strip when its bonds along the pull reach F_b: in a uniform strain the
    bond along x carries a sigma (3 kratio + 1) / (2 sqrt(3) (kratio + 1)). An estimate: it
    ignores the load the softening bonds shed onto the diagonals, the grips, and dynamics."""
    a = d - overlap / 3
    per_bond = a * (3 * kratio + 1) / (2 * SQ3 * (kratio + 1))
    return bond_strength(e_micro, tension, d, overlap) / per_bond * height_factor(ny, d, overlap)


def tension_min(e_micro, d, overlap):
    """Below this tensile strength the relaxed bond (overlap delta0 / 3, edges at -2/3 kn delta0)
    loses its edges while the packing relaxes, and the modulus depends on T."""
    return 2.0 / 3.0 * e_micro / d * overlap


def tension_for_strength(target, e_micro, kratio, d, overlap, ny):
    """Inverts strength_closed (monotone in T) by bisection on log T."""
    lo, hi = 1e-6 * target, 1e6 * target
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        if strength_closed(e_micro, kratio, mid, d, overlap, ny) < target:
            lo = mid
        else:
            hi = mid
    return math.sqrt(lo * hi)


def dlog_strength(e_micro, kratio, tension, d, overlap, ny):
    s1 = strength_closed(e_micro, kratio, tension, d, overlap, ny)
    s2 = strength_closed(e_micro, kratio, tension * 1.01, d, overlap, ny)
    return math.log(s2 / s1) / math.log(1.01)


# ---------------------------------------------------------------- material files
def fmt(x):
    return f"{x:.6g}"


def plane_text(args, e_micro, kratio, tension, comments=()):
    """The .plane file: LAMMPS's header, comments, the modulus line and the steel lines that
    examples/tension and examples/brazilian name (no bond with steel)."""
    kn = e_micro / args.d
    date = datetime.date.today().isoformat()
    lines = [f"# DATE: {date} UNITS: si CONTRIBUTOR: tools/calibrate.py"]
    lines += [f"# {c}" for c in comments]
    lines.append(f"{args.name} {args.name} modulus {fmt(e_micro)} {fmt(kratio)} {fmt(args.zeta)} "
                 f"{fmt(args.zeta)} {fmt(args.mu)} {fmt(args.cohesion_ratio * tension)} "
                 f"tension {fmt(tension)}")
    lines.append("# steel parts of the examples (jaws, supports): no bond; kn of the disc contacts")
    lines.append("steel steel 1e13 4e12 0.1 0.1 0.3 0")
    lines.append(f"{args.name} steel {fmt(kn)} {fmt(kn / kratio)} 0.1 0.1 0.3 0")
    return "\n".join(lines) + "\n"


def rounded(x):
    return float(fmt(x))


# ---------------------------------------------------------------- the deck (step 2)
def deck_vars(args):
    """Scales the load time and the damping with the material and the size (the same number of
    steps and damping ratios as the sandstone deck)."""
    s = math.sqrt(args.E / REF_EMACRO)
    size = args.d / REF_D
    return {"nx": args.nx, "ny": args.ny, "d": args.d, "overlap": args.overlap_ratio * args.d,
            "ytop": args.d, "gamma": REF_GAMMA * size * s,
            "tload": REF_TLOAD * size / s * args.nx / REF_NX, "images": "no"}


def lmp_command(args):
    cmd = [args.lmp]
    if args.np > 1:
        cmd = ["mpirun", "-np", str(args.np), "--oversubscribe"] + cmd
    return ["timeout", str(args.timeout)] + cmd


def run_deck(args, tmp, plane_file, variables, tag, deck=DECK):
    log = os.path.join(tmp, f"log.{tag}.lammps")
    cmd = lmp_command(args) + ["-in", deck, "-log", log, "-screen", "none", "-echo", "none",
                               "-nocite"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    env = dict(os.environ)
    env.update({"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"})
    with open(os.path.join(tmp, "commands.txt"), "a") as fh:    # to rerun any of them
        fh.write(f"{tag}: (cd {tmp} && {' '.join(cmd)})\n")
    t0 = time.time()
    p = subprocess.run(cmd, cwd=tmp, env=env, capture_output=True, text=True)
    wall = time.time() - t0
    text = open(log).read() if os.path.exists(log) else ""
    if p.returncode != 0 or "ERROR" in text:
        err = [l for l in (text + p.stdout + p.stderr).splitlines() if "ERROR" in l]
        sys.exit(f"ERROR: LAMMPS failed on run {tag} (exit {p.returncode}): "
                 f"{err[0] if err else p.stderr[-500:]}\n  command: {' '.join(cmd)}")
    if deck == BRAZILIAN:
        m = re.search(r"RESULT brazilian: peak load (\S+) N/m, tensile strength 2P/\(pi D\) = "
                      r"(\S+) Pa, broken bonds (\S+), damaged discs (\S+), of which near the "
                      r"loaded diameter (\S+)", text)
        if not m:
            sys.exit(f"ERROR: run {tag}: the Brazilian deck printed no RESULT line")
        return {"load": float(m.group(1)), "strength": float(m.group(2)),
                "broken": float(m.group(3)), "damaged": float(m.group(4)),
                "axial": float(m.group(5))}, wall
    return parse_results(text, tag), wall


def parse_results(text, tag):
    out = {}
    m = re.search(r"RESULT tension: .*Young modulus (\S+) Pa, broken bonds (\S+)", text)
    g = re.search(r"RESULT tension gauge: .*Poisson ratio (\S+), Young modulus (\S+) Pa", text)
    p = re.search(r"RESULT tension peak: stress (\S+) Pa", text)
    if not (m and g and p):
        sys.exit(f"ERROR: run {tag}: the deck printed no RESULT lines (see its log)")
    out["E_grips"], out["broken"] = float(m.group(1)), float(m.group(2))
    out["nu"], out["E"] = float(g.group(1)), float(g.group(2))
    out["peak"] = float(p.group(1))
    out["stopped"] = "Fix halt condition" in text    # the stress fell below half its peak
    return out


class Calibration:
    def __init__(self, args, tmp):
        self.args, self.tmp = args, tmp
        self.runs = []
        self.base = deck_vars(args)

    def run(self, kind, e_micro, kratio, tension):
        a = self.args
        e_micro, kratio, tension = rounded(e_micro), rounded(kratio), rounded(tension)
        tag = f"{len(self.runs) + 1:02d}_{kind}"
        plane = os.path.join(self.tmp, f"{tag}.plane")
        with open(plane, "w") as fh:
            fh.write(plane_text(a, e_micro, kratio, tension))
        v = dict(self.base, plane=plane, material=a.name, kn=e_micro / a.d)
        eps_target = a.strength / a.E
        if kind == "elastic":
            v.update(strain=min(2e-5, 0.2 * eps_target), hold=6000, stop="no")
            v["tload"] = self.base["tload"] * v["strain"] / 2e-5
        else:    # pull to 3 x the target failure strain at twice the elastic run's rate
            strain = 3 * eps_target
            v.update(strain=strain, hold=0, stop="yes")
            v["tload"] = self.base["tload"] * strain / 2e-5 / 2
        if len(self.runs) >= a.max_runs:
            sys.exit(f"ERROR: no calibration within {a.max_runs} runs (--max-runs); see the "
                     f"runs so far:\n{self.table()}")
        res, wall = run_deck(a, self.tmp, plane, v, tag)
        res.update(kind=kind, e_micro=e_micro, kratio=kratio, tension=tension, wall=wall)
        self.runs.append(res)
        meas = (f"peak {res['peak']:.6g} Pa" if kind == "strength"
                else f"E {res['E']:.6g} Pa, nu {res['nu']:.5f}")
        print(f"run {len(self.runs):2d} {kind:8s} E_micro {e_micro:.6g} kratio {kratio:.6g} "
              f"T {tension:.6g}: {meas} ({wall:.1f} s)", flush=True)
        return res

    def table(self):
        rows = ["| run | kind | E_micro (Pa) | kratio | T (Pa) | E (Pa) | nu | peak stress (Pa) "
                "| broken bonds | wall (s) |", "|---|---|---|---|---|---|---|---|---|---|"]
        for i, r in enumerate(self.runs, 1):
            if r["kind"] == "strength":    # E and nu at its end mean nothing: it has failed
                e, nu, peak = "-", "-", f"{r['peak']:.6g}" + ("" if r["stopped"] else " (no drop)")
            else:
                e, nu, peak = f"{r['E']:.6g}", f"{r['nu']:.5f}", "-"
            rows.append(f"| {i} | {r['kind']} | {r['e_micro']:.6g} | {r['kratio']:.6g} | "
                        f"{r['tension']:.6g} | {e} | {nu} | {peak} | {r['broken']:.0f} | "
                        f"{r['wall']:.1f} |")
        return "\n".join(rows)


def brazilian(args, tmp, e_micro, kratio, tension, strip_strength):
    """One run of examples/brazilian with the calibrated material (a measurement, not a
    target: its peak load depends on the rank count, see its README). The jaws' speed scales
    with the wave speed, their travel with the strip's failure strain."""
    plane = os.path.join(tmp, "brazilian.plane")
    with open(plane, "w") as fh:
        fh.write(plane_text(args, rounded(e_micro), rounded(kratio), rounded(tension)))
    s = math.sqrt(args.E / REF_EMACRO)
    D = 20 * args.d
    v = {"plane": plane, "material": args.name, "d": args.d, "D": D,
         "overlap": args.overlap_ratio * args.d, "speed": 1e-3 * s, "gamma": 5 * args.d / REF_D * s,
         "maxtravel": 4 * strip_strength / args.E * D, "images": "no", "out": tmp}
    res, wall = run_deck(args, tmp, plane, v, "brazilian", deck=BRAZILIAN)
    res["wall"] = wall
    print(f"brazilian: peak load {res['load']:.6g} N/m, strength 2P/(pi D) {res['strength']:.6g} "
          f"Pa, {res['axial']:.0f} of {res['damaged']:.0f} damaged discs near the loaded diameter "
          f"({wall:.1f} s)", flush=True)
    return res


def rel(x, target):
    return x / target - 1


def secant(xs, ys, target):
    """Next x from the last two (x, y) points towards y = target (None if flat)."""
    (x0, y0), (x1, y1) = (xs[-2], ys[-2]), (xs[-1], ys[-1])
    if y1 == y0:
        return None
    return x1 + (target - y1) * (x1 - x0) / (y1 - y0)


def calibrate(args, cal):
    a = args
    overlap = a.overlap_ratio * a.d
    tol = a.tol
    # step 1: closed forms
    kr = kratio_for_nu(a.nu) if a.nu is not None else a.kratio
    em = a.E / e_closed(1.0, kr, a.d, overlap, a.ny)
    tt = tension_for_strength(a.strength, em, kr, a.d, overlap, a.ny)
    start = {"E_micro": em, "kratio": kr, "T": tt}
    tmin = tension_min(em, a.d, overlap)
    if tt < 1.1 * tmin:
        smin = strength_closed(em, kr, 1.1 * tmin, a.d, overlap, a.ny)
        cure = a.overlap_ratio * a.strength / smin
        sys.exit(f"ERROR: target strength {a.strength:g} Pa is below what bonds formed at overlap "
                 f"ratio {a.overlap_ratio:g} hold with E {a.E:g} Pa (about {smin:.3g} Pa): their "
                 f"edges break while the packing relaxes (T < 2/3 kn delta0). Use "
                 f"--overlap-ratio {cure:.2g} or below")
    print(f"closed forms: E_micro {em:.6g} Pa, kratio {kr:.6g}, T {tt:.6g} Pa", flush=True)
    for _ in range(3):    # elastic, strength, confirming elastic; again if the last one drifts
        # elastic: E_micro by the ratio (the response is linear in it), kratio by secant on nu
        xs, ys = [], []
        x = nu_lattice(kr)
        while True:
            r = cal.run("elastic", em, kr, tt)
            ok_e = abs(rel(r["E"], a.E)) <= tol
            ok_nu = a.nu is None or abs(r["nu"] - a.nu) <= tol * max(abs(a.nu), 0.05)
            if ok_e and ok_nu:
                break
            kr_old = kr
            if a.nu is not None and not ok_nu:
                xs.append(x)
                ys.append(r["nu"])
                nxt = secant(xs, ys, a.nu) if len(xs) > 1 else x + (a.nu - r["nu"])
                x = min(max(nxt if nxt is not None else x, -0.9), 1 / 3 - 1e-4)
                if x >= 1 / 3 - 1e-4 and r["nu"] < a.nu:
                    sys.exit(f"ERROR: Poisson ratio {a.nu:g} is beyond this packing's reach "
                             f"(a triangular lattice of springs: nu < 1/3; measured {r['nu']:.4f} "
                             f"at kratio {kr:g})")
                kr = kratio_for_nu(x)
            em = r["e_micro"] * a.E / r["E"] * g_lattice(kr_old) / g_lattice(kr)
        if tt < 1.1 * tension_min(em, a.d, overlap):
            sys.exit("ERROR: the calibrated E_micro needs a tensile strength below 1.1 x 2/3 kn "
                     "delta0 (bonds would break while the packing relaxes): use a smaller "
                     "--overlap-ratio")
        # strength: secant on log T against log peak, started with the closed form's slope
        lt, ls = [], []
        while True:
            r = cal.run("strength", em, kr, tt)
            if abs(rel(r["peak"], a.strength)) <= tol:
                break
            lt.append(math.log(r["tension"]))
            ls.append(math.log(r["peak"]))
            if len(lt) > 1:
                nxt = secant(lt, ls, math.log(a.strength))
            else:
                nxt = None
            if nxt is None:
                slope = dlog_strength(em, kr, r["tension"], a.d, overlap, a.ny)
                nxt = lt[-1] + (math.log(a.strength) - ls[-1]) / slope
            tt = max(math.exp(nxt), 1.1 * tension_min(em, a.d, overlap))
        # confirm the elastic values with the final strength
        r = cal.run("elastic", em, kr, tt)
        ok_nu = a.nu is None or abs(r["nu"] - a.nu) <= tol * max(abs(a.nu), 0.05)
        if abs(rel(r["E"], a.E)) <= tol and ok_nu:
            return start, (em, kr, tt), r
    sys.exit("ERROR: the elastic values drift with the strength: no calibration")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Method and limits: docs/calibration.md")
    ap.add_argument("--E", type=float, required=True, help="target Young's modulus (Pa)")
    ap.add_argument("--nu", type=float, help="target Poisson ratio (-1 < nu < 1/3); without it "
                    "kratio stays at --kratio")
    ap.add_argument("--strength", type=float, required=True,
                    help="target tensile strength: the strip's peak stress (Pa)")
    ap.add_argument("--kratio", type=float, default=2.5, help="kn / ks when --nu is not given")
    ap.add_argument("--d", type=float, default=0.01, help="disc diameter (m)")
    ap.add_argument("--overlap-ratio", type=float, default=2e-4,
                    help="formation overlap / d: the bonds' width (default 2e-4, the examples')")
    ap.add_argument("--nx", type=int, default=40, help="discs along the strip")
    ap.add_argument("--ny", type=int, default=6, help="rows of the strip")
    ap.add_argument("--mu", type=float, default=0.6, help="friction coefficient")
    ap.add_argument("--zeta", type=float, default=0.1, help="damping ratios zeta_n = zeta_s")
    ap.add_argument("--cohesion-ratio", type=float, default=3.0,
                    help="shear cohesion c = ratio x T (sandstone.plane: 3)")
    ap.add_argument("--name", default="rock", help="material name in the .plane file")
    ap.add_argument("--out", help="write the .plane file here")
    ap.add_argument("--report", help="write the Markdown report here")
    ap.add_argument("--tol", type=float, default=0.01, help="relative tolerance (default 0.01)")
    ap.add_argument("--max-runs", type=int, default=16)
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--timeout", type=int, default=600, help="seconds per LAMMPS run")
    ap.add_argument("--lmp", default=os.path.join(ROOT, "tools", "lmp"))
    ap.add_argument("--brazilian", action="store_true",
                    help="also run examples/brazilian once with the result and report its "
                    "strength (a measurement: it is rank dependent, not a target)")
    ap.add_argument("--keep", help="keep the runs' logs and material files in this folder")
    a = ap.parse_args()
    if a.nu is not None and not -1 < a.nu < 1 / 3:
        ap.error(f"--nu {a.nu:g}: a triangular packing of normal and shear springs reaches "
                 f"-1 < nu < 1/3 only (nu = (kratio - 1) / (3 kratio + 1))")
    if a.E <= 0 or a.strength <= 0 or a.d <= 0 or not 0 < a.overlap_ratio < 0.05:
        ap.error("--E, --strength, --d must be positive, 0 < --overlap-ratio < 0.05")

    t0 = time.time()
    tmp = os.path.abspath(a.keep) if a.keep else tempfile.mkdtemp(prefix="calibrate.")
    os.makedirs(tmp, exist_ok=True)
    cal = Calibration(a, tmp)
    braz = None
    try:
        start, (em, kr, tt), final = calibrate(a, cal)
        if a.brazilian:
            strip = [r for r in cal.runs if r["kind"] == "strength"][-1]["peak"]
            braz = brazilian(a, tmp, em, kr, tt, strip)
    finally:
        if not a.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    wall = time.time() - t0
    strength_run = [r for r in cal.runs if r["kind"] == "strength"][-1]
    reached = (f"E {final['E']:.6g} Pa ({rel(final['E'], a.E):+.2%}), "
               + (f"nu {final['nu']:.5f} ({final['nu'] - a.nu:+.4f}), " if a.nu is not None
                  else f"nu {final['nu']:.5f}, ")
               + f"strength {strength_run['peak']:.6g} Pa "
               f"({rel(strength_run['peak'], a.strength):+.2%})")
    targets = (f"E {a.E:g} Pa, " + (f"nu {a.nu:g}, " if a.nu is not None else "")
               + f"tensile strength {a.strength:g} Pa")
    setup = (f"examples/tension strip {a.nx} x {a.ny}, discs d = {a.d:g} m, formation overlap "
             f"{a.overlap_ratio:g} d, {a.np} rank(s)")
    comments = [f"calibrated by tools/calibrate.py on the {setup}",
                f"targets: {targets}", f"reached: {reached}",
                f"{len(cal.runs)} LAMMPS runs, {wall:.0f} s; the modulus form holds at any disc "
                f"size with the same overlap / d and packing (docs/calibration.md)"]
    if braz:
        brz = (f"Brazilian (examples/brazilian, D = 20 d, {a.np} rank(s)): peak load "
               f"{braz['load']:.6g} N/m, 2P/(pi D) = {braz['strength']:.6g} Pa, "
               f"{braz['axial']:.0f} of {braz['damaged']:.0f} damaged discs near the loaded "
               f"diameter, {braz['wall']:.1f} s")
        comments.insert(3, brz)
    text = plane_text(a, em, kr, tt, comments)
    line = [l for l in text.splitlines() if l.startswith(f"{a.name} {a.name} ")][0]
    print(f"plane line: {line}")
    print(f"reached: {reached}; {len(cal.runs)} runs, {wall:.1f} s")
    if a.out:
        with open(a.out, "w") as fh:
            fh.write(text)
        print(f"wrote {a.out}")
    if a.report:
        with open(a.report, "w") as fh:
            fh.write(f"# Calibration of `{a.name}`\n\n")
            fh.write(f"- set-up: {setup}\n- targets: {targets} (tolerance {a.tol:g})\n")
            fh.write(f"- closed forms (step 1): E_micro {start['E_micro']:.6g} Pa, kratio "
                     f"{start['kratio']:.6g}, T {start['T']:.6g} Pa\n")
            fh.write(f"- result: `{line}`\n- reached: {reached}\n")
            if braz:
                fh.write(f"- {brz}\n")
            fh.write(f"- {len(cal.runs)} LAMMPS runs, {wall:.1f} s wall time\n\n")
            fh.write("E and nu: the gauge (middle half) of an elastic run; peak stress: a pull "
                     "to failure.\n\n")
            fh.write(cal.table() + "\n")
        print(f"wrote {a.report}")


if __name__ == "__main__":
    main()
