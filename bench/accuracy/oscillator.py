"""Section 2: a bonded pair oscillating along the line of centres with a fixed region, a
linear spring k = kn b of period 2 pi sqrt(m_red / (kn b))."""
import math
import sys

from .common import KAPPA, M, R
from .numerics import crossings
from .runner import measure, result

OSC = dict(kn=1e10, T=1e5, delta0=3e-6, periods=5)


def closed_form():
    kn, d0 = OSC["kn"], OSC["delta0"]
    b = 2 * math.sqrt(2 * d0 / KAPPA)   # width of {u_n >= 0} at delta0
    mred = M / 2
    omega = math.sqrt(kn * b / mred)
    I = M * R * R / 2
    lam = max(kn * b * (2 / M), kn * (b ** 3 / 12) * (2 / I))    # as collision.closed_form
    return dict(b=b, omega=omega, P=2 * math.pi / omega, dt_stable=2 / math.sqrt(lam),
                A=0.1 * d0)


def run(per, opts, tmp):
    cf = closed_form()
    dt = cf["P"] / per
    n = int(OSC["periods"] * per) + 10
    vkick = cf["A"] * cf["omega"]      # amplitude A about the force-free overlap delta0 / 3
    rows, text, loop = measure("oscillator.lmp", {
        "kn": OSC["kn"], "T": OSC["T"], "delta0": OSC["delta0"], "vkick": repr(vkick),
        "dt": repr(dt), "n": n}, opts, tmp)
    b0, = result(text, r"RESULT bonded width (\S+)")
    fn0, dts = result(text, r"RESULT force-free overlap: Fn (\S+) N/m, width \S+, dt_stable (\S+)")
    t = [r[0] * dt for r in rows]
    vr = [r[2] for r in rows]
    widths = [r[3] for r in rows]
    cr = crossings(t, vr, cubic=True)
    K = 2 * int((len(cr) - 1) // 2)    # an even number of half periods
    if K < 4:
        sys.exit(f"oscillator at {per} steps per period: {len(cr)} crossings")
    # least-squares slope of the crossing times against their index: half the period
    js = list(range(K + 1))
    mj = sum(js) / len(js)
    mt = sum(cr[:K + 1]) / len(js)
    half = sum((j - mj) * (c - mt) for j, c in zip(js, cr)) / sum((j - mj) ** 2 for j in js)
    P = 2 * half
    wd = cf["omega"] * dt
    verlet = 2 * math.pi / (math.acos(1 - wd * wd / 2) / dt) / cf["P"] - 1
    return dict(per=per, dt=dt, steps=n, loop=loop, e_P=P / cf["P"] - 1, verlet=verlet,
                frac=dt / dts, dt_stable=dts, b0=b0, fn0=fn0,
                wspread=(max(widths) - min(widths)) / cf["b"], b_err=b0 / cf["b"] - 1,
                amp=(max(r[1] for r in rows) - min(r[1] for r in rows)) / 2,
                ovmax=max(r[1] for r in rows), ovmin=min(r[1] for r in rows))


# steps per period
SWEEP = (10, 14, 20, 28, 40, 57, 80, 113, 160, 226, 320, 400)
