#!/usr/bin/env python3
"""planedem: error against run time of a head-on collision.

  python3 bench/bench.py            # after tools/setup.sh; writes a Markdown table to stdout

The contact duration and peak overlap of a head-on collision (closed form, 3/2-power law) at
timesteps resolving the contact with 12 to 200 steps. The cost against LAMMPS's own styles is
bench/compare.py.
"""
import math
import os
import re
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LMP = os.path.join(REPO, "tools", "lmp")


def run(deck, variables, repeat=3):
    """Runs a deck; returns the best loop time of `repeat` runs and the last log text."""
    best, text = None, ""
    for _ in range(repeat):
        args = [LMP, "-in", deck, "-log", "none", "-screen", "none", "-nocite"]
        with tempfile.TemporaryDirectory() as tmp:
            log = os.path.join(tmp, "log")
            args[4] = log
            for k, v in variables.items():
                args += ["-var", k, v]
            subprocess.run(args, check=True, timeout=600, cwd=tmp)
            text = open(log).read()
        t = float(re.search(r"Loop time of (\S+)", text).group(1))
        best = t if best is None else min(best, t)
    return best, text


COLLISION = """
units si
dimension 2
atom_style sphere
atom_modify map array
boundary f f p
comm_modify vel yes
region box block -0.05 0.05 -0.05 0.05 -0.001 0.001
create_box 1 box
create_atoms 1 single ${x1} 0 0
create_atoms 1 single ${x2} 0 0
set type 1 diameter 0.02
set type 1 density/disc 2600
group left id 1
group right id 2
velocity left set 0.05 0 0 units box
velocity right set -0.05 0 0 units box
pair_style gran/plane/history damping no cohesion no tangential no
pair_coeff 1 1 1e11 0 0 0 0 0
neighbor 0.001 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep ${dt}
variable ov equal 0.02-(x[2]-x[1])
fix p all print 1 "${ov}" file ${out} screen no
run ${n}
"""


def convergence_table():
    r, rho, kn, V = 0.01, 2600.0, 1e11, 0.1
    m = rho * math.pi * r * r
    K = 4.0 / 3.0 * kn * math.sqrt(2 / (2 / r))
    dmax = (5 * (m / 2) * V * V / (4 * K)) ** 0.4
    tc = 2 * 1.4716 * dmax / V
    out = ["| steps per contact | timestep (s) | duration error | max overlap error | loop time (s) |",
           "| --- | --- | --- | --- | --- |"]
    with tempfile.TemporaryDirectory() as tmp:
        deck = os.path.join(tmp, "in.collision")
        open(deck, "w").write(COLLISION)
        for per in (12, 25, 50, 100, 200):
            dt = tc / per
            gap = 2.5 * V * dt
            data = os.path.join(tmp, "ov.txt")
            t, _ = run(deck, {"x1": repr(-r - gap / 2), "x2": repr(r + gap / 2), "dt": repr(dt),
                              "out": data, "n": str(int(1.6 * per))}, repeat=1)
            ov = [float(l) for l in open(data) if not l.startswith("#")]
            t_in = t_out = None
            for k in range(1, len(ov)):
                a, b = ov[k - 1], ov[k]
                if a <= 0 < b and t_in is None:
                    t_in = k * dt - dt * b / (b - a)
                if a > 0 >= b and t_out is None:
                    t_out = k * dt - dt * b / (b - a)
            err = (t_out - t_in) / tc - 1
            out.append(f"| {per} | {dt:.3e} | {err:+.2%} | {max(ov) / dmax - 1:+.2%} | {t:.4f} |")
    return "\n".join(out)


if __name__ == "__main__":
    if not os.path.exists(os.path.join(REPO, "build", "planedem.env")):
        sys.exit("run tools/setup.sh first")
    print("## Error against run time (head-on collision, contact duration)\n")
    print(convergence_table())
