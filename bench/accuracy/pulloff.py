"""Section 3: the quasi-static pull-off of a bonded pair (positions prescribed), against the
peak tensile force 4/3 T sqrt(T / (kn kappa))."""
import math

from .common import KAPPA
from .runner import measure

PO = dict(kn=1e11, T=1e6, u=0.005)


def closed_form():
    kn, T = PO["kn"], PO["T"]
    D = T / kn
    F = 4.0 / 3.0 * T * math.sqrt(T / (kn * KAPPA))

    def force(delta):   # tension at overlap delta in (-D, 0] of a bond formed at >= D/2
        a = math.sqrt(2 * (delta + D) / KAPPA)
        return -kn * (2 * a * delta - KAPPA * a ** 3 / 3)
    return dict(D=D, F=F, force=force)


def run(per, opts, tmp, u=None):
    cf = closed_form()
    u = PO["u"] if u is None else u
    dt = cf["D"] / (per * u)
    rows, _, loop = measure("pulloff.lmp", {
        "kn": PO["kn"], "T": PO["T"], "u": repr(u), "dt": repr(dt), "npush": per,
        "npull": int(2.3 * per) + 2}, opts, tmp)
    fmax = max(r[2] for r in rows)
    # the samples' own error: the largest closed-form force on the pull-out grid
    # delta_k = D - k D / per (what prescribed positions visit)
    grid = [cf["D"] - k * cf["D"] / per for k in range(per, 2 * per)]
    fgrid = max(cf["force"](d) for d in grid if d > -cf["D"])
    return dict(per=per, dt=dt, u=u, steps=per + int(2.3 * per) + 2, loop=loop,
                e_F=fmax / cf["F"] - 1, sampled=fgrid / cf["F"] - 1)


# steps per pull-off stretch T/kn: odd numbers put the peak halfway between samples
SWEEP = (3, 5, 7, 9, 13, 19, 27, 39, 55, 79, 111, 161, 401)
SPEEDS = (0.0005, 0.05, 0.5)     # pulling speeds (m/s) at 7 steps per T/kn
