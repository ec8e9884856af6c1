"""Section 1: the head-on collision of two equal discs with normal springs only, against the
contact duration, peak overlap and rebound speed of the 3/2-power law F = K delta^(3/2)."""
import math
import sys

from .common import KAPPA, M, R
from .numerics import crossings, parabola_peak
from .runner import measure

# steps per contact duration
SWEEP = (5, 7, 10, 14, 20, 28, 40, 57, 80, 113, 160, 226, 320, 400)


def closed_form():
    kn, v = 1e11, 0.05          # the deck's kn; each disc at v
    V, mred = 2 * v, M / 2
    K = 4.0 / 3.0 * kn * math.sqrt(2 / KAPPA)        # F = K delta^(3/2)
    dmax = (5 * mred * V * V / (4 * K)) ** 0.4
    c = 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)  # int_0^1 (1-x^2.5)^-1/2
    tc = 2 * c * dmax / V
    bmax = 2 * math.sqrt(2 * dmax / KAPPA)
    I = M * R * R / 2
    # docs/model.md, entry 6: Gershgorin's rows of a pair along x, normal and rolling springs
    lam = max(kn * bmax * (2 / M), kn * (bmax ** 3 / 12) * (2 / I))
    return dict(kn=kn, v=v, V=V, K=K, dmax=dmax, c=c, tc=tc, dt_stable=2 / math.sqrt(lam))


def run(per, opts, tmp):
    cf = closed_form()
    dt = cf["tc"] / per
    gap = 2.5 * cf["V"] * dt
    n = int(1.6 * per) + 10
    rows, _, loop = measure("collision.lmp", {
        "x1": repr(-R - gap / 2), "x2": repr(R + gap / 2), "v": repr(cf["v"]), "dt": repr(dt),
        "n": n}, opts, tmp)
    t = [r[0] * dt for r in rows]
    ov = [r[1] for r in rows]
    cr = crossings(t, ov)
    if len(cr) < 2 or ov[-1] >= 0:
        sys.exit(f"collision at {per} steps per contact: no clean contact ({cr})")
    dur = cr[1] - cr[0]
    e6 = [r[3] for r in rows if r[3] > 0]
    return dict(per=per, dt=dt, steps=n, loop=loop, dt_stable=min(e6) if e6 else float("nan"),
                e_dur=dur / cf["tc"] - 1,
                e_peak=parabola_peak(ov) / cf["dmax"] - 1,
                e_peak_raw=max(ov) / cf["dmax"] - 1,
                e_reb=abs(rows[-1][2]) / cf["V"] - 1)
