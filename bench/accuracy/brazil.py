"""Section 6: examples/brazilian/in.quasistatic (its deck, unchanged), the strength 2P/(pi D)
against dt, the jaw speed and D/d; no closed form (the report extrapolates)."""
import os
import sys

from .common import REPO
from .runner import lammps, result

# The Brazilian test: examples/brazilian/in.quasistatic (its defaults: seed 1, spread 1e-6,
# rows vertical, dtfrac 0.5, transits 200), small specimens. `sample` (steps between the
# samples of the load, each the mean over them) scales so that the samples stay the same
# stretch of the loading: with 1/dtfrac, with transits and with D.
BZ = dict(D=0.2, dtfrac=0.5, transits=200, sample=50, seed=1)
BZ_DECK = os.path.join(REPO, "examples", "brazilian", "in.quasistatic")


def run(opts, tmp, D=None, dtfrac=None, transits=None, seed=None):
    D = BZ["D"] if D is None else D
    seed = BZ["seed"] if seed is None else seed
    dtfrac = BZ["dtfrac"] if dtfrac is None else dtfrac
    transits = BZ["transits"] if transits is None else transits
    sample = int(round(BZ["sample"] * (BZ["dtfrac"] / dtfrac) * (transits / BZ["transits"]) *
                       (D / BZ["D"])))
    if 6000 % sample:      # the loading starts at step 6000: fix ave/time needs a multiple
        sys.exit(f"brazil: sample {sample} does not divide 6000 (D {D}, dtfrac {dtfrac}, "
                 f"transits {transits})")
    loop, text = lammps(BZ_DECK, {"D": repr(D), "seed": seed, "dtfrac": repr(dtfrac),
                                  "transits": repr(transits), "sample": sample, "out": tmp},
                        opts.lmp, tmp)
    speed, dt = result(text, r"QUASISTATIC setup: .* jaw speed (\S+) m/s, timestep (\S+) s")
    n, P, sig, tr, ratio, rhalf, dtpk, br, pall = result(
        text, r"RESULT quasistatic: seed \S+, discs (\S+), peak load (\S+) N/m, tensile strength "
        r"2P/\(pi D\) = (\S+) Pa, at travel \S+ m \(closing 2 travel/D \S+, (\S+) transit "
        r"times\), kinetic energy \S+ J/m, strain energy \S+ J/m, ratio (\S+) \(at 0.4 to 0.6 "
        r"of the peak (\S+)\), timestep (\S+) of the estimate, broken bonds (\S+); largest load "
        r"of all samples (\S+) N/m")
    pc, sc, steps = result(
        text, r"RESULT quasistatic centre: seed \S+, crack initiation at the centre at load (\S+) "
        r"N/m, 2P/\(pi D\) = (\S+) Pa; at the end \(step (\S+)\)")
    return dict(D=D, seed=seed, dtfrac=dtfrac, transits=transits, sample=sample, n=int(n), P=P,
                sigma=sig,
                tr=tr, ratio=ratio, rhalf=rhalf, dtpk=dtpk, broken=int(br), Pall=pall, Pc=pc,
                sigc=sc, steps=int(steps), loop=loop, speed=speed, dt=dt)


DTFRACS = (0.625, 0.5, 0.3125, 0.25, 0.125)  # dtfrac, halvings 0.5 0.25 0.125
TRANSITS = (100, 200, 400, 800)              # transits, doublings 200 400 800
DIAMETERS = (0.2, 0.3, 0.4, 0.5)             # specimen diameter (m), discs of 10 mm
SEEDS = (2, 3)                               # more packings at the three smaller D
