#!/usr/bin/env python3
"""Strength of a bond against the overlap it formed at: a parameter study through LAMMPS's own
Python module (`lammps.lammps()`), with the planedem plugin.

  tools/python examples/python/strength_vs_overlap.py [--points 12] [--out DIR] [--check]

Two discs (diameter d, the modulus form of the sandstone material: kn = E / d) are pressed
together to an overlap delta0 (prescribed, fix move) and bond over the region they touch on,
then pulled apart until the bond breaks. The peak tensile force, over the diameter, is the
bond's strength. Its closed form (derived in examples/python/README.md; D = T / kn, kappa =
4 / d):

  F_max = kn sqrt(2 delta0 / kappa) (2 D - 4 delta0 / 3)   for delta0 < D / 2 (a narrow bond)
  F_max = 4/3 T sqrt(T / (kn kappa))                     for delta0 >= D / 2

Writes DIR/strength_vs_overlap.csv and DIR/strength_vs_overlap.png. --check: exit 1 unless
every point is within 1% of the closed form (CTest runs a few points).
"""
import argparse
import csv
import math
import os
import sys
import tempfile

import lammps

E, KRATIO, T, C = 1e10, 2.5, 2e6, 6e6    # sandstone.plane's modulus form
D_DISC = 0.01


def closed_form(delta0, d=D_DISC):
    kn, kappa = E / d, 4.0 / d
    D = T / kn
    if delta0 < D / 2:
        return kn * math.sqrt(2 * delta0 / kappa) * (2 * D - 4 * delta0 / 3)
    return 4.0 / 3.0 * T * math.sqrt(T / (kn * kappa))


def peak_force(delta0, d=D_DISC, steps_per_D=400):
    """Presses the discs to delta0, pulls them apart; returns the largest tensile force."""
    kn = E / d
    D = T / kn
    dt = 1e-6
    u = D / (steps_per_D * dt)    # the pull: the same displacement per step for every delta0
    n_in = max(20, int(math.ceil(delta0 / (u * dt))))
    u_in = delta0 / (n_in * dt)    # the press reaches delta0 exactly
    n_out = int(round((delta0 + 1.2 * D) / (u * dt)))
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "force.txt")
        lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
        try:
            for line in f"""
units si
dimension 2
atom_style sphere
atom_modify map array
boundary f f p
comm_modify vel yes
region box block {-3 * d} {3 * d} {-3 * d} {3 * d} -0.001 0.001
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single {d} 0 0
set type 1 diameter {d}
set type 1 density/disc 2600
group fixed id 1
group mover id 2
pair_style gran/plane/history damping no
pair_coeff 1 1 modulus {E} {KRATIO} 0 0 0.6 {C} tension {T}
neighbor {0.05 * d} bin
timestep {dt}
fix f1 fixed move linear 0 0 0
fix f2 mover move linear {-u_in} 0 0
fix 2 all enforce2d
variable f1 equal fx[1]
fix p all print 1 "${{f1}}" file {out} screen no
run {n_in}
unfix f2
fix f2 mover move linear {u} 0 0
run {n_out}
""".strip().splitlines():
                lmp.command(line)
        finally:
            lmp.close()
        forces = [float(l) for l in open(out) if not l.startswith("#")]
    # the force on disc 1 along +x is the tension (the bond pulls it towards disc 2)
    return max(forces)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=12)
    ap.add_argument("--out", default=".")
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    D = T / (E / D_DISC)
    lo, hi = 0.02 * D, 2.0 * D
    overlaps = [lo * (hi / lo) ** (k / (args.points - 1)) for k in range(args.points)]
    rows = []
    for delta0 in overlaps:
        f = peak_force(delta0)
        ref = closed_form(delta0)
        rows.append((delta0, delta0 / D, f / D_DISC, ref / D_DISC, f / ref - 1))
        print(f"delta0 = {delta0:.4g} m ({delta0 / D:.3f} D): strength {f / D_DISC:.6g} Pa, "
              f"closed form {ref / D_DISC:.6g} Pa ({f / ref - 1:+.3%})")
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "strength_vs_overlap.csv")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["delta0_m", "delta0_over_D", "strength_Pa", "closed_form_Pa", "rel_error"])
        w.writerows(rows)
    print(f"wrote {path}")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        xs = [r[1] for r in rows]
        fine = [lo * (hi / lo) ** (k / 199) for k in range(200)]
        ax.plot([x / D for x in fine], [closed_form(x) / D_DISC for x in fine], "-",
                label="closed form")
        ax.plot(xs, [r[2] for r in rows], "o", label="LAMMPS (gran/plane/history)")
        ax.set_xscale("log")
        ax.set_xlabel("formation overlap / (T / kn)")
        ax.set_ylabel("bond strength F_max / d (Pa)")
        ax.set_title("A bond is only as strong as the overlap it formed at")
        ax.legend()
        fig.tight_layout()
        png = os.path.join(args.out, "strength_vs_overlap.png")
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    except ImportError:
        print("matplotlib not available: no plot")
    worst = max(abs(r[4]) for r in rows)
    print(f"largest deviation from the closed form: {worst:.3%}")
    if args.check and worst > 0.01:
        print("CHECK FAILED: a point is more than 1% off the closed form")
        sys.exit(1)


if __name__ == "__main__":
    main()
