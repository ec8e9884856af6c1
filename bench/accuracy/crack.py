"""Section 6b: examples/beam/in.quasistatic with equal discs at a fixed physical height and
span, its first-crack strength 3PS/(2h^2) against the resolution; no closed form (the report
extrapolates)."""
import os
import re

from .common import REPO
from .runner import lammps, result

# The beam's first-crack load against the resolution (section 6b): examples/beam/in.quasistatic
# with equal discs at the physical height h and span S of its 10-row beam, ny rows of discs of
# diameter d(ny) (h = (ny - 1) a sqrt(3)/2 + d, a = d - overlap), so that refining changes only
# d/h. What the deck must scale with d (its other variables at their defaults: indenter radius
# 0.03 m, travelcrack 2e-4 m, periods 7, dtfrac 0.5, all physical):
# - overlap = 2e-4 d: T/kn of the modulus form kn = E / (r_i + r_j) (sandstone.plane), so that
#   every bond is the 10-row bond scaled by d (its width, strength and stiffness per unit area);
# - nx = 10 ny (the beam's length), ks = the bottom disc nearest to the 10-row span S0 (the
#   supports sit under bottom-row discs: S = (2 ks - 1) a is within 1.1% of S0; the observable
#   is the flexural strength 3PS/(2h^2), which takes the span out to first order, and the
#   section measures what is left);
# - gamma (fix viscous, per disc) ~ d^2: the same damping per unit area; window and sample
#   (steps) ~ 1/d ~ 1/dt: the same stretch of time;
# - start scaled: the relaxed lattice exactly (positions scaled to the force-free overlap);
#   postcrack no: the run stops at the first crack.
# The supports are frictionless (a material steel0: steel with mu = 0, added to a copy of
# sandstone.plane; -var supports steel0) and no contact carries a rolling moment (`rolling
# no`, which before the first crack concerns only the supports and the indenter: every beam
# contact is a bond): on the deck's own supports (mu 0.3, rolling moments) the beam sticks and
# slips, the load rings by a few % all along the loading and the first-crack strength moves by
# 0.5% with a support shifted by one disc, not smoothly. The indenter keeps steel's friction:
# it holds the beam in x at midspan (where the symmetric solution does not slide); with
# frictionless supports and indenter nothing does, and the beam slid off the indenter once.
CR = dict(d0=0.01, ov0=2e-6, ny0=10, nx_per_row=10, ks0=43, gamma0=5.0, window0=50)
CR_DECK = os.path.join(REPO, "examples", "beam", "in.quasistatic")
S3 = 0.8660254037844386


def geometry(ny):
    """Disc size, overlap, span index of the ny-row beam of the 10-row beam's h and S."""
    d0, ov0 = CR["d0"], CR["ov0"]
    ovr = ov0 / d0
    h0 = (d0 - ov0) * S3 * (CR["ny0"] - 1) + d0
    S0 = (2 * CR["ks0"] - 1) * (d0 - ov0)
    d = h0 / ((1 - ovr) * S3 * (ny - 1) + 1)
    a = d * (1 - ovr)
    ks = int(round((S0 / a + 1) / 2))
    return dict(ny=ny, nx=CR["nx_per_row"] * ny, d=d, a=a, overlap=ovr * d, ks=ks, h=h0,
                S=(2 * ks - 1) * a, S0=S0)


def plane(tmp):
    """sandstone.plane and a material steel0 for the supports: steel without friction
    (mu = 0, c = 0; its lines copied from the steel lines)."""
    path = os.path.join(tmp, "crack_steel0.plane")
    text = open(os.path.join(REPO, "potentials", "sandstone.plane")).read()
    extra = []
    for line in text.split("\n"):
        f = line.split()
        if len(f) >= 8 and not f[0].startswith("#") and "steel" in f[:2]:
            names = [f[:2]] if f[:2] != ["steel", "steel"] else [["steel", "steel"],
                                                                     ["steel0", "steel0"]]
            for a, b in names:
                b = "steel0" if b == "steel" else b
                extra.append(" ".join([a, b] + f[2:6] + ["0", "0"] + f[8:]))
    open(path, "w").write(text.rstrip("\n") + "\n# the supports of bench/accuracy.py section "
                          "6b: steel without friction\n" + "\n".join(extra) + "\n")
    return path


def run(ny, opts, tmp, ks=None, periods=None, smooth=True):
    """One run of the ny-row beam to its first crack (smooth: frictionless supports, no
    rolling moments; else the deck's own supports)."""
    g = geometry(ny)
    s = g["d"] / CR["d0"]
    window = int(round(CR["window0"] / s))
    v = {"nx": g["nx"], "ny": ny, "d": repr(g["d"]), "overlap": repr(g["overlap"]),
         "spread": 0, "start": "scaled", "ks": ks or g["ks"], "gamma": repr(CR["gamma0"] * s * s),
         "window": window, "sample": window, "postcrack": "no", "out": tmp}
    if smooth:
        v.update(plane=plane(tmp), supports="steel0", pairopts="rolling no")
    if periods:
        v["periods"] = repr(periods)
    loop, text = lammps(CR_DECK, v, opts.lmp, tmp)
    steps = sum(int(x) for x in re.findall(r"^Loop time of \S+ on \d+ procs for (\d+) steps",
                                           text, re.M))
    T1, speed, dt = result(text, r"QUASISTATIC beam setup: .* lowest bending period (\S+) s, "
                           r"indenter speed (\S+) m/s, timestep (\S+) s")
    n, S, h, P, Pnow, sig, tr, per, ek, es, ratio, rhalf, dtr, br, xc, yc = result(
        text, r"RESULT beam quasistatic: seed \S+, discs (\S+), span (\S+) m, height (\S+) m, "
        r"first crack at load (\S+) N/m \(mean over \d+ steps; that step (\S+)\), flexural "
        r"strength 3PS/\(2h\^2\) = (\S+) Pa, at travel (\S+) m \((\S+) bending periods\), "
        r"kinetic energy (\S+) J/m, strain energy (\S+) J/m, ratio (\S+) \(at 0.4 to 0.6 of "
        r"the load (\S+)\), timestep (\S+) of the estimate, broken bonds (\S+) at x (\S+) m, "
        r"lowest y (\S+) m")
    # the first broken bond: the bottom-row bond at midspan (its two discs at +-a/2, y ~ 0)
    bottom_mid = int(br) == 1 and abs(xc) < 0.1 * g["a"] and abs(yc) < 0.3 * g["a"]
    ks = ks or g["ks"]
    return dict(g, ks=ks, S=(2 * ks - 1) * g["a"], n=int(n), Sprint=S, hprint=h, P=P,
                Pnow=Pnow, sigma=sig,
                travel=tr, periods_to=per, ek=ek, es=es, ratio=ratio, rhalf=rhalf, dtr=dtr,
                broken=int(br), xc=xc, yc=yc, bottom_mid=bottom_mid, steps=steps, loop=loop,
                T1=T1, speed=speed, dt=dt, window=window, smooth=smooth,
                periods=periods or 7)


ROWS = (4, 6, 8, 10, 12, 16, 20)   # rows of the resolution sequence (even: a top disc at
                                   # midspan under the indenter)
BASE = 10                          # the deck's own beam: span and rate checks there
