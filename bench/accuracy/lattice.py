"""Section 4: examples/tension's bonded strip with normal springs only, pulled
quasi-statically, against the modulus of a triangular lattice of central springs."""
import math

from .common import RHO
from .runner import lammps, result

# The lattice: examples/tension's strip (10 mm discs in hexagonal rows, bonded at a 2 um
# overlap, sandstone.plane, normal springs only), at ny rows and nx = 40 ny / 6 discs (the
# example's aspect ratio), times and damping scaled with the size (the strip's slowest mode,
# its bending, goes as 1 / ny at a fixed aspect ratio; gamma 300 damps it near critically at
# ny = 6, and every mode decays by e^-15 or more over the hold)
LAT = dict(d=0.01, overlap=2e-6, kn=1e12, strain=2e-5, tload=0.01, thold=0.02, gamma=300.0)
M_LAT = RHO * math.pi * (LAT["d"] / 2) ** 2     # the strip's disc mass per unit thickness


def closed_form(ny=6):
    """E = 2 K / sqrt(3) of a triangular lattice of central springs K = kn b, and the share of
    it that the deck's stress convention sees under uniform strain: the deck divides the grip
    force by H + d, while ny rows of spacing a carry ny a sqrt(3)/2 of height."""
    d, d0 = LAT["d"], LAT["overlap"]
    kappa = 4 / d                              # discs of radius d/2
    b = 2 * math.sqrt(2 * d0 / kappa)
    K = LAT["kn"] * b
    a0, a1 = d - d0, d - d0 / 3               # spacing at creation, at rest (overlap d0/3)
    h = a0 * math.sqrt(3) / 2 * (ny - 1) + d
    return dict(b=b, K=K, E=2 * K / math.sqrt(3), h=h, hf=ny * a1 * math.sqrt(3) / 2 / h)


def run(ny, frac, opts, tmp, gamma=None, tload=None, thold=None):
    """One run of bench/accuracy/lattice.lmp (no per-step output: its Loop time is the cost)."""
    scale = ny / 6
    nx = int(round(40 * scale))
    tload = LAT["tload"] * scale if tload is None else tload
    thold = LAT["thold"] * scale if thold is None else thold
    gamma = LAT["gamma"] / scale if gamma is None else gamma
    loop, text = lammps("lattice.lmp", {
        "nx": nx, "ny": ny, "frac": repr(frac), "tload": repr(tload), "thold": repr(thold),
        "gamma": repr(gamma), "strain": LAT["strain"], "overlap": LAT["overlap"]},
        opts.lmp, tmp)
    n, bonds, e6, dt, nload = result(
        text, r"RESULT strip: (\S+) discs, bonds (\S+), entry 6 (\S+), dt (\S+), (\S+) steps")
    s0, = result(text, r"RESULT at rest: stress (\S+) Pa")
    s_half, = result(text, r"RESULT half pull: time \S+ stress (\S+)")
    s_pull, = result(text, r"RESULT end of pull: time \S+ stress (\S+)")
    s_end, eps, epsg, epsl, broken = result(
        text, r"RESULT end: time \S+ stress (\S+) strain (\S+) gauge (\S+) lateral (\S+) "
        r"broken (\S+)")
    cf = closed_form(ny)
    Eg, Eh = (s_end - s0) / eps, (s_end - s0) / epsg
    steps = int(nload) + int(round(thold / dt))
    return dict(ny=ny, nx=nx, n=int(n), bonds=int(bonds), e6=e6, dt=dt, frac=dt / e6,
                per=e6 / dt, steps=steps, loop=loop, tload=tload, thold=thold, gamma=gamma,
                s0=s0, s_half=s_half, s_pull=s_pull, s_end=s_end, broken=int(broken),
                nu=-epsl / epsg, hf=cf["hf"],
                e_grip=Eg / cf["E"] - 1, e_gauge=Eh / cf["E"] - 1,
                e_corr=Eh / (cf["E"] * cf["hf"]) - 1, e_end=Eg / (cf["E"] * cf["hf"]) - 1,
                overshoot=(s_pull - s0) / (s_end - s0) - 1)


# dt as a fraction of entry 6 at 6 rows, and the halvings among them (local orders)
FRACS = (1.0, 0.7, 0.5, 0.35, 0.25, 0.18, 0.125, 0.09, 0.0625, 0.045, 0.03125)
HALVINGS = (1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125)
ROWS = (4, 6, 8, 12, 16, 24)      # the resolution sweep, at LAT_FRAC x entry 6
# loading and settling at 6 rows: (gamma, tload, thold); the first is the example's own
LOADINGS = ((20, 0.01, 0.0194), (20, 0.01, 0.08), (300, 0.0025, 0.02), (300, 0.04, 0.02))
