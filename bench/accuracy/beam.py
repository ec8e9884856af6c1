"""Section 5: examples/beam/in.elastic's beam with normal springs only, the midspan deflection
under a small static load against Euler-Bernoulli and Timoshenko with the lattice's E."""
import math
import sys

from . import lattice
from .lattice import LAT, M_LAT
from .runner import lammps, result

# The beam: examples/beam/in.elastic's simply supported strip of the lattice's discs and bonds
# (normal springs only), at ny rows, nx = 100 ny / 6 discs and supports at +-(ks - 1/2) a,
# ks = round(0.43 nx) (the example's aspect ratio), under a step load P on the top disc at
# midspan, damped near critically for the lowest bending mode for BEAM["settle"] / omega_1
BEAM = dict(P=5.0, frac=0.5, settle=20.0, kappa=5.0 / 6.0)


def closed_form(ny):
    """Euler-Bernoulli and Timoshenko (shear coefficient kappa = 5/6) midspan deflections of a
    simply supported beam under a central point load, with the lattice's E = 2 K / sqrt(3),
    nu = 1/3 (G = E / (2 (1 + nu)) = 3 E / 8) and the height that ny rows of spacing a carry,
    h = ny a sqrt(3)/2 (section 4); the lowest bending mode omega_1 = (pi/S)^2 sqrt(E I / mu)."""
    nx, ks = int(round(100 * ny / 6)), int(round(0.43 * 100 * ny / 6))
    d, d0 = LAT["d"], LAT["overlap"]
    E = lattice.closed_form()["E"]
    a1 = d - d0 / 3                            # spacing at rest
    S = 2 * (ks - 0.5) * a1
    h = ny * a1 * math.sqrt(3) / 2
    I = h ** 3 / 12
    G = 3 * E / 8
    P = BEAM["P"]
    dEB = P * S ** 3 / (48 * E * I)
    dsh = P * S / (4 * BEAM["kappa"] * G * h)
    mu = ny * M_LAT / a1                        # mass per length (per unit thickness)
    w1 = (math.pi / S) ** 2 * math.sqrt(E * I / mu)
    return dict(nx=nx, ks=ks, S=S, h=h, I=I, E=E, G=G, dEB=dEB, dsh=dsh, dT=dEB + dsh,
                shear=dsh / dEB, w1=w1, gamma=2 * M_LAT * w1, thold=BEAM["settle"] / w1)


def run(ny, frac, opts, tmp):
    """One run of bench/accuracy/beam.lmp (its Loop time is the cost)."""
    cf = closed_form(ny)
    loop, text = lammps("beam.lmp", {
        "ny": ny, "nx": cf["nx"], "ks": cf["ks"], "frac": repr(frac),
        "thold": repr(cf["thold"]), "gamma": repr(cf["gamma"]), "P": BEAM["P"],
        "overlap": LAT["overlap"]}, opts.lmp, tmp)
    n, bonds, e6, dt, nl, nr, nt, nb, w0 = result(
        text, r"RESULT beam: (\S+) discs, bonds (\S+), entry 6 (\S+), dt (\S+), supports (\S+) "
        r"(\S+) at \S+, load discs (\S+), midspan bottom discs (\S+), width sum (\S+)")
    if (nl, nr, nt, nb) != (1, 1, 1, 2):
        sys.exit(f"beam at {ny} rows: supports {nl} {nr}, load {nt}, midspan {nb} discs")
    dq, = result(text, r"RESULT quarter: time \S+ deflection (\S+)")
    d3, = result(text, r"RESULT three quarters: time \S+ deflection (\S+)")
    de, top, span, broken, w1, steps = result(
        text, r"RESULT end: time \S+ deflection (\S+) top (\S+) span (\S+) broken (\S+) "
        r"width sum (\S+) steps (\S+)")
    if abs(span / cf["S"] - 1) > 1e-9:
        sys.exit(f"beam at {ny} rows: span {span} against {cf['S']}")
    return dict(ny=ny, nx=cf["nx"], n=int(n), bonds=int(bonds), e6=e6, dt=dt, frac=dt / e6,
                per=e6 / dt, steps=int(steps), loop=loop, defl=de, dq=dq, d3=d3, top=top,
                broken=int(broken), wchange=w1 / w0 - 1, settle=d3 / de - 1,
                ratio=de / cf["dEB"], e_EB=de / cf["dEB"] - 1, e_T=de / cf["dT"] - 1,
                cf=cf)


ROWS = (4, 6, 8, 10, 12, 16, 24, 32)         # rows, at BEAM["frac"] x entry 6
FRACS = (1.0, 0.7, 0.5, 0.35, 0.25, 0.125)   # dt / entry 6, at 6 rows
HALVINGS = (1.0, 0.5, 0.25, 0.125)           # the halvings among FRACS
