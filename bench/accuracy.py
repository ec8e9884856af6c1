#!/usr/bin/env python3
"""planedem: error against run time for problems with an independent closed form.

  /usr/bin/python3 bench/accuracy.py              # writes docs/accuracy.md and docs/accuracy/*.png
  /usr/bin/python3 bench/accuracy.py --check      # short subset, exit status 1 if a check fails
  /usr/bin/python3 bench/accuracy.py --check order        # or: recommended, beam (CTest)
  /usr/bin/python3 bench/accuracy.py --sections beam,brazil,crack [--data FILE]
                                                  # only sections 5, 6 and/or 6b, spliced in
  /usr/bin/python3 bench/accuracy.py --lmp PATH   # another lmp wrapper (default tools/lmp)

Problems (decks in bench/accuracy/), each against a closed form derived from docs/model.md,
never from the code's own output:
  collision   head-on collision, normal springs only: contact duration, peak overlap and
              rebound speed of the 3/2-power law F = K delta^(3/2)
  oscillator  a bonded pair oscillating along the line of centres with a fixed region: a
              linear spring k = kn b, period 2 pi sqrt(m_red / (kn b))
  pulloff     quasi-static pull-off (positions prescribed): the peak tensile force
              4/3 T sqrt(T / (kn kappa))
  lattice     examples/tension's bonded strip with normal springs only, pulled quasi-statically:
              the modulus of a triangular lattice of central springs K = kn b, E = 2 K / sqrt(3),
              against dt and against the resolution (rows across the height, at a fixed aspect
              ratio); in dt also the dynamic stress during the pull (Richardson reference)
  beam        examples/beam/in.elastic's beam with normal springs only (bench/accuracy/beam.lmp):
              the midspan deflection under a small static load against Euler-Bernoulli and
              Timoshenko with the lattice's E, against dt and the rows (at a fixed aspect
              ratio), and against its Richardson extrapolation in 1/ny
  brazil      examples/brazilian/in.quasistatic (its deck, unchanged): the strength 2P/(pi D)
              against dt, the jaw speed and D/d, each against its Richardson extrapolation
  crack       examples/beam/in.quasistatic with equal discs at a fixed physical height and
              span, 4 to 20 rows, frictionless supports: the first-crack strength 3PS/(2h^2)
              against its Richardson extrapolation in d/h (section 6b)
For each: the error against the timestep (steps per contact / per period / per pull-off
stretch) and against LAMMPS's Loop time, the observed order in dt, the cost of 1% and 0.1%.

The runs are one LAMMPS process at a time. Each point is run once with per-step output (the
error) and then `--repeat` times without output (the Loop time: the best of them); the
per-step output of fix print costs several times the simulation itself for two discs.
--check runs the oscillator at four timesteps (`order`: observed order within 1.8-2.2, region
fixed) and each problem at the recommended timestep (`recommended`: error below 1%; for the
lattice at 6 rows also the gauge modulus within 0.1% of E times the closed-form height factor
and the Poisson ratio within 1% of 1/3), without timing runs: a few seconds. The lattice runs
take their Loop time from the run itself (it has no per-step output), and so do the beam and
the Brazilian runs. --check beam: the beam at 4 rows (about 20 s). --check crack: the
first-crack sequence at 4, 6 and 8 rows (about 40 s). --sections runs only sections 5, 6
and/or 6b (404, 514 and about 900 s here) and replaces them, and their summary rows, in
docs/accuracy.md; the full report runs them as well.
"""
import argparse
import datetime
import math
import os
import platform
import re
import subprocess
import sys
import tempfile

BENCH = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(BENCH)
DECKS = os.path.join(BENCH, "accuracy")
LMP = os.path.join(REPO, "tools", "lmp")
DOC = os.path.join(REPO, "docs", "accuracy.md")
FIGS = os.path.join(REPO, "docs", "accuracy")

# The recommended timestep (docs/accuracy.md states and justifies it; --check tests it):
# dt = REC_FRACTION x compute pair entry 6 (for a collision: entry 6 at the largest overlap),
# and a prescribed displacement per step of at most T/kn / REC_PULLOFF
REC_FRACTION = 0.1
REC_PULLOFF = 20
# the lattice's resolution sweep runs at this fraction of entry 6 (its quasi-static modulus
# does not depend on dt: docs/accuracy.md, section 4)
LAT_FRAC = 0.3

# ---------------------------------------------------------------- running LAMMPS


def lammps(deck, variables, lmp, tmp):
    """Runs a deck once (cwd tmp); returns (sum of its Loop times, log text)."""
    log = os.path.join(tmp, "log.lammps")
    args = [lmp, "-in", os.path.join(DECKS, deck), "-log", log, "-screen", "none", "-nocite"]
    for k, v in variables.items():
        args += ["-var", k, str(v)]
    res = subprocess.run(args, cwd=tmp, timeout=3600, capture_output=True, text=True)
    text = open(log).read() if os.path.exists(log) else ""
    if res.returncode != 0 or re.search(r"^ERROR", text, re.M):
        sys.exit("LAMMPS failed: %s\n%s\n%s" % (" ".join(args), text[-2000:], res.stderr[-2000:]))
    loops = [float(x) for x in re.findall(r"Loop time of (\S+)", text)]
    return sum(loops), text


def measure(deck, variables, opts, tmp):
    """One run with output (returns its rows and log), then opts.repeat timing runs without."""
    out = os.path.join(tmp, "rows.txt")
    _, text = lammps(deck, dict(variables, out=out, record=1), opts.lmp, tmp)
    rows = [[float(x) for x in l.split()] for l in open(out) if l.strip() and l[0] != "#"]
    best = None
    for _ in range(opts.repeat):
        t, _ = lammps(deck, dict(variables, out="none", record=0), opts.lmp, tmp)
        best = t if best is None else min(best, t)
    return rows, text, best


def result(text, pattern):
    m = re.search("^" + pattern, text, re.M)
    if not m:
        sys.exit("not found in the log: " + pattern)
    return [float(g) for g in m.groups()]

# ---------------------------------------------------------------- analysis helpers


def crossings(t, y, cubic=False):
    """Times where y changes sign (both directions), interpolated linearly or by the cubic
    through the four samples around the crossing."""
    out = []
    for k in range(1, len(y)):
        a, b = y[k - 1], y[k]
        if (a < 0 <= b) or (a > 0 >= b):
            tl = t[k - 1] + (t[k] - t[k - 1]) * a / (a - b)
            if cubic and 2 <= k <= len(y) - 2:
                ts, ys = t[k - 2:k + 2], y[k - 2:k + 2]
                tc = tl
                for _ in range(30):    # Newton on the Lagrange cubic, from the linear root
                    f = df = 0.0
                    for i in range(4):
                        li, dli = 1.0, 0.0
                        for j in range(4):
                            if j == i:
                                continue
                            d = ts[i] - ts[j]
                            dli = dli * (tc - ts[j]) / d + li / d
                            li *= (tc - ts[j]) / d
                        f += ys[i] * li
                        df += ys[i] * dli
                    step = f / df
                    tc -= step
                    if abs(step) < 1e-15 * abs(ts[3] - ts[0]):
                        break
                if t[k - 1] - 1e-9 * (t[k] - t[k - 1]) <= tc <= t[k] + 1e-9 * (t[k] - t[k - 1]):
                    tl = tc
            out.append(tl)
    return out


def parabola_peak(y):
    """The maximum of the parabola through the largest sample and its two neighbours."""
    k = max(range(len(y)), key=lambda i: y[i])
    if k == 0 or k == len(y) - 1:
        return y[k]
    a, b, c = y[k - 1], y[k], y[k + 1]
    den = a - 2 * b + c
    return b if den == 0 else b - (c - a) ** 2 / (8 * den)


def fit_order(h, err, floor=1e-9):
    """Least-squares slope of log|err| against log h over the points above floor."""
    pts = [(math.log(x), math.log(abs(e))) for x, e in zip(h, err) if abs(e) > floor]
    if len(pts) < 2:
        return float("nan")
    n = len(pts)
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def cost_to_reach(steps, times, err, thr):
    """(steps, wall time) at which |err| falls below thr for good, interpolated log-log between
    the last point above and the first point below; None if not reached; ("<=", ...) if the
    coarsest point is already below; ("by", ...) at the first point below where the error changes
    sign between the two (the log-log interpolation means nothing there)."""
    idx = sorted(range(len(steps)), key=lambda i: steps[i])
    s = [steps[i] for i in idx]
    t = [times[i] for i in idx]
    signed = [err[i] for i in idx]
    e = [abs(x) for x in signed]
    first = None
    for i in range(len(e)):
        if all(x < thr for x in e[i:]):
            first = i
            break
    if first is None:
        return None
    if first == 0:
        return ("<=", s[0], t[0])
    a, b = first - 1, first
    if signed[a] * signed[b] < 0:
        return ("by", s[b], t[b])
    # log e linear in log steps between a and b
    la, lb = math.log(e[a]), math.log(max(e[b], 1e-300))
    f = (math.log(thr) - la) / (lb - la)
    ls = math.log(s[a]) + f * (math.log(s[b]) - math.log(s[a]))
    lt = math.log(t[a]) + (ls - math.log(s[a])) / (math.log(s[b]) - math.log(s[a])) * \
        (math.log(t[b]) - math.log(t[a]))
    return ("=", math.exp(ls), math.exp(lt))


def fmt_cost(c, unit="steps"):
    if c is None:
        return "not reached"
    tag, s, t = c
    if tag == "<=":
        return f"reached at the coarsest point ({s:.0f} {unit}, {t * 1e3:.3g} ms)"
    return reach_prefix(tag) + f"{s:.3g} {unit}, {t * 1e3:.3g} ms"


def reach_prefix(tag):
    """'<= ' (reached at the coarsest point), 'by ' (at that point, the error changing sign
    since the one before) or nothing (interpolated)."""
    return {"<=": "<= ", "by": "by "}.get(tag, "")

# ---------------------------------------------------------------- the problems

R, RHO = 0.01, 2600.0           # disc radius (m), density per unit thickness (kg/m^3)
M = RHO * math.pi * R * R       # disc mass per unit thickness (kg/m)
KAPPA = 2 / R                   # (r_i + r_j) / (r_i r_j), equal discs


def collision_closed_form():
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


def collision(per, opts, tmp):
    cf = collision_closed_form()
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


OSC = dict(kn=1e10, T=1e5, delta0=3e-6, periods=5)


def oscillator_closed_form():
    kn, d0 = OSC["kn"], OSC["delta0"]
    b = 2 * math.sqrt(2 * d0 / KAPPA)   # width of {u_n >= 0} at delta0
    mred = M / 2
    omega = math.sqrt(kn * b / mred)
    I = M * R * R / 2
    lam = max(kn * b * (2 / M), kn * (b ** 3 / 12) * (2 / I))    # as collision_closed_form
    return dict(b=b, omega=omega, P=2 * math.pi / omega, dt_stable=2 / math.sqrt(lam),
                A=0.1 * d0)


def oscillator(per, opts, tmp):
    cf = oscillator_closed_form()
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


PO = dict(kn=1e11, T=1e6, u=0.005)


def pulloff_closed_form():
    kn, T = PO["kn"], PO["T"]
    D = T / kn
    F = 4.0 / 3.0 * T * math.sqrt(T / (kn * KAPPA))

    def force(delta):   # tension at overlap delta in (-D, 0] of a bond formed at >= D/2
        a = math.sqrt(2 * (delta + D) / KAPPA)
        return -kn * (2 * a * delta - KAPPA * a ** 3 / 3)
    return dict(D=D, F=F, force=force)


def pulloff(per, opts, tmp, u=None):
    cf = pulloff_closed_form()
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

# The lattice: examples/tension's strip (10 mm discs in hexagonal rows, bonded at a 2 um
# overlap, sandstone.plane, normal springs only), at ny rows and nx = 40 ny / 6 discs (the
# example's aspect ratio), times and damping scaled with the size (the strip's slowest mode,
# its bending, goes as 1 / ny at a fixed aspect ratio; gamma 300 damps it near critically at
# ny = 6, and every mode decays by e^-15 or more over the hold)
LAT = dict(d=0.01, overlap=2e-6, kn=1e12, strain=2e-5, tload=0.01, thold=0.02, gamma=300.0)
M_LAT = RHO * math.pi * (LAT["d"] / 2) ** 2     # the strip's disc mass per unit thickness


def lattice_closed_form(ny=6):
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


def lattice(ny, frac, opts, tmp, gamma=None, tload=None, thold=None):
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
    cf = lattice_closed_form(ny)
    Eg, Eh = (s_end - s0) / eps, (s_end - s0) / epsg
    steps = int(nload) + int(round(thold / dt))
    return dict(ny=ny, nx=nx, n=int(n), bonds=int(bonds), e6=e6, dt=dt, frac=dt / e6,
                per=e6 / dt, steps=steps, loop=loop, tload=tload, thold=thold, gamma=gamma,
                s0=s0, s_half=s_half, s_pull=s_pull, s_end=s_end, broken=int(broken),
                nu=-epsl / epsg, hf=cf["hf"],
                e_grip=Eg / cf["E"] - 1, e_gauge=Eh / cf["E"] - 1,
                e_corr=Eh / (cf["E"] * cf["hf"]) - 1, e_end=Eg / (cf["E"] * cf["hf"]) - 1,
                overshoot=(s_pull - s0) / (s_end - s0) - 1)

# The beam: examples/beam/in.elastic's simply supported strip of the lattice's discs and bonds
# (normal springs only), at ny rows, nx = 100 ny / 6 discs and supports at +-(ks - 1/2) a,
# ks = round(0.43 nx) (the example's aspect ratio), under a step load P on the top disc at
# midspan, damped near critically for the lowest bending mode for BEAM["settle"] / omega_1
BEAM = dict(P=5.0, frac=0.5, settle=20.0, kappa=5.0 / 6.0)


def beam_closed_form(ny):
    """Euler-Bernoulli and Timoshenko (shear coefficient kappa = 5/6) midspan deflections of a
    simply supported beam under a central point load, with the lattice's E = 2 K / sqrt(3),
    nu = 1/3 (G = E / (2 (1 + nu)) = 3 E / 8) and the height that ny rows of spacing a carry,
    h = ny a sqrt(3)/2 (section 4); the lowest bending mode omega_1 = (pi/S)^2 sqrt(E I / mu)."""
    nx, ks = int(round(100 * ny / 6)), int(round(0.43 * 100 * ny / 6))
    d, d0 = LAT["d"], LAT["overlap"]
    E = lattice_closed_form()["E"]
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


def beam(ny, frac, opts, tmp):
    """One run of bench/accuracy/beam.lmp (its Loop time is the cost)."""
    cf = beam_closed_form(ny)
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


# The Brazilian test: examples/brazilian/in.quasistatic (its defaults: seed 1, spread 1e-6,
# rows vertical, dtfrac 0.5, transits 200), small specimens. `sample` (steps between the
# samples of the load, each the mean over them) scales so that the samples stay the same
# stretch of the loading: with 1/dtfrac, with transits and with D.
BZ = dict(D=0.2, dtfrac=0.5, transits=200, sample=50, seed=1)
BZ_DECK = os.path.join(REPO, "examples", "brazilian", "in.quasistatic")


def brazil(opts, tmp, D=None, dtfrac=None, transits=None, seed=None):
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


def no_order(q):
    """Why three values admit no Richardson extrapolation."""
    q1, q2, q3 = q
    if (q1 - q2) * (q2 - q3) <= 0:
        return "the differences change sign"
    return "the differences do not shrink fast enough for a positive order"


def richardson(h, q):
    """Richardson extrapolation of q(h) = q0 + C h^p through three points (h1 > h2 > h3, any
    ratios): (p, q0), or (None, None) where the differences change sign or p is not positive."""
    (h1, h2, h3), (q1, q2, q3) = h, q
    if (q1 - q2) * (q2 - q3) <= 0:
        return None, None
    r = (q1 - q2) / (q2 - q3)
    g = lambda p: (h1 ** p - h2 ** p) / (h2 ** p - h3 ** p)
    lo, hi = 1e-3, 20.0
    if not g(lo) < r < g(hi):
        return None, None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(mid) < r else (lo, mid)
    p = 0.5 * (lo + hi)
    C = (q2 - q3) / (h2 ** p - h3 ** p)
    return p, q3 - C * h3 ** p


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


def crack_geometry(ny):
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


def crack_plane(tmp):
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


def crack(ny, opts, tmp, ks=None, periods=None, smooth=True):
    """One run of the ny-row beam to its first crack (smooth: frictionless supports, no
    rolling moments; else the deck's own supports)."""
    g = crack_geometry(ny)
    s = g["d"] / CR["d0"]
    window = int(round(CR["window0"] / s))
    v = {"nx": g["nx"], "ny": ny, "d": repr(g["d"]), "overlap": repr(g["overlap"]),
         "spread": 0, "start": "scaled", "ks": ks or g["ks"], "gamma": repr(CR["gamma0"] * s * s),
         "window": window, "sample": window, "postcrack": "no", "out": tmp}
    if smooth:
        v.update(plane=crack_plane(tmp), supports="steel0", pairopts="rolling no")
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

# the sweeps of sections 5 and 6
BNY = (4, 6, 8, 10, 12, 16, 24, 32)          # rows, at BEAM["frac"] x entry 6
BFRAC = (1.0, 0.7, 0.5, 0.35, 0.25, 0.125)   # dt / entry 6, at 6 rows
BHALF = (1.0, 0.5, 0.25, 0.125)              # the halvings among BFRAC
BZ_DT = (0.625, 0.5, 0.3125, 0.25, 0.125)    # dtfrac, halvings 0.5 0.25 0.125
BZ_TR = (100, 200, 400, 800)                 # transits, doublings 200 400 800
BZ_D = (0.2, 0.3, 0.4, 0.5)                  # specimen diameter (m), discs of 10 mm
BZ_SEEDS = (2, 3)                            # more packings at the three smaller D
CR_NY = (4, 6, 8, 10, 12, 16, 20)            # rows of the beam's resolution sequence (even:
                                             # a top disc at midspan under the indenter)
CR_BASE = 10                                 # the deck's own beam: span and rate checks there


def new_runs(opts, tmp, which):
    """The runs of the beam (section 5) and the Brazilian test (section 6)."""
    data = {}
    t0 = datetime.datetime.now()
    if "beam" in which:
        data["beam_ny"] = [beam(n, BEAM["frac"], opts, tmp) for n in BNY]
        data["beam_dt"] = [data["beam_ny"][BNY.index(6)] if f == BEAM["frac"] else
                           beam(6, f, opts, tmp) for f in BFRAC]
        data["elapsed_beam"] = (datetime.datetime.now() - t0).total_seconds()
        t0 = datetime.datetime.now()
    if "brazil" in which:
        base = brazil(opts, tmp)
        data["bz_dt"] = [base if f == BZ["dtfrac"] else brazil(opts, tmp, dtfrac=f)
                         for f in BZ_DT]
        data["bz_tr"] = [base if t == BZ["transits"] else brazil(opts, tmp, transits=t)
                         for t in BZ_TR]
        data["bz_D"] = [base if D == BZ["D"] else brazil(opts, tmp, D=D) for D in BZ_D]
        data["bz_seeds"] = [brazil(opts, tmp, D=D, seed=sd) for D in BZ_D[:3] for sd in BZ_SEEDS]
        data["elapsed_brazil"] = (datetime.datetime.now() - t0).total_seconds()
        t0 = datetime.datetime.now()
    if "crack" in which:
        data["crack_ny"] = [crack(n, opts, tmp) for n in CR_NY]
        # the span (ks -+ 1) and the loading rate (periods 14) at 10 rows, and the deck's own
        # supports (friction, rolling moments) at the three spans
        k0 = crack_geometry(CR_BASE)["ks"]
        data["crack_ks"] = [crack(CR_BASE, opts, tmp, ks=k) for k in (k0 - 1, k0 + 1)]
        data["crack_rate"] = [crack(CR_BASE, opts, tmp, periods=14)]
        data["crack_rough"] = [crack(CR_BASE, opts, tmp, ks=k, smooth=False)
                               for k in (k0 - 1, k0, k0 + 1)]
        data["elapsed_crack"] = (datetime.datetime.now() - t0).total_seconds()
    return data


# ---------------------------------------------------------------- report


def machine():
    cpu = "unknown CPU"
    try:
        for l in open("/proc/cpuinfo"):
            if l.startswith("model name"):
                cpu = l.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{platform.node()}, {cpu}, {os.cpu_count()} cores, {platform.system()} " \
           f"{platform.release()}"


def git(*args):
    try:
        return subprocess.run(["git", "-C", REPO] + list(args), capture_output=True, text=True,
                              timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def plot(fname, title, series, xlabel_dt, ref_lines):
    """series: list of (label, steps, times, errors). Two panels: error against Loop time and
    against steps per unit (log-log), with the 1% and 0.1% lines."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for label, per, times, err in series:
        pts = [(p, t, abs(e)) for p, t, e in zip(per, times, err) if abs(e) > 0]
        ax[0].loglog([p[1] * 1e3 for p in pts], [p[2] for p in pts], "o-", label=label)
        ax[1].loglog([p[0] for p in pts], [p[2] for p in pts], "o-", label=label)
    for label, per, err in ref_lines:
        ax[1].loglog(per, [abs(e) for e in err], "k:", label=label)
    for a in ax:
        a.axhline(1e-2, color="grey", lw=0.8, ls="--")
        a.axhline(1e-3, color="grey", lw=0.8, ls="--")
        a.set_ylabel("|relative error|")
        a.grid(True, which="both", alpha=0.3)
    ax[0].set_xlabel("LAMMPS Loop time (ms)")
    ax[1].set_xlabel(xlabel_dt)
    ax[1].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(fname, dpi=110)
    plt.close(fig)
    return True


def pct(x, d=3):
    return f"{x * 100:+.{d}g}%" if x != 0 else "0"


def recommended(opts, tmp, probe_col=None, probe_osc=None):
    """The three problems at the recommended timestep: dt = REC_FRACTION x entry 6 as LAMMPS
    reports it (the collision: its smallest value, at the largest overlap, from a probe run),
    and REC_PULLOFF (even: the peak sampled) and REC_PULLOFF + 1 (odd: the peak halfway
    between samples, the worst case) steps per T/kn."""
    ccf, ocf = collision_closed_form(), oscillator_closed_form()
    probe_col = probe_col or collision(40, opts, tmp)
    probe_osc = probe_osc or oscillator(40, opts, tmp)
    c = collision(ccf["tc"] / (REC_FRACTION * probe_col["dt_stable"]), opts, tmp)
    o = oscillator(ocf["P"] / (REC_FRACTION * probe_osc["dt_stable"]), opts, tmp)
    p = [pulloff(n, opts, tmp) for n in (REC_PULLOFF, REC_PULLOFF + 1)]
    lat = lattice(6, REC_FRACTION, opts, tmp)
    return dict(col=c, osc=o, po=p, lat=lat, e6_col=probe_col["dt_stable"],
                e6_osc=probe_osc["dt_stable"])


def plugin_stamp():
    plugin = os.path.join(REPO, "build", "planedemplugin.so")
    try:
        return datetime.datetime.fromtimestamp(os.path.getmtime(plugin)).strftime(
            "%Y-%m-%d %H:%M:%S")
    except OSError:
        return "?"


def full(opts):
    start = datetime.datetime.now()
    stamp0 = plugin_stamp()
    os.makedirs(FIGS, exist_ok=True)
    doc = []
    ccf, ocf, pcf = collision_closed_form(), oscillator_closed_form(), pulloff_closed_form()
    cper = (5, 7, 10, 14, 20, 28, 40, 57, 80, 113, 160, 226, 320, 400)
    oper = (10, 14, 20, 28, 40, 57, 80, 113, 160, 226, 320, 400)
    # pull-off: odd numbers of steps per stretch put the peak halfway between samples
    pper = (3, 5, 7, 9, 13, 19, 27, 39, 55, 79, 111, 161, 401)
    # the lattice: dt as a fraction of entry 6 at 6 rows; rows at LAT_FRAC x entry 6
    LFRAC = (1.0, 0.7, 0.5, 0.35, 0.25, 0.18, 0.125, 0.09, 0.0625, 0.045, 0.03125)
    LNY = (4, 6, 8, 12, 16, 24)
    LHALF = (1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125)     # the halvings among LFRAC
    with tempfile.TemporaryDirectory() as tmp:
        col = [collision(p, opts, tmp) for p in cper]
        osc = [oscillator(p, opts, tmp) for p in oper]
        pof = [pulloff(p, opts, tmp) for p in pper]
        pspeed = [pulloff(7, opts, tmp, u=u) for u in (0.0005, 0.05, 0.5)]
        rec = recommended(opts, tmp, col[cper.index(40)], osc[oper.index(40)])
        lat_dt = [lattice(6, f, opts, tmp) for f in LFRAC]
        lat_ny = [lattice(n, LAT_FRAC, opts, tmp) for n in LNY]
        lat_dt0 = [lattice(6, f, opts, tmp, gamma=0, thold=1e-4) for f in LHALF]
        lat_load = [lattice(6, LAT_FRAC, opts, tmp, gamma=g, tload=tl, thold=th)
                    for g, tl, th in ((20, 0.01, 0.0194), (20, 0.01, 0.08), (300, 0.0025, 0.02),
                                      (300, 0.04, 0.02))]
        new = new_runs(opts, tmp, ("beam", "brazil", "crack"))
    elapsed = (datetime.datetime.now() - start).total_seconds()
    stamp1 = plugin_stamp()

    head = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--", "src")

    # figures
    plot(os.path.join(FIGS, "collision.png"), "Head-on collision (3/2-power law)",
         [(name, [c["per"] for c in col], [c["loop"] for c in col], [c[key] for c in col])
          for name, key in (("contact duration", "e_dur"), ("peak overlap", "e_peak"),
                            ("rebound speed", "e_reb"))],
         "steps per contact duration", [])
    plot(os.path.join(FIGS, "oscillator.png"), "Bonded pair: period of the normal oscillation",
         [("period", [o["per"] for o in osc], [o["loop"] for o in osc],
           [o["e_P"] for o in osc])],
         "steps per period",
         [("Verlet's dispersion, closed form", [o["per"] for o in osc],
           [o["verlet"] for o in osc])])
    plot(os.path.join(FIGS, "pulloff.png"), "Quasi-static pull-off: peak tensile force",
         [("peak force", [p["per"] for p in pof], [p["loop"] for p in pof],
           [p["e_F"] for p in pof])],
         "steps per pull-off stretch T/kn",
         [("closed-form force sampled on the grid", [p["per"] for p in pof],
           [p["sampled"] for p in pof])])

    # the lattice: the modulus and the dynamic stresses against the finest run of each sweep;
    # the local orders from successive halvings of dt (no reference needed)
    def against_finest(rows):
        fine = min(rows, key=lambda r: r["dt"])
        for r in rows:
            r["e_pull"] = r["s_pull"] / fine["s_pull"] - 1
            r["e_half"] = r["s_half"] / fine["s_half"] - 1
            r["e_mod"] = (r["s_end"] - r["s0"]) / (fine["s_end"] - fine["s0"]) - 1
    against_finest(lat_dt)
    against_finest(lat_dt0)

    def local_orders(rows, key):
        h = [r for r in rows if r["frac"] > 0.7 * LFRAC[-1] and
             any(abs(r["frac"] - f) < 0.01 * f for f in LHALF)]
        h.sort(key=lambda r: -r["dt"])
        d = [h[i][key] - h[i + 1][key] for i in range(len(h) - 1)]
        return [math.log(abs(d[i] / d[i + 1])) / math.log(h[i]["dt"] / h[i + 1]["dt"])
                if d[i] and d[i + 1] else float("nan") for i in range(len(d) - 1)]
    inv = [1.0 / r["ny"] for r in lat_ny]
    o_grip, o_gauge = (fit_order(inv, [r[k] for r in lat_ny]) for k in ("e_grip", "e_gauge"))
    plot(os.path.join(FIGS, "lattice.png"), "Lattice modulus (normal springs only): resolution",
         [(name, [r["ny"] for r in lat_ny], [r["loop"] for r in lat_ny], [r[k] for r in lat_ny])
          for name, k in (("grip strain (the example's modulus)", "e_grip"),
                          ("gauge strain", "e_gauge"),
                          ("gauge strain / height factor", "e_corr"))],
         f"rows ny (nx = 40 ny / 6, dt = {LAT_FRAC:g} x entry 6)",
         [("height factor - 1, closed form", [r["ny"] for r in lat_ny],
           [r["hf"] - 1 for r in lat_ny])])
    plot(os.path.join(FIGS, "lattice_dt.png"),
         "Lattice, 6 rows: timestep (errors against the finest run)",
         [(name, [r["per"] for r in rows], [r["loop"] for r in rows], [r[k] for r in rows])
          for name, k, rows in (
              ("modulus after the hold", "e_mod", lat_dt),
              ("stress at the end of the pull", "e_pull", lat_dt),
              ("stress half-way through the pull", "e_half", lat_dt),
              ("end of the pull, gamma = 0", "e_pull", lat_dt0),
              ("half-way, gamma = 0", "e_half", lat_dt0))],
         "entry 6 / dt", [])

    def order(rows, key, lo):
        return fit_order([r["dt"] for r in rows if r["per"] >= lo],
                         [r[key] for r in rows if r["per"] >= lo])
    o_dur, o_peak, o_reb = (order(col, k, 20) for k in ("e_dur", "e_peak", "e_reb"))
    o_osc = order(osc, "e_P", 10)
    o_po = order(pof, "e_F", 3)

    def costs(rows, key):
        s = [r["per"] for r in rows]
        t = [r["loop"] for r in rows]
        e = [r[key] for r in rows]
        return cost_to_reach(s, t, e, 1e-2), cost_to_reach(s, t, e, 1e-3)

    def frac(c, per_e6):   # the cost as a fraction of entry 6 (per_e6: units per entry 6)
        if c is None:
            return "not reached"
        return reach_prefix(c[0]) + f"{per_e6 / c[1]:.3g} x entry 6"

    col_e6 = ccf["tc"] / rec["e6_col"]       # contact duration in units of entry 6
    osc_e6 = ocf["P"] / rec["e6_osc"]        # period in units of entry 6

    w = doc.append
    w("# Accuracy: error against run time\n")
    w("Generated by `/usr/bin/python3 bench/accuracy.py` (decks in `bench/accuracy/`); "
      "`/usr/bin/python3 bench/accuracy.py --check` runs the subset that CTest runs "
      + HEAD_CTEST + "\n")
    w(f"- date: {start.strftime('%Y-%m-%d %H:%M')}, {elapsed:.0f} s for the whole report")
    w(f"- machine: {machine()}; one LAMMPS process at a time, 1 MPI rank")
    note = ""
    if dirty:
        note = (f" with uncommitted changes in src/ (the plugin: `build/planedemplugin.so` of "
                f"{stamp0}")
        note += ")" if stamp0 == stamp1 else f", rebuilt during the report, at {stamp1})"
    w(f"- commit: `{head}`{note}")
    w(f"- LAMMPS: `tools/lmp` (LAMMPS 4Feb2025 with the plugin); wall time is LAMMPS's `Loop "
      f"time` (the sum over the deck's runs), the best of {opts.repeat} runs without per-step "
      "output; the errors come from one more run with per-step output (fix print), whose own "
      "cost (several times that of simulating two discs) is not counted.\n")
    w("Every reference below is a closed form derived from the model's equations "
      "(docs/model.md), not from the code's output. For two discs the Loop time is LAMMPS's "
      "per-step overhead (0.3 to 0.5 us per step here) and nearly proportional to the number "
      "of steps, which is the portable measure of cost. \"entry 6\" is `compute pair` entry 6, "
      "the stable timestep estimate (docs/model.md; for an isolated pair the Verlet limit "
      "2/omega of its stiffest mode).\n")
    w("Observed order: least-squares slope of log|error| against log dt (the collision over "
      "the rows with at least 20 steps per contact, the others over all rows; errors below "
      "1e-9 are left out). Cost of 1% and 0.1%: the steps per unit, and the Loop time, where "
      "|error| falls below that level for good, interpolated linearly on the log-log curve "
      "between the two sweep points around it; \"by\" where the error changes sign between "
      "those two points (no interpolation: the first point below the level).\n")

    # ---- collision
    w("## 1. Head-on collision (normal springs only)\n")
    w("Two discs of radius r = 0.01 m (2600 kg/m^3 per unit thickness, m = rho pi r^2) fly at "
      "each other at 0.05 m/s each (`bench/accuracy/collision.lmp`: `damping no cohesion no "
      "tangential no`, kn = 1e11 Pa/m, the set-up of bench/bench.py). Without rotation u_n(x) = "
      "delta - kappa x^2 / 2 (kappa = 2 / r), the region is {u_n >= 0} of half-width "
      "a = sqrt(2 delta / kappa), and F = kn int (delta - kappa x^2/2) dx = 4/3 kn a delta = "
      "K delta^(3/2), K = 4/3 kn sqrt(2 / kappa). Energy conservation with m_red = m/2 and the "
      "relative speed V = 0.1 m/s gives\n")
    w(f"    delta_max = (5 m_red V^2 / (4 K))^(2/5) = {ccf['dmax']:.6e} m")
    w(f"    t_c = 2 (delta_max / V) int_0^1 (1 - x^(5/2))^(-1/2) dx = 2 x {ccf['c']:.6f} "
      f"delta_max / V = {ccf['tc']:.6e} s")
    w("    rebound speed = V (no dissipation)\n")
    w("(the integral is (2/5) B(2/5, 1/2) = (2/5) Gamma(2/5) Gamma(1/2) / Gamma(9/10); "
      "bench/bench.py and the test use 1.4716, 2.6e-5 low). Measured: the duration between "
      "the zero crossings of the overlap (interpolated linearly; the overlap is linear in time "
      "outside the contact), the peak overlap from the parabola through the three largest "
      "samples (the largest sample itself in brackets), the rebound speed at the end of the "
      "run (the discs apart).\n")
    w("| steps per contact | dt (s) | dt / entry 6 at delta_max | steps | duration error | "
      "peak overlap error | (largest sample) | rebound speed error | Loop time (ms) |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for c in col:
        w(f"| {c['per']} | {c['dt']:.3e} | {c['dt'] / rec['e6_col']:.3f} | {c['steps']} | "
          f"{pct(c['e_dur'])} | {pct(c['e_peak'])} | {pct(c['e_peak_raw'])} | "
          f"{pct(c['e_reb'])} | {c['loop'] * 1e3:.3f} |")
    w("")
    w(f"Entry 6 at the largest overlap: {rec['e6_col']:.5e} s as LAMMPS reports it (smallest "
      f"value over the contact at 40 steps per contact), {ccf['dt_stable']:.5e} s from its "
      f"formula in docs/model.md at delta_max: t_c = {col_e6:.3f} x entry 6. Entry 6 is 0 "
      "before the discs touch, so a deck that sets its timestep from it needs the contacts "
      "present (or the closed-form t_c).\n")
    w("| quantity | observed order | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    for name, key, o in (("contact duration", "e_dur", o_dur), ("peak overlap", "e_peak", o_peak),
                         ("rebound speed", "e_reb", o_reb)):
        c1, c2 = costs(col, key)
        w(f"| {name} | {o:.2f} | {fmt_cost(c1, 'steps per contact')} ({frac(c1, col_e6)}) | "
          f"{fmt_cost(c2, 'steps per contact')} ({frac(c2, col_e6)}) |")
    w("")
    c20 = col[cper.index(20)]
    w("The rebound speed converges faster than second order in this sweep, but its error "
      "depends on where the contact ends between two steps: the recommended run below, at "
      f"{rec['col']['per']:.2f} steps per contact, gives {pct(rec['col']['e_reb'])} against "
      f"{pct(c20['e_reb'])} at 20 (with an integer number of steps per contact after 2.5 "
      "steps of approach, every run of the sweep begins and ends its contact about half-way "
      "between two steps; the recommended run ends it elsewhere). Its "
      "fitted order is that of this sweep, not a property of the scheme; it stays far below "
      "the two others.\n")
    w("![collision](accuracy/collision.png)\n")

    # ---- oscillator
    d0, A = OSC["delta0"], ocf["A"]
    w("## 2. Bonded pair: small-amplitude normal oscillation\n")
    w(f"Two equal discs (r = 0.01 m, 2600 kg/m^3) are created overlapping by delta0 = {d0:g} "
      f"m at rest, with kn = {OSC['kn']:g} Pa/m and T = c = {OSC['T']:g} Pa (`damping no "
      "tangential no`; `bench/accuracy/oscillator.lmp`). They bond at setup over the region "
      "I = {u_n >= 0} of that overlap, [-a0, a0] with a0 = sqrt(2 delta0 / kappa), b = 2 a0. "
      "Disc 2 is then moved out (prescribed, 20 steps) to delta0/3, where the bond carries "
      "no force, given a relative speed V0 = A omega along the line of centres "
      f"(A = delta0/10), and both discs are integrated for {OSC['periods']} periods.\n")
    w("**The closed form.** docs/model.md's region rule is region = I u (III n II), III the "
      "region of the step before, II = {f_n >= -T}, f_n = kn u_n without dashpots. While "
      "delta <= delta0, I lies inside [-a0, a0], and the edges x = +-a0 carry f_n = "
      "kn (delta - kappa a0^2/2) = kn (delta - delta0) >= -T as long as delta0 - delta <= "
      "T / kn: the region stays [-a0, a0]. The normal force is the integral of kn u_n over "
      "it,\n")
    w("    F_n(delta) = kn int_{-a0}^{a0} (delta - kappa x^2 / 2) dx = kn (b delta - "
      "kappa a0^3 / 3)\n")
    w("linear in delta with dF_n/d delta = kn b (per unit thickness): the bond is a linear "
      "spring of stiffness k = kn b, at rest at the overlap kappa a0^2 / 6 = delta0 / 3. Two "
      "equal masses m on a spring have m_red = m/2, so\n")
    w(f"    omega = sqrt(kn b / m_red) = {ocf['omega']:.6f} rad/s,   P = 2 pi sqrt(m_red / "
      f"(kn b)) = {ocf['P']:.6e} s   (b = {ocf['b']:.6e} m, m = {M:.6f} kg/m)\n")
    lo, hi = d0 / 3 - A, d0 / 3 + A
    w(f"The overlap stays within [delta0/3 - A, delta0/3 + A] = [{lo:.3g}, {hi:.3g}] m (seen: "
      f"[{min(o['ovmin'] for o in osc):.4g}, {max(o['ovmax'] for o in osc):.4g}]): below "
      f"delta0, and the edges' tension reaches kn (delta0 - {lo:.3g}) = "
      f"{OSC['kn'] * (d0 - lo) / OSC['T']:.2f} T at most. Checked in every run: the width that "
      "`compute pair/local` p4 reports is the closed-form b (largest difference "
      f"{max(abs(o['b_err']) for o in osc):.1e} of b) and does not change over the run "
      f"(largest spread {max(o['wspread'] for o in osc):.1e} of b); the force at the rest "
      f"overlap is {max(abs(o['fn0']) for o in osc):.1e} N/m. The period is measured from the "
      "zero crossings of the relative velocity (each located by the cubic through the four "
      "samples around it), as twice the least-squares slope of the crossing times against "
      "their index.\n")
    w("Velocity Verlet on a linear spring has a closed-form error of its own: its positions "
      "obey x_{k+1} - 2 x_k + x_{k-1} = -(omega dt)^2 x_k, a sinusoid of frequency omega_h = "
      "acos(1 - (omega dt)^2 / 2) / dt, so P_h / P - 1 = -(omega dt)^2 / 24 + ... = "
      "-pi^2 / (6 N^2) for N steps per period (the column \"Verlet\"): the measured error is "
      "the integrator's, nothing else.\n")
    w("| steps per period | dt (s) | dt / entry 6 | steps | period error | Verlet P_h / P - 1 | "
      "Loop time (ms) |")
    w("| --- | --- | --- | --- | --- | --- | --- |")
    for o in osc:
        w(f"| {o['per']} | {o['dt']:.3e} | {o['frac']:.4f} | {o['steps']} | {pct(o['e_P'], 4)} | "
          f"{pct(o['verlet'], 4)} | {o['loop'] * 1e3:.3f} |")
    w("")
    w(f"Entry 6 reported by LAMMPS for this contact: {rec['e6_osc']:.6e} s (its formula in "
      f"docs/model.md at rest: {ocf['dt_stable']:.6e} s, 2/omega; LAMMPS's takes the stiffness "
      f"at the overlap the contact's speed carries it to): "
      f"P = {osc_e6:.4f} x entry 6, so f x entry 6 is {osc_e6:.3f} / f steps per period.\n")
    c1, c2 = costs(osc, "e_P")
    w("| quantity | observed order | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    w(f"| period | {o_osc:.3f} | {fmt_cost(c1, 'steps per period')} ({frac(c1, osc_e6)}) | "
      f"{fmt_cost(c2, 'steps per period')} ({frac(c2, osc_e6)}) |")
    w("\n![oscillator](accuracy/oscillator.png)\n")

    # ---- pull-off
    w("## 3. Quasi-static pull-off\n")
    w("The set-up of `PullOff.LargestTensileForceMatchesClosedForm` "
      "(unittest/lammps/test_closed_forms.cpp), in `bench/accuracy/pulloff.lmp`: two discs of "
      f"r = 0.01 m, kn = {PO['kn']:g} Pa/m, ks = kn/2, mu = 0.5, T = c = {PO['T']:g} Pa, "
      "no damping; disc 1 held, disc 2 (prescribed, fix move) pressed in from touching to "
      f"delta = D = T/kn = {pcf['D']:g} m in N steps at u = {PO['u']:g} m/s, then pulled out "
      "at the same speed until the bond breaks. Pulled to delta = -s (0 < s < D), the region "
      "is II = {f_n >= -T}, |x| <= a(s) = sqrt(2 (D - s) / kappa), which lies inside the "
      "bonded region, and the tension is F(s) = kn a (2 D + 4 s) / 3, largest at s = D/2:\n")
    w(f"    F_max = 4/3 T sqrt(T / (kn kappa)) = {pcf['F']:.6f} N/m\n")
    w("The same peak holds for any bond formed at an overlap of at least D/2. Without "
      "dashpots the law has no rate, and with prescribed positions the force at every sample "
      "is the closed form at that overlap: the only error is that the samples delta_k = "
      "D - k D/N miss the peak. An odd N puts the peak halfway between two samples, the worst "
      "case, -3/(8 N^2) to leading order (F''/F = -3/D^2 at the peak); an even N samples it "
      "exactly. The timestep enters only through the pull per step u dt = D / N, so the "
      "pulling speed and dt are one variable, and entry 6 (the discs' dynamics) plays no "
      "part. (Derived, not run: with free discs and no dashpots the peak is the same, "
      "reached when the stretch first passes D/2, since the parts torn off before do not "
      "come back; there too only its sampling depends on dt.)\n")
    w("| steps per D | dt (s) | steps | peak force error | closed form on the same grid | "
      "Loop time (ms) |")
    w("| --- | --- | --- | --- | --- | --- |")
    for p in pof:
        w(f"| {p['per']} | {p['dt']:.3e} | {p['steps']} | {pct(p['e_F'], 4)} | "
          f"{pct(p['sampled'], 4)} | {p['loop'] * 1e3:.3f} |")
    w("")
    w("Pulling speed at a fixed number of steps per D (N = 7), and an even N:\n")
    w("| u (m/s) | dt (s) | steps per D | peak force error |")
    w("| --- | --- | --- | --- |")
    for p in [pof[pper.index(7)]] + pspeed + [rec["po"][0]]:
        w(f"| {p['u']:g} | {p['dt']:.3e} | {p['per']} | {p['e_F']:+.6e} |")
    w("")
    c1, c2 = costs(pof, "e_F")
    w("| quantity | observed order | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    w(f"| peak tensile force (odd N) | {o_po:.3f} | {fmt_cost(c1, 'steps per D')} | "
      f"{fmt_cost(c2, 'steps per D')} |")
    w("\n![pulloff](accuracy/pulloff.png)\n")

    # ---- lattice modulus
    lcf = lattice_closed_form(6)
    l6 = lat_ny[LNY.index(6)]
    w("## 4. Elastic strip: the lattice modulus against its closed form\n")
    w("The strip of `examples/tension/in.tension -var tangential no` (10 mm discs in hexagonal "
      "rows, bonded at an overlap of 2 um, sandstone.plane: kn = 1e12 Pa/m, T = 2e6 Pa; normal "
      "springs only), in `bench/accuracy/lattice.lmp`, at ny rows of nx = 40 ny / 6 discs "
      "(the example's aspect ratio; nx = 40, ny = 6 is the example). The two outermost columns "
      "at each end are grips; the right one is pulled at a constant speed to a strain of "
      f"{LAT['strain']:g} in tload, then held for thold while fix viscous gamma damps the "
      "rest; the stress is the grip force over H + d (H between the bottom and top row "
      "centres), the strain that of the grips' distance (the example's modulus) or that of "
      "two slabs at x = -L/4 and L/4 (the gauge, away from the grips). Made for a sweep in dt "
      "and size, the deck differs from the example in three ways: it starts from the relaxed "
      "state exactly (the discs bond at the initial overlap, then every position is scaled so "
      "that each bond sits at its force-free overlap overlap/3; the stress there is "
      f"{l6['s0']:.1e} Pa), it has no dashpots (`damping no`: the damping is gamma alone), and "
      "its times and damping are physical: dt = tload / ceil(tload / (f x entry 6)), so that "
      f"every run samples the same times, and tload = {LAT['tload']:g} s x ny/6, thold = "
      f"{LAT['thold']:g} s x ny/6, gamma = {LAT['gamma']:g} N s/m^2 x 6/ny (the strip's slowest "
      "mode, its bending, goes as 1/ny at a fixed aspect ratio; gamma damps it near "
      "critically).\n")
    w("**The closed form.** With the bonded region fixed (its edges stay below T), a bond is a "
      "linear spring K = kn b, b = 2 sqrt(2 overlap / kappa) (section 2), and a triangular "
      "lattice of central springs K has the plane modulus and Poisson ratio\n")
    w(f"    E = 2 K / sqrt(3) = {lcf['E']:.6e} Pa,   nu = 1/3   (K = {lcf['K']:.6e} N/m per "
      f"unit thickness, b = {lcf['b']:.3e} m)\n")
    w("Under uniaxial stress the strain eps along the rows and -eps/3 across them leaves the "
      "bonds at +-60 degrees unstretched (eps cos^2 60 - eps/3 sin^2 60 = 0): the free top "
      "and bottom rows carry no force across, uniform strain is exact for the finite strip "
      "away from the grips, and each row carries K a eps. The ny rows of spacing a (at rest: "
      "d - overlap/3) then carry ny a sqrt(3)/2 of height, not the H + d = (ny - 1) a0 "
      "sqrt(3)/2 + d that the stress divides by: the measured modulus is E times the height "
      "factor\n")
    w("    f_h(ny) = ny a sqrt(3)/2 / ((ny - 1) a0 sqrt(3)/2 + d)   (a0 = d - overlap; 0.1340 a "
      "of height too many, -0.155/ny to leading order)\n")
    w(f"a closed-form property of the stress convention ({lattice_closed_form(4)['hf']:.5f} at "
      f"4 rows, {lcf['hf']:.5f} at 6, {lattice_closed_form(24)['hf']:.5f} at 24), not an "
      "error of the model. The grips add the rest: they hold the ends' width (no lateral "
      "contraction there, so the ends are stiffer) and their rigid discs are part of the "
      "length over which the strain is taken.\n")
    w(f"**Resolution** (dt = {LAT_FRAC:g} x entry 6): errors against E; the last column "
      "divides the gauge modulus by the closed-form height factor as well, which leaves what "
      "the discretisation does not explain.\n")
    w("| rows ny | discs nx | discs | steps | Loop time (s) | f_h - 1 | modulus (grip strain) | "
      "modulus (gauge) | gauge / f_h | grip / f_h (grips' share) | Poisson ratio (gauge) |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in lat_ny:
        w(f"| {r['ny']} | {r['nx']} | {r['n']} | {r['steps']} | {r['loop']:.3f} | "
          f"{pct(r['hf'] - 1, 4)} | {pct(r['e_grip'], 4)} | {pct(r['e_gauge'], 4)} | "
          f"{pct(r['e_corr'], 3)} | {pct(r['e_end'], 4)} | {r['nu']:.5f} |")
    w("")
    g1, g2 = (cost_to_reach([r["ny"] for r in lat_ny], [r["loop"] for r in lat_ny],
                            [r["e_grip"] for r in lat_ny], t) for t in (1e-2, 1e-3))
    h1, h2 = (cost_to_reach([r["ny"] for r in lat_ny], [r["loop"] for r in lat_ny],
                            [r["e_gauge"] for r in lat_ny], t) for t in (1e-2, 1e-3))
    c1, c2 = (cost_to_reach([r["ny"] for r in lat_ny], [r["loop"] for r in lat_ny],
                            [r["e_corr"] for r in lat_ny], t) for t in (1e-2, 1e-3))
    w("| modulus | observed order in 1/ny | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    flips = any(a["e_grip"] * b["e_grip"] < 0 for a, b in zip(lat_ny, lat_ny[1:]))
    w(f"| grip strain (the example's) | {'none: changes sign' if flips else f'{o_grip:.2f}'} | "
      f"{fmt_cost(g1, 'rows')} | {fmt_cost(g2, 'rows')} |")
    w(f"| gauge strain | {o_gauge:.2f} | {fmt_cost(h1, 'rows')} | {fmt_cost(h2, 'rows')} |")
    w(f"| gauge strain / f_h | - | {fmt_cost(c1, 'rows')} | {fmt_cost(c2, 'rows')} |")
    w("")
    ends = [r["e_end"] for r in lat_ny]
    w("(cost: Loop time of the whole deck, one run without per-step output; interpolation in "
      "ny as for the steps above). The gauge modulus is the closed form times f_h to "
      f"{max(abs(r['e_corr']) for r in lat_ny) * 100:.2g}% or better at every resolution: the "
      "discretisation error of the lattice modulus measured away from the grips is the stress "
      "convention's height, first order in 1/ny, and the model adds nothing measurable. The "
      f"grips' share (grip strain / f_h) falls from {pct(ends[0], 3)} at {LNY[0]} rows to "
      f"{pct(ends[-1], 3)} at {LNY[-1]}, more slowly than 1/ny (the rigid grip discs are a "
      "fraction 1/nx of the length, the held width of the ends a fixed fraction at a fixed "
      "aspect ratio). The example's modulus (grip strain) has the two errors of opposite sign, "
      "the height (-) and the grips (+): it lies within 1% of E from about 4 rows on because "
      "they partly cancel, crosses zero between 12 and 16 rows and grows again, so that its "
      "0.1% is no convergence. To measure the lattice's own modulus, divide the grip force "
      "by ny a sqrt(3)/2 and take the gauge strain.\n")
    w("![lattice: resolution](accuracy/lattice.png)\n")
    rho = M_LAT / (LAT["d"] ** 2 * math.sqrt(3) / 2)
    P_ax = 2 * (40 - 2) * LAT["d"] / math.sqrt(lcf["E"] / rho)
    w(f"**Timestep** (6 rows, dt = f x entry 6; entry 6 = {l6['e6']:.6e} s for this strip, "
      "normal springs only and no dashpots; the example's own dt, 0.3 x its entry 6 with "
      f"tangential springs, is 3.2408e-06 s = {3.24082483077828e-06 / l6['e6']:.3f} x this "
      "one). Errors against the finest run of the sweep: the modulus after the hold, and the "
      "stresses at the end of the pull and half-way through it, a dynamic state (the grip "
      "starts at a constant speed, which sends a stress wave along the strip, and stops "
      "there). The observed order is taken from successive halvings of dt "
      f"({', '.join(f'{f:g}' for f in LHALF)} x entry 6), without a reference: "
      "log(|q(2h) - q(h)| / |q(h) - q(h/2)|) / log 2, one value per triple, coarse to fine. "
      "The same pull without any damping (gamma = 0, hold left out) shows the dynamic "
      "stress of an undamped strip.\n")
    w("| f = dt / entry 6 | dt (s) | steps | Loop time (s) | modulus (grip) against E | "
      "modulus against the finest dt | stress, end of pull | stress, half-way |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in lat_dt:
        w(f"| {r['frac']:.4f} | {r['dt']:.4e} | {r['steps']} | {r['loop']:.3f} | "
          f"{pct(r['e_grip'], 6)} | {r['e_mod']:+.2e} | {r['e_pull']:+.3e} | "
          f"{r['e_half']:+.3e} |")
    w("")
    w("gamma = 0:\n")
    w("| f = dt / entry 6 | dt (s) | Loop time (s) | stress, end of pull | stress, half-way |")
    w("| --- | --- | --- | --- | --- |")
    for r in lat_dt0:
        w(f"| {r['frac']:.4f} | {r['dt']:.4e} | {r['loop']:.3f} | {r['e_pull']:+.3e} | "
          f"{r['e_half']:+.3e} |")
    w("")

    def c12(rows, key):
        return [cost_to_reach([r["per"] for r in rows], [r["loop"] for r in rows],
                              [r[key] for r in rows], t) for t in (1e-2, 1e-3)]
    fr = lambda c: "not reached" if c is None else \
        (reach_prefix(c[0]) + f"{1 / c[1]:.3g} x entry 6, {c[2]:.3g} s")
    lo = lambda rows, key: ", ".join(f"{x:.2f}" for x in local_orders(rows, key))
    w("| quantity | local orders in dt, coarse to fine | largest error | 1% reached at | "
      "0.1% reached at |")
    w("| --- | --- | --- | --- | --- |")
    for name, key, rows in (("modulus after the hold", "e_mod", lat_dt),
                            ("stress at the end of the pull", "e_pull", lat_dt),
                            ("stress half-way through the pull", "e_half", lat_dt),
                            ("end of the pull, gamma = 0", "e_pull", lat_dt0),
                            ("half-way, gamma = 0", "e_half", lat_dt0)):
        a, b = c12(rows, key)
        w(f"| {name} | {lo(rows, key)} | {max(abs(r[key]) for r in rows):.2e} | {fr(a)} | "
          f"{fr(b)} |")
    w("")
    w("The quasi-static modulus does not depend on dt: it moves by "
      f"{max(abs(r['e_mod']) for r in lat_dt):.1e} at most over the sweep (what is left of the "
      "transient; its local orders are noise), since a static state is a fixed point of "
      "velocity Verlet whatever the step. What the timestep changes is the "
      "dynamics on the way, and there the error is small at any stable dt: the strip's "
      "response is carried by its slow modes (the axial one: 2 L / c = "
      f"{P_ax * 1e3:.2f} ms for the L = 38 d between the grips, c = sqrt(E / rho), rho = "
      "m / (a^2 sqrt(3)/2), some "
      f"{P_ax / l6['e6']:.0f} x entry 6), and gamma damps the disc-scale modes that the grip's "
      "start excites. Damped, the end-of-pull stress converges at second order at the "
      "coarse steps and more slowly at the fine ones, where the differences are of order "
      "1e-7 of the stress (not isolated: LAMMPS computes velocity-dependent forces, here fix "
      "viscous, from the half-step velocity, which is first order in dt). Undamped, the "
      "disc-scale modes stay, their phase at a given time depends on dt, and the stresses "
      "approach their limit irregularly (the local orders above), with errors up to "
      f"{max(abs(r['e_pull']) for r in lat_dt0):.1e} (end of the pull) and "
      f"{max(abs(r['e_half']) for r in lat_dt0):.1e} (half-way) of the stress, still below 1%. "
      "The cost of an elastic strip is set by the stability limit and by the number "
      "of rows, not by accuracy in dt.\n")
    w("![lattice: timestep](accuracy/lattice_dt.png)\n")
    w("**Loading and settling** (6 rows, dt = 0.3 x entry 6): what the rate of loading and "
      "the damping do to the measured modulus, and the stress overshoot at the end of the "
      "pull against the settled stress.\n")
    w("| gamma (N s/m^2) | tload (s) | thold (s) | modulus (grip) against E | stress at the end "
      "of the pull / stress at the end of the hold - 1 |")
    w("| --- | --- | --- | --- | --- |")
    for r in lat_load:
        w(f"| {r['gamma']:g} | {r['tload']:g} | {r['thold']:g} | {pct(r['e_grip'], 4)} | "
          f"{pct(r['overshoot'], 3)} |")
    w("")
    w("gamma = 20 with a hold of 0.0194 s is the example's damping and hold (6000 steps of "
      f"its dt): there the strip has not settled ({1 + lat_load[0]['e_grip']:.5f} x E, "
      f"{1 + lat_load[1]['e_grip']:.5f} after 0.08 s, against the settled "
      f"{1 + l6['e_grip']:.5f} at gamma = {LAT['gamma']:g}). The example's own printed ratio "
      "(0.9969 in examples/tension/README.md, with its own relaxation and dashpots) is such "
      "an unsettled value. Settled, the modulus does not depend on the loading rate (tload "
      "0.0025 and 0.04 s above); the overshoot at the end of the pull does.\n")
    new_lines, new_rows = new_sections(new)
    for key in ("beam", "brazil", "crack"):
        for line in new_lines[key]:
            w(line)

    # ---- the law's integration (core only: docs/quadrature.md, bench/quadrature.py)
    w("## 7. The law's integration: exact against N-point quadrature\n")
    w("Core only, without LAMMPS: [quadrature.md](quadrature.md) (`bench/quadrature.py`, "
      "`build/quadrature_bench`) drives the kernel and the same law on N midpoint elements with "
      "their own state (as PFC's flat joint does; N = 2 to 4096) along a compressed, a partly "
      "broken and a sliding contact, and plots the error in F_n, F_s and M against ns per step. "
      "The kernel is exact to round-off in F_n and M at the cost of a few tens of elements; "
      "the elements converge at second order on a compressed contact and at first order on a "
      "breaking bond (a staircase).\n")

    # ---- summary
    rc, ro, rp = rec["col"], rec["osc"], rec["po"]
    w("## Summary and recommended timestep\n")
    w("Until now the docs recommended no timestep (examples/brazilian and "
      "examples/common/bonded_strip.lmp, shared by the beam and tension decks, use 0.3 x "
      "entry 6; examples/collapse and examples/repose a fixed 5e-6 s; "
      "examples/collision/in.threshold 1/400 of the contact duration). The recommendation "
      f"here: **dt = {REC_FRACTION:g} x entry 6** (for a collision, entry 6 at the largest "
      f"overlap: about t_c / {col_e6 / REC_FRACTION:.0f}), and under prescribed quasi-static "
      f"loading a displacement per step of at most **T/kn / {REC_PULLOFF}**. Measured there "
      "(`--check` and CTest test these runs):\n")
    w("| problem | observed order | 1% at | 0.1% at | recommended dt | error there |")
    w("| --- | --- | --- | --- | --- | --- |")
    cd1, cd2 = costs(col, "e_dur")
    co1, co2 = costs(osc, "e_P")
    cp1, cp2 = costs(pof, "e_F")
    w(f"| collision: contact duration | {o_dur:.2f} | {frac(cd1, col_e6)}, "
      f"{fmt_cost(cd1, 'steps per contact')} | {frac(cd2, col_e6)}, "
      f"{fmt_cost(cd2, 'steps per contact')} | {REC_FRACTION:g} x entry 6 = "
      f"{rc['per']:.1f} steps per contact, {rc['loop'] * 1e3:.3g} ms | duration "
      f"{pct(rc['e_dur'])}, peak overlap {pct(rc['e_peak'])}, rebound {pct(rc['e_reb'])} |")
    w(f"| bonded oscillator: period | {o_osc:.2f} | {frac(co1, osc_e6)}, "
      f"{fmt_cost(co1, 'steps per period')} | {frac(co2, osc_e6)}, "
      f"{fmt_cost(co2, 'steps per period')} | {REC_FRACTION:g} x entry 6 = "
      f"{ro['per']:.1f} steps per period, {ro['loop'] * 1e3:.3g} ms | {pct(ro['e_P'])} |")
    w(f"| pull-off: peak force | {o_po:.2f} | {fmt_cost(cp1, 'steps per D')} | "
      f"{fmt_cost(cp2, 'steps per D')} | T/kn / {REC_PULLOFF} per step | "
      f"{pct(rp[1]['e_F'])} at N = {rp[1]['per']} (odd, worst case), {rp[0]['e_F']:+.0e} at "
      f"N = {rp[0]['per']} |")
    rl = rec["lat"]
    w(f"| elastic strip: lattice modulus | in dt none (quasi-static; dynamic stress: local "
      f"orders {lo(lat_dt, 'e_pull')}); in 1/ny {o_gauge:.2f} (gauge) | {fmt_cost(h1, 'rows')} (gauge), "
      f"{fmt_cost(g1, 'rows')} (grips) | {fmt_cost(h2, 'rows')} (gauge) | "
      f"{REC_FRACTION:g} x entry 6 ({LAT_FRAC:g} as good), 6 rows: {rl['loop']:.3g} s | grip "
      f"modulus {pct(rl['e_grip'])}, gauge {pct(rl['e_gauge'])}, gauge / f_h "
      f"{pct(rl['e_corr'])} |")
    w(new_rows["beam"])
    w(new_rows["brazil"])
    w(new_rows["crack"])
    w("")
    e03 = -math.pi ** 2 / (6 * (osc_e6 / 0.3) ** 2)
    w(f"The collision and the bonded oscillator are second order in dt, as velocity Verlet "
      "should be; the pull-off's order 2 is that of sampling a smooth maximum (with "
      "prescribed positions nothing is integrated). At "
      f"{REC_FRACTION:g} x entry 6 the collision and the bonded oscillator are resolved to "
      f"about 0.1-0.2%, at least 5 times below 1%; 0.1% needs about {float(frac(cd2, col_e6).split()[0]):.2g} "
      f"(collision) and {float(frac(co2, osc_e6).split()[0]):.2g} (bond) x entry 6. The "
      f"examples' 0.3 x entry 6 gives {osc_e6 / 0.3:.1f} steps per period of an isolated bond: "
      f"a period error of {pct(e03, 2)} (Verlet's closed form above), more than 1%: a "
      "stability margin rather than an accuracy target. In a packing, entry 6 is a Gershgorin "
      "bound over each disc's contacts (docs/model.md), below 2/omega of any single "
      "contact, so the same fraction resolves each contact's own oscillation at least as well "
      "as here.\n")
    open(DOC, "w").write("\n".join(doc) + "\n")
    print(f"wrote {DOC} and {FIGS}/*.png in {elapsed:.0f} s")

def local_orders_of(rows, key, hs, hkey="frac"):
    """Observed orders from successive halvings (rows at the values hs of hkey), without a
    reference: log(|q(2h) - q(h)| / |q(h) - q(h/2)|) / log(2), coarse to fine."""
    h = sorted([r for r in rows if any(abs(r[hkey] - x) < 0.01 * x for x in hs)],
               key=lambda r: -r[hkey])
    d = [h[i][key] - h[i + 1][key] for i in range(len(h) - 1)]
    return [math.log(abs(d[i] / d[i + 1])) / math.log(h[i][hkey] / h[i + 1][hkey])
            if d[i] and d[i + 1] else float("nan") for i in range(len(d) - 1)]


def fmt_reach(c, unit, fmt="{:.3g}"):
    if c is None:
        return "not reached"
    tag, s, t = c
    return reach_prefix(tag) + fmt.format(s) + f" {unit}, {t:.3g} s"


def beam_section(data):
    """Section 5: lines of docs/accuracy.md and the summary row."""
    out = []
    w = out.append
    rows, rdt = data["beam_ny"], data["beam_dt"]
    c6 = beam_closed_form(6)
    r6 = rows[BNY.index(6)]
    w("## 5. Elastic beam: midspan deflection against Euler-Bernoulli and Timoshenko\n")
    w("The beam of `examples/beam/in.elastic` (a simply supported strip of the 10 mm bonded "
      "discs of section 4 under a small load at midspan), in `bench/accuracy/beam.lmp`, at ny "
      "rows of nx = 100 ny / 6 discs with the supports under the bottom-row discs at "
      "x = +-(ks - 1/2) a, ks = round(0.43 x 100 ny / 6) (the example's aspect ratio; ny = 6, "
      "nx = 100, ks = 43 is the example). Made for a sweep in dt and size, as the strip of "
      "section 4: normal springs only and no dashpots (`tangential no damping no`), the exact "
      "relaxed start (the positions scaled to the force-free overlap), the supports two "
      "bottom-row discs held in y (rollers, free in x, without a contact of their own), the "
      f"load P = {BEAM['P']:g} N/m on the top disc at midspan from the start, and fix viscous "
      "gamma = 2 m omega_1 (critical for the lowest bending mode, omega_1 = (pi/S)^2 "
      "sqrt(E I / mu), mu = ny m / a the mass per length) over a hold of "
      f"{BEAM['settle']:g} / omega_1 ({c6['thold']:.4f} s at 6 rows); dt = thold / (4 "
      "ceil(thold / (4 f x entry 6))), so that every run samples the same times. The "
      "deflection is that of in.elastic: the midspan bottom discs against the supports. "
      f"P is a tenth of in.elastic's 50 N/m: at 50 N/m the bending stretches the bottom bonds' "
      "edges past T/kn and the regions shrink; here the summed width of all bonded regions "
      "(`compute pair/local` p4) is unchanged over every run (largest relative change "
      f"{max(abs(r['wchange']) for r in rows + rdt):.1e}) and no bond breaks: the beam is the "
      "linear lattice of section 4.\n")
    w("**The closed form.** With the lattice's E = 2 K / sqrt(3) = "
      f"{c6['E']:.6e} Pa and nu = 1/3 (section 4; G = E / (2 (1 + nu)) = 3 E / 8), the height "
      "that ny rows of spacing a carry, h = ny a sqrt(3)/2 (section 4's gauge modulus is E to "
      "0.004% with it), I = h^3 / 12 and the span S between the supports:\n")
    w("    Euler-Bernoulli:  w_EB = P S^3 / (48 E I)")
    w("    Timoshenko:       w_T  = w_EB + P S / (4 k G h),  k = 5/6:  w_T / w_EB = 1 + "
      "(E / (k G)) (h/S)^2 = 1 + 3.2 (h/S)^2\n")
    w(f"(at 6 rows S = {c6['S']:.6f} m, h = {c6['h']:.6f} m, S/h = {c6['S'] / c6['h']:.3f}, "
      f"w_EB = {c6['dEB']:.6e} m, shear share {pct(c6['shear'], 4)}; the shear share is the "
      "same at every ny to the rounding of ks, since the aspect ratio is fixed). Both are beam "
      "theories: the plane-stress solution of a point-loaded strip differs from Timoshenko "
      "by terms of order (h/S)^2 as well (the load's local field, the supports at the bottom "
      "fibre), so that neither is the continuum limit of this sweep. That limit is taken "
      "from the runs: a Richardson extrapolation in 1/ny of w / w_T, q(ny) = q_inf + "
      "C ny^-p, through the three finest resolutions (p solved from their differences).\n")
    qs = [r["defl"] / r["cf"]["dT"] for r in rows]
    ps = [richardson([1.0 / rows[i + k]["ny"] for k in range(3)], qs[i:i + 3])
          for i in range(len(rows) - 2)]
    p_fin, q_inf = ps[-1]
    for r, q in zip(rows, qs):
        r["e_inf"] = q / q_inf - 1 if q_inf else float("nan")
    w("**Resolution** (dt = " f"{BEAM['frac']:g} x entry 6; the static deflection does not "
      "depend on dt, see below). Settling: the deflection at 3/4 of the hold against its "
      "end.\n")
    w("| rows ny | discs nx | discs | steps | Loop time (s) | deflection (m) | w / w_EB | "
      "against w_EB | against w_T | against the extrapolated limit | settling |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        w(f"| {r['ny']} | {r['nx']} | {r['n']} | {r['steps']} | {r['loop']:.3f} | "
          f"{r['defl']:.9e} | {r['ratio']:.5f} | {pct(r['e_EB'], 4)} | {pct(r['e_T'], 4)} | "
          f"{pct(r['e_inf'], 3)} | {r['settle']:+.1e} |")
    w("")
    w("Richardson in 1/ny of w / w_T, per triple of successive resolutions (coarse to fine): "
      "orders " + ", ".join(f"{p:.3f}" if p else "none" for p, _ in ps) + "; limits " +
      ", ".join(f"{q:.6f}" if q else "none" for _, q in ps) + ". The finest triple gives "
      f"w / w_T -> {q_inf:.6f} (w / w_EB -> {q_inf * (1 + rows[-1]['cf']['shear']):.6f} at "
      f"{rows[-1]['ny']} rows' span), {pct(q_inf - 1, 3)} from Timoshenko.\n")
    ny = [r["ny"] for r in rows]
    lt = [r["loop"] for r in rows]
    w("| deflection against | observed order in 1/ny | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    o_T = fit_order([1.0 / n for n in ny], [r["e_T"] for r in rows])
    o_inf = fit_order([1.0 / n for n in ny], [r["e_inf"] for r in rows])
    res = {}
    for name, key, o in (("Euler-Bernoulli", "e_EB", None), ("Timoshenko", "e_T", o_T),
                         ("the extrapolated limit", "e_inf", o_inf)):
        c1, c2 = (cost_to_reach(ny, lt, [r[key] for r in rows], t) for t in (1e-2, 1e-3))
        res[key] = (c1, c2)
        ot = f"{o:.2f} (least squares, all rows)" if o is not None else \
            f"none: tends to the shear share {pct(c6['shear'], 3)}"
        if key == "e_T":    # Timoshenko is not the limit: its error tends to the limit's offset
            ot = f"{o:.2f}: an apparent slope (least squares, all rows; the error tends to " \
                f"{pct(q_inf - 1, 3)}, not to 0)"
        fin = f" (finest: {pct(rows[-1][key], 3)} at {rows[-1]['ny']} rows)"
        w(f"| {name} | {ot} | {fmt_reach(c1, 'rows')}{'' if c1 else fin} | "
          f"{fmt_reach(c2, 'rows')}{'' if c2 else fin} |")
    w("")
    ny01 = t01 = None
    if p_fin and abs(rows[-1]["e_inf"]) > 1e-3:     # where 0.1% of the limit lies, by C ny^-p
        ny01 = rows[-1]["ny"] * (abs(rows[-1]["e_inf"]) / 1e-3) ** (1 / p_fin)
        t01 = rows[-1]["loop"] * (ny01 / rows[-1]["ny"]) ** 3
    w("(cost: Loop time of the whole deck, interpolated in ny as in section 4; it grows as "
      "ny^3, ny^2 discs for a hold proportional to the bending period, proportional to ny at "
      "a fixed aspect ratio.) At a fixed aspect ratio the beam never reaches Euler-Bernoulli: "
      "the deflection tends to the continuum's, which has the shear share of Timoshenko "
      f"({pct(c6['shear'], 3)}) and {'a little more' if q_inf > 1 else 'a little less'} "
      f"({pct(q_inf - 1, 3)} against Timoshenko by the extrapolation; the plane-stress "
      "corrections to the beam theory are of order (h/S)^2 = "
      f"{(c6['h'] / c6['S']) ** 2:.2e}). The discreteness error of a few rows is large and "
      "falls as about 1/ny^2: "
      f"{pct(rows[0]['e_T'], 3)} against Timoshenko at {rows[0]['ny']} rows, "
      f"{pct(r6['e_T'], 3)} at 6 (in.elastic's section), {pct(rows[-1]['e_T'], 3)} at "
      f"{rows[-1]['ny']}" + (
          f"; 0.1% of the limit would take about {ny01:.0f} rows by the finest triple's "
          f"C ny^-p, some {t01:.2g} s by the ny^3 cost" if ny01 else "") +
      ". examples/beam's 1.145 (README) is a different comparison: "
      "tangential springs as well, the modulus 2.7428e8 Pa that examples/tension measures "
      "with its grips (its own errors: section 4), and h = H + d; here, with the lattice's "
      f"closed-form E and h, the same 6-row beam gives w / w_EB = {r6['ratio']:.5f}.\n")
    w("![beam: resolution](accuracy/beam.png)\n")
    # ---- timestep
    fine = min(rdt, key=lambda r: r["dt"])
    for r in rdt:
        r["e_stat"] = r["defl"] / fine["defl"] - 1
        r["e_q"] = r["dq"] / fine["dq"] - 1
    lo_s = local_orders_of(rdt, "defl", BHALF)
    lo_q = local_orders_of(rdt, "dq", BHALF)
    w(f"**Timestep** (6 rows, dt = f x entry 6, entry 6 = {r6['e6']:.6e} s; errors against "
      "the finest run): the deflection at the end of the hold (static) and at a quarter of "
      "it (t = 5 / omega_1, a dynamic state: the beam is still moving towards its rest, at "
      f"{pct(fine['dq'] / fine['defl'] - 1, 3)} of it). Local orders from the halvings "
      f"({', '.join(f'{f:g}' for f in BHALF)} x entry 6), as in section 4.\n")
    w("| f = dt / entry 6 | dt (s) | steps | Loop time (s) | deflection (m) | against the "
      "finest dt | at a quarter of the hold, against the finest dt |")
    w("| --- | --- | --- | --- | --- | --- | --- |")
    for r in rdt:
        w(f"| {r['frac']:.4f} | {r['dt']:.4e} | {r['steps']} | {r['loop']:.3f} | "
          f"{r['defl']:.9e} | {r['e_stat']:+.2e} | {r['e_q']:+.3e} |")
    w("")
    fmt_lo = lambda v: ", ".join(f"{x:.2f}" for x in v)
    w(f"Local orders, coarse to fine: static {fmt_lo(lo_s)}; at a quarter of the hold "
      f"{fmt_lo(lo_q)}. The static deflection moves by "
      f"{max(abs(r['e_stat']) for r in rdt):.1e} at most over the sweep, what is left of the "
      "transient (settling column above): the static state is a fixed point of velocity "
      "Verlet at any dt, and with the regions fixed the lattice is linear, so the timestep "
      "has no share in the error against the beam theories. In the dynamic state the "
      f"differences are at most {max(abs(r['e_q']) for r in rdt):.1e} of the deflection, "
      "first order (LAMMPS's fix viscous takes the half-step velocity). Recommended: any "
      f"stable dt for the static deflection (here {BEAM['frac']:g} x entry 6 for the sweep); "
      f"the recommended {REC_FRACTION:g} x entry 6 costs 5 times as much for the same "
      "number (CTest `accuracy_beam` checks it at 4 rows). The accuracy of a beam is set by "
      "its rows.\n")
    w("![beam: timestep](accuracy/beam_dt.png)\n")
    c1T, c2T = res["e_T"]
    c1i, c2i = res["e_inf"]
    row = (f"| elastic beam: midspan deflection | in dt none (static; at a quarter of the "
           f"hold local orders {fmt_lo(lo_q)}); in 1/ny {o_inf:.2f} (against the extrapolated limit) | "
           f"{fmt_reach(c1T, 'rows')} (w_T), {fmt_reach(c1i, 'rows')} (limit); w_EB not "
           f"reached ({pct(rows[-1]['e_EB'], 3)} at {rows[-1]['ny']} rows) | "
           f"{fmt_reach(c2T, 'rows')} (w_T), {fmt_reach(c2i, 'rows')} (limit; "
           f"{pct(rows[-1]['e_inf'], 3)} at {rows[-1]['ny']} rows"
           + (f", about {ny01:.0f} rows by extrapolation" if ny01 else "") + ") | any stable dt "
           f"({BEAM['frac']:g} x entry 6 here); rows decide | 6 rows: w / w_EB "
           f"{r6['ratio']:.4f}, against w_T {pct(r6['e_T'], 3)}, {r6['loop']:.3g} s |")
    return out, row, dict(q_inf=q_inf, p=p_fin)


def brazil_section(data):
    out = []
    w = out.append
    for key in ("bz_dt", "bz_tr", "bz_D"):   # the base run is in all three: one copy each
        data[key] = [dict(r) for r in data[key]]
    seqs = (("timestep", "bz_dt", "dtfrac", lambda r: r["dt"], "dt (s)", BZ_DT[1:2] + BZ_DT[3:]),
            ("jaw speed", "bz_tr", "transits", lambda r: r["speed"], "jaw speed (m/s)",
             BZ_TR[1:]),
            ("resolution", "bz_D", "D", lambda r: LAT["d"] / r["D"], "d / D", BZ_D[1:]))
    w("## 6. A failure observable: the Brazilian strength, Richardson-extrapolated\n")
    w("`examples/brazilian/in.quasistatic` (README, section \"Quasi-static test: a material "
      "constant\"): 10 mm bonded sandstone discs (sizes d +- 1 um from seed "
      f"{BZ['seed']}), rows along the loaded diameter, curved jaws closing in `transits` wave "
      "transit times D / c to the expected peak, dt = `dtfrac` x entry 6 with the jaws in "
      "place; the observable is the indirect tensile strength 2 P / (pi D) at the peak load "
      "P (the largest of the loads averaged over `sample` steps whose kinetic energy is "
      "below 1% of the strain energy). Its defaults (dtfrac 0.5, transits 200, sample 50) "
      f"at D = {BZ['D']:g} m are the base point of three sequences, each varying one of: the "
      "timestep (dtfrac), the jaw speed (transits; the speed is proportional to "
      "1/transits) and the resolution (D / d at fixed d: D = "
      f"{', '.join(f'{D:g}' for D in BZ_D)} m). `sample` scales with 1/dtfrac, with "
      "transits and with D, so that a sample is always the same stretch of the loading (the "
      "same closing 2 travel / D); nothing else differs from the deck's defaults. There is "
      "no closed form; the reference of each sequence is its Richardson extrapolation "
      "through its three finest points, q(h) = q_inf + C h^p, h the varied quantity (dt, "
      "jaw speed, d / D), with p solved from the differences (the sequences' ratios of h are "
      "2, 2 and 4/3, 5/4), or, where the three admit no positive order, the finest point. "
      "The relaxation (6000 steps at 0.3 x entry 6 of the packing) is "
      "the same in every run and is included in the Loop time.\n")
    summary = []
    refs = {}
    for name, key, var, hfun, hname, finest in seqs:
        rows = data[key]
        fin = [r for r in rows if any(abs(r[var] - x) < 1e-9 * x for x in finest)]
        fin.sort(key=lambda r: -hfun(r))
        p, q_inf = richardson([hfun(r) for r in fin], [r["sigma"] for r in fin])
        ref = q_inf if q_inf else fin[-1]["sigma"]
        refs[key] = (p, q_inf)
        for r in rows:
            r["e_ref"] = r["sigma"] / ref - 1
        w(f"**{name.capitalize()}**" + (f" (D = {BZ['D']:g} m, transits 200)" if key == "bz_dt"
                                        else f" (D = {BZ['D']:g} m, dtfrac 0.5)" if key == "bz_tr"
                                        else " (dtfrac 0.5, transits 200)") + ":\n")
        w(f"| {var} | {hname} | sample | discs | steps | Loop time (s) | peak P (N/m) | "
          "2P/(pi D) (Pa) | against the reference | transit times to the peak | "
          "E_kin/E_strain at the peak | at 0.4-0.6 of it | dt / entry 6 at the peak | centre "
          "crack 2P/(pi D) (Pa) |")
        w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
          "--- |")
        for r in rows:
            w(f"| {r[var]:g} | {hfun(r):.4g} | {r['sample']} | {r['n']} | {r['steps']} | "
              f"{r['loop']:.2f} | {r['P']:.8g} | {r['sigma']:.8g} | {pct(r['e_ref'], 3)} | "
              f"{r['tr']:.4g} | {r['ratio']:.3e} | {r['rhalf']:.3e} | {r['dtpk']:.3f} | "
              f"{r['sigc']:.8g} |")
        w("")
        # refinement: larger is finer
        refn = [1.0 / hfun(r) for r in rows]
        c1, c2 = (cost_to_reach(refn, [r["loop"] for r in rows], [r["e_ref"] for r in rows],
                                t) for t in (1e-2, 1e-3))
        inv = {"bz_dt": ("1/dt", lambda v: f"dt = {1 / v:.3g} s"),
               "bz_tr": ("1/speed", lambda v: f"jaw speed {1 / v:.3g} m/s"),
               "bz_D": ("D/d", lambda v: f"D/d = {v:.3g}")}[key][1]

        # without a reference (no order) a cost means something only where every point
        # lies within 0.1% of the finest
        undetermined = not p and max(abs(r["e_ref"]) for r in rows) >= 1e-3

        def reach(c, inv=inv, undetermined=undetermined):
            if undetermined:
                return "undetermined (no converging sequence)"
            if c is None:
                return "not reached"
            return reach_prefix(c[0]) + f"{inv(c[1])}, {c[2]:.3g} s"
        if p:
            w(f"Richardson through {', '.join(f'{x:g}' for x in finest)}: order p = {p:.3f}, "
              f"2P/(pi D) -> {q_inf:.8g} Pa; the finest point is {pct(fin[-1]['e_ref'], 3)} "
              f"from it; cost of 1%: {reach(c1)}; of 0.1%: {reach(c2)}.\n")
        else:
            w(f"Richardson through {', '.join(f'{x:g}' for x in finest)}: "
              f"{no_order([r['sigma'] for r in fin])}: no order; the errors above are against "
              f"the finest point; cost of 1%: {reach(c1)}; of 0.1%: {reach(c2)}.\n")
        spread = (max(r["sigma"] for r in rows) - min(r["sigma"] for r in rows)) / ref
        summary.append((name, p, q_inf, c1, c2, spread, reach))
    # the resolution over three packings (seeds) at each of the three smaller D
    if data.get("bz_seeds"):
        by = {}
        for r in [r for r in data["bz_D"] if r["D"] in BZ_D[:3]] + data["bz_seeds"]:
            by.setdefault(r["D"], []).append(r)
        Ds = sorted(by)
        mean = {D: sum(r["sigma"] for r in by[D]) / len(by[D]) for D in Ds}
        sd = {D: math.sqrt(sum((r["sigma"] - mean[D]) ** 2 for r in by[D]) / (len(by[D]) - 1))
              for D in Ds}
        cost = {D: sum(r["loop"] for r in by[D]) for D in Ds}
        p, q_inf = richardson([LAT["d"] / D for D in Ds], [mean[D] for D in Ds])
        ref = q_inf if q_inf else mean[Ds[-1]]
        seeds = sorted({r["seed"] for D in Ds for r in by[D]})
        w(f"**Resolution over packings**: seeds {', '.join(map(str, seeds))} at D = "
          f"{', '.join(f'{D:g}' for D in Ds)} m (dtfrac 0.5, transits 200); the mean over the "
          "seeds against its Richardson extrapolation in d / D.\n")
        w("| D (m) | D/d | " + " | ".join(f"seed {x}: 2P/(pi D) (Pa)" for x in seeds) +
          " | mean (Pa) | standard deviation | mean against the reference | Loop time, all "
          "seeds (s) |")
        w("| --- | --- | " + " | ".join("---" for _ in seeds) + " | --- | --- | --- | --- |")
        for D in Ds:
            vals = {r["seed"]: r["sigma"] for r in by[D]}
            w(f"| {D:g} | {D / LAT['d']:.0f} | " + " | ".join(f"{vals[x]:.8g}" for x in seeds) +
              f" | {mean[D]:.8g} | {sd[D] / mean[D] * 100:.3g}% | {pct(mean[D] / ref - 1, 3)} | "
              f"{cost[D]:.1f} |")
        w("")
        errs = [mean[D] / ref - 1 for D in Ds]
        c1, c2 = (cost_to_reach([D / LAT["d"] for D in Ds], [cost[D] for D in Ds], errs, t)
                  for t in (1e-2, 1e-3))
        rr = lambda c: "undetermined (no converging sequence)" if not p else \
            "not reached" if c is None else \
            reach_prefix(c[0]) + f"D/d = {c[1]:.3g}, {c[2]:.3g} s"
        if p:
            w(f"Richardson through the means: order p = {p:.3f}, 2P/(pi D) -> {q_inf:.8g} Pa. "
              f"1% reached at {rr(c1)}; 0.1% at {rr(c2)} (the cost of all seeds at that D).\n")
        else:
            w(f"Richardson through the means: {no_order([mean[D] for D in Ds])}: no "
              "order; the errors above are against the finest mean; cost of 1%: "
              f"{rr(c1)}; of 0.1%: {rr(c2)}.\n")
        refs["bz_seeds"] = (p, q_inf, sd, mean, rr(c1), rr(c2),
                            ([D / BZ["D"] for D in Ds], [cost[D] for D in Ds], errs))
    w("![Brazilian strength](accuracy/brazil.png)\n")
    return out, summary, refs


def crack_section(data):
    """Section 6b: the beam's first-crack strength against the resolution (lines, summary
    row, the figure's series)."""
    out = []
    w = out.append
    rows = [dict(r) for r in data["crack_ny"]]
    for r in rows + data["crack_ks"] + data["crack_rate"] + data["crack_rough"]:
        r["S"] = (2 * r["ks"] - 1) * r["a"]      # the span of the run's own ks
    base = next(r for r in rows if r["ny"] == CR_BASE)
    hs = [r["d"] / r["h"] for r in rows]
    qs = [r["sigma"] for r in rows]
    trip = [richardson(hs[i:i + 3], qs[i:i + 3]) for i in range(len(rows) - 2)]
    p_fin, q_inf = trip[-1]
    ref = q_inf if q_inf else qs[-1]
    for r in rows:
        r["e_ref"] = r["sigma"] / ref - 1
    g0 = crack_geometry(CR_BASE)
    w("### 6b. The beam's first-crack strength against the resolution\n")
    w("Section 6's resolution sequence cuts another random packing at each D, and the seed "
      "scatter hides the trend. Here the specimen is deterministic: the quasi-static "
      "three-point bending test of `examples/beam/in.quasistatic` (README, section "
      "\"Quasi-static test: the first-crack load\") with equal discs (`-var spread 0`), at the "
      f"physical height h = {g0['h']:.7g} m and span S0 = {g0['S0']:.6g} m (S0/h = "
      f"{g0['S0'] / g0['h']:.4f}) of its 10-row beam, built from ny rows of discs of "
      "diameter d(ny) = h / ((ny - 1) (1 - 2e-4) sqrt(3)/2 + 1), so that refining changes only "
      "d/h. The material is the deck's (sandstone.plane's modulus form kn = E / (r_i + r_j): "
      "the lattice modulus does not depend on d), and so are the indenter (radius 0.03 m), "
      "its speed (travelcrack 2e-4 m in 7 lowest bending periods, from the beam theory: the "
      "same physical rate at every ny) and dt = 0.5 x entry 6. Scaled with d: the bonding "
      "overlap 2e-4 d (= T/kn: every bond is the 10-row bond scaled by d), nx = 10 ny, the "
      "background damping gamma ~ d^2 (the same per unit area), the load's running mean "
      "`window` ~ 1/d (the same time: dt ~ d). The supports sit under the bottom-row disc "
      "nearest to S0 (`-var ks`), within 1.1% of it; the observable is the flexural strength "
      "3PS/(2h^2) at the first crack (the load averaged over `window` steps up to the step "
      "the first bond breaks), which takes the span out to first order (what is left is "
      "measured below). New deck variables, all with defaults that leave the deck as it was: "
      "`start scaled` starts from the relaxed lattice exactly (every position scaled to the "
      "force-free overlap, equal discs only) instead of 7000 damped steps, `postcrack no` "
      "stops at the first crack, `ks` sets the span, `supports` the supports' material, "
      "`pairopts` adds pair_style keywords. The supports are frictionless rollers (`-var "
      "supports steel0`: steel with mu = 0, added to a copy of sandstone.plane) and no "
      "contact carries a rolling moment (`-var pairopts \"rolling no\"`; before the first "
      "crack every beam contact is a bond, so this concerns the supports and the indenter "
      "only): on the deck's own supports (mu = 0.3, rolling moments) the beam sticks and "
      "slips on them, the load rings by a few % all along the loading and the strength does "
      "not vary smoothly (below). The indenter keeps steel's friction (mu = 0.3): at midspan "
      "the symmetric solution does not slide, and it holds the beam in x (frictionless "
      "everywhere, nothing does: the beam slid off the indenter in a trial run). The "
      "reference is the Richardson extrapolation in d/h through the three finest "
      "resolutions, q(d/h) = q_inf + C (d/h)^p (p solved from the differences). Cost: the "
      "Loop time of one run (loading to the first crack; no relaxation), growing as ny^3 "
      "(ny^2 discs, dt ~ 1/ny).\n")
    w("| rows ny | discs nx | d (mm) | d/h | ks | S/S0 - 1 | discs | steps | Loop time (s) | "
      "first-crack load P (N/m) | 3PS/(2h^2) (Pa) | against the reference | E_kin/E_strain "
      "at the crack | at 0.4-0.6 of the load | bending periods to the crack | first broken "
      "bond |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
      "--- | --- |")
    for r, h in zip(rows, hs):
        w(f"| {r['ny']} | {r['nx']} | {r['d'] * 1e3:.4f} | {h:.5f} | {r['ks']} | "
          f"{pct(r['S'] / r['S0'] - 1, 2) if abs(r['S'] / r['S0'] - 1) > 1e-9 else 0} | "
          f"{r['n']} | {r['steps']} | {r['loop']:.2f} | "
          f"{r['P']:.8g} | {r['sigma']:.8g} | {pct(r['e_ref'], 3)} | {r['ratio']:.3e} | "
          f"{r['rhalf']:.3e} | {r['periods_to']:.4g} | "
          + ("bottom row, midspan" if r["bottom_mid"] else
             f"{r['broken']} at x {r['xc']:.3g} m, y {r['yc']:.3g} m") + " |")
    w("")
    fo = lambda v, f: ("none" if v is None else f.format(v))
    w("Richardson in d/h per triple of successive resolutions (coarse to fine, "
      + ", ".join(f"{rows[i]['ny']}-{rows[i + 2]['ny']}" for i in range(len(trip))) +
      " rows): orders " + ", ".join(fo(p, "{:.3f}") for p, _ in trip) + "; limits " +
      ", ".join(fo(q, "{:.6g}") for _, q in trip) + " Pa. " +
      (f"The finest triple ({rows[-3]['ny']}, {rows[-2]['ny']}, {rows[-1]['ny']} rows) gives "
       f"order p = {p_fin:.3f} and the reference 3PS/(2h^2) -> {q_inf:.8g} Pa; the finest run "
       f"is {pct(rows[-1]['e_ref'], 3)} from it." if p_fin else
       f"The finest triple admits no order ({no_order(qs[-3:])}): the errors are against the "
       "finest run.") + "\n")
    # a cross-check of the reference: q_inf + C (d/h)^p by least squares over the rows from 8
    # on (p on a grid, q_inf and C linear), and the scatter of all rows about it
    fit = [(r["ny"] >= 8, h, q) for r, h, q in zip(rows, hs, qs)]
    best = None
    for k in range(200, 3001):
        pp = k / 1000
        xs = [h ** pp for use, h, _ in fit if use]
        ys = [q for use, _, q in fit if use]
        n = len(xs)
        mx, my = sum(xs) / n, sum(ys) / n
        C = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        q0 = my - C * mx
        ss = sum((y - q0 - C * x) ** 2 for x, y in zip(xs, ys))
        if best is None or ss < best[0]:
            best = (ss, pp, q0, C)
    _, p_ls, q_ls, C_ls = best
    res_ls = [q - q_ls - C_ls * h ** p_ls for use, h, q in fit if use]
    rms_ls = math.sqrt(sum(x * x for x in res_ls) / len(res_ls))
    w(f"Least squares q_inf + C (d/h)^p over the rows from 8 on: p = {p_ls:.3f}, q_inf = "
      f"{q_ls:.6g} Pa ({pct(q_ls / ref - 1, 3)} from the reference), residuals rms "
      f"{rms_ls:.3g} Pa ({rms_ls / q_ls * 100:.2g}%): the sequence is smooth to about that, "
      "and the differences that the extrapolation uses are "
      + ", ".join(f"{abs(qs[i + 1] - qs[i]):.4g}" for i in range(len(qs) - 3, len(qs) - 1)) +
      f" Pa (the coarser triples' orders and limits, above, move with that scatter and with "
      "the terms of higher order). The two estimates of the limit differ by "
      f"{abs(q_ls / ref - 1) * 100:.2g}%: the limit is known to about that, not to the digits "
      "printed, and a cost of 0.1% against it is an estimate.\n")
    ny = [r["ny"] for r in rows]
    lt = [r["loop"] for r in rows]
    c1, c2 = (cost_to_reach(ny, lt, [r["e_ref"] for r in rows], t) for t in (1e-2, 1e-3))
    o_ls = fit_order(hs, [r["e_ref"] for r in rows])

    def beyond(thr):
        """Rows and Loop time where |error| = thr by the finest triple's C (d/h)^p and the
        ny^3 cost (None without an order)."""
        if not p_fin or abs(rows[-1]["e_ref"]) <= thr:
            return None
        n = rows[-1]["ny"] * (abs(rows[-1]["e_ref"]) / thr) ** (1 / p_fin)
        return n, rows[-1]["loop"] * (n / rows[-1]["ny"]) ** 3
    x1, x2 = beyond(1e-2), beyond(1e-3)
    fx = lambda x: f"about {x[0]:.0f} rows, {x[1]:.2g} s by extrapolation" if x else ""
    reach = lambda c, x: fmt_reach(c, "rows") if c else \
        f"not reached (finest: {pct(rows[-1]['e_ref'], 3)} at {rows[-1]['ny']} rows)" + \
        (f"; {fx(x)}" if x else "")
    w("| observable | observed order in d/h | 1% reached at | 0.1% reached at |")
    w("| --- | --- | --- | --- |")
    w(f"| first-crack strength 3PS/(2h^2), against the extrapolation | "
      f"{fo(p_fin, '{:.2f}')} (Richardson, finest triple); {p_ls:.2f} (least-squares power "
      f"law, rows from 8 on); {o_ls:.2f} (slope of log|error| against log d/h, all rows) | "
      f"{reach(c1, x1)} | {reach(c2, x2)} |")
    w("")
    # the span, the loading rate and the deck's own supports, at 10 rows
    ksr = sorted(data["crack_ks"] + [base], key=lambda r: r["ks"])
    dS = [r["S"] / base["S"] - 1 for r in ksr]
    ds = [r["sigma"] / base["sigma"] - 1 for r in ksr]
    slope = (ds[-1] - ds[0]) / (dS[-1] - dS[0])
    smis = max(abs(r["S"] / r["S0"] - 1) for r in rows)
    rate = data["crack_rate"][0]
    rough = sorted(data["crack_rough"], key=lambda r: r["ks"])
    w(f"**Checks at {CR_BASE} rows.** The span (ks = "
      + ", ".join(str(r["ks"]) for r in ksr) + ", S = "
      + ", ".join(f"{r['S']:.6g}" for r in ksr) + " m): 3PS/(2h^2) = "
      + ", ".join(f"{r['sigma']:.8g}" for r in ksr) + f" Pa, smooth, d ln(3PS/(2h^2)) / d ln S "
      f"= {slope:.3g}: the span mismatch of the sequence (at most {smis * 100:.2g}%) moves "
      f"the strength by at most {abs(slope) * smis:.1e}. The loading rate: twice as slow "
      f"(periods 14) {rate['sigma']:.8g} Pa, {pct(rate['sigma'] / base['sigma'] - 1, 3)} "
      f"(E_kin/E_strain at the crack {rate['ratio']:.3e}); the sequence runs at one physical "
      "rate, so this is a common offset of all its points, not a share of the resolution "
      "error. The deck's own supports (mu = 0.3, rolling moments), same three spans: "
      + ", ".join(f"{r['sigma']:.8g}" for r in rough) + " Pa, "
      + ("not monotonic in the span" if (rough[1]["sigma"] - rough[0]["sigma"]) *
         (rough[2]["sigma"] - rough[1]["sigma"]) < 0 else "monotonic in the span") +
      f" and {pct(rough[1]['sigma'] / base['sigma'] - 1, 3)} from the frictionless supports "
      "at the same span: the supports' friction holds the beam's ends back (an arch's "
      "thrust), and the load rings by a few % all along the loading (its load curve; with the "
      "frictionless supports it rises smoothly), so that the first crack comes at a load "
      "that depends on details; a sequence with them does not converge smoothly (an earlier "
      "trial at 4, 6, 8, 10, 12, 14 and 16 rows, not rerun by this script, 4 and 6 rows "
      "from the damped relaxation: 36981.142, 39850.626, 44438.146, 42177.424, 42581.58, "
      "42952.983, 43118.077 Pa; CTest accuracy_crack fails on them).\n")
    w("![beam first crack: resolution](accuracy/crack.png)\n")
    w(f"**What it means.** With equal discs the first crack is a deterministic event: the "
      "bottom-row bond at midspan (every run above) breaks when the lattice's own bond "
      "strength is reached, and its flexural strength converges to the limit of this lattice "
      f"({fo(q_inf, '{:.6g}')} Pa), "
      + (f"at order {p_fin:.2f} in d/h" if p_fin else "with no clear order") +
      f". The convergence is slow: {pct(rows[0]['e_ref'], 3)} at {rows[0]['ny']} rows, "
      f"{pct(base['e_ref'], 3)} at the deck's {CR_BASE}, {pct(rows[-1]['e_ref'], 3)} at "
      f"{rows[-1]['ny']}. The bottom row's bonds sit d/2 inside the fibre that 3PS/(2h^2) "
      "takes (an error of order d/h) and the lattice adds terms of higher order; the "
      "observed orders lie between 1 and 2. The loading rate is part of the limit: twice as "
      f"slow moves the strength by {pct(rate['sigma'] / base['sigma'] - 1, 3)} at "
      f"{CR_BASE} rows (above), so the quasi-static limit of this lattice lies a little "
      "below the reference. The seeded packings (the deck's default spread of 1 "
      "um; README, seed table: 19.3% scatter at 10 rows) scatter around a limit of their "
      "own: their first crack is a weakest-link event among bonds of random widths, and "
      "its mean and scatter, not one packing, are what converge with the resolution (on the "
      "deck's own supports the equal-disc beam of 10 rows lies above all five seeds, "
      "README); the equal-disc limit here is the strength of one lattice, the upper end of "
      "that scatter, not the mean of the packings. A strength to 1% by direct simulation needs "
      + (fx(x1) if x1 else (fmt_reach(c1, "rows") if c1 else "more rows than the sequence")) +
      "; the extrapolation is the practical reference.\n")
    series = [("first-crack strength, against the Richardson limit", ny, lt,
               [r["e_ref"] for r in rows])]
    row = (f"| beam first-crack strength 3PS/(2h^2) (in.quasistatic, equal discs, fixed h, "
           f"rollers) | in d/h {fo(p_fin, '{:.2f}')} (Richardson, "
           f"{rows[-3]['ny']}/{rows[-2]['ny']}/{rows[-1]['ny']} rows; limit "
           f"{fo(q_inf, '{:.6g}')} Pa) | {reach(c1, x1)} | {reach(c2, x2)} | the deck's 0.5 x "
           f"entry 6, periods 7 | {CR_BASE} rows: {base['sigma']:.8g} Pa, "
           f"{pct(base['e_ref'], 3)} from the limit, {base['loop']:.3g} s |")
    return out, row, series


def new_sections(data):
    """Sections 5 and 6 from the runs of new_runs (those present), their figures and their
    rows of the summary table: (lines by section, summary rows by section)."""
    os.makedirs(FIGS, exist_ok=True)
    lines, rows = {}, {}
    if "beam_ny" in data:
        lines["beam"], rows["beam"], _ = beam_section(data)
        br, bd = data["beam_ny"], data["beam_dt"]
        plot(os.path.join(FIGS, "beam.png"), "Elastic beam (normal springs only): resolution",
             [(name, [r["ny"] for r in br], [r["loop"] for r in br], [r[k] for r in br])
              for name, k in (("against Euler-Bernoulli", "e_EB"), ("against Timoshenko", "e_T"),
                              ("against the extrapolated limit", "e_inf"))],
             f"rows ny (nx = 100 ny / 6, dt = {BEAM['frac']:g} x entry 6)", [])
        plot(os.path.join(FIGS, "beam_dt.png"), "Elastic beam, 6 rows: timestep (against the "
             "finest run)",
             [(name, [r["per"] for r in bd], [r["loop"] for r in bd], [r[k] for r in bd])
              for name, k in (("static deflection", "e_stat"),
                              ("deflection at a quarter of the hold", "e_q"))],
             "entry 6 / dt", [])
    if "bz_dt" in data:
        out, summary, refs = brazil_section(data)
        w = out.append
        (_, p_dt, q_dt, c1_dt, c2_dt, s_dt, r_dt), (_, p_tr, q_tr, c1_tr, c2_tr, s_tr, r_tr), \
            (_, p_D, q_D, c1_D, c2_D, s_D, r_D) = summary
        base = data["bz_dt"][BZ_DT.index(BZ["dtfrac"])]
        dts = data["bz_dt"]
        dmax = (max(r["sigma"] for r in dts) - min(r["sigma"] for r in dts)) / base["sigma"]
        tr = data["bz_tr"]
        e200 = tr[BZ_TR.index(200)]["e_ref"]
        w(f"**The timestep** has no measurable share: over dtfrac {min(BZ_DT):g} to "
          f"{max(BZ_DT):g} ({min(r['dtpk'] for r in dts):.3f} to "
          f"{max(r['dtpk'] for r in dts):.3f} of the estimate at the peak) the strength moves "
          f"by {dmax:.1e} of it, not monotonically, so that no order can be fitted. With "
          "`sample` fixed at the deck's 50 steps instead, halving dt moved it by 6.6e-4 "
          "(README: 12887.244 and 12895.777 N/m): there the samples of the peak moved with "
          "dt, not the integration. "
          "Recommended: the deck's 0.5 x entry 6.\n")
        w(f"**The jaw speed** is the largest controllable error: order {p_tr:.2f} in the speed "
          f"through transits 200, 400 and 800 (Richardson), the deck's 200 transit times "
          f"{pct(e200, 3)} from the extrapolated quasi-static strength {q_tr:.8g} Pa, 0.1% "
          f"reached at {r_tr(c2_tr)} (one triple: the order is that of these three "
          f"points); twice as fast ({BZ_TR[0]} transits) {pct(tr[0]['e_ref'], 3)}" +
          (", outside the asymptotic range (there faster jaws raise the strength; from 200 "
           "transits on it rises as the jaws slow)" if tr[0]["sigma"] > tr[1]["sigma"] <
           tr[2]["sigma"] else "") + ".\n" if p_tr else
          "**The jaw speed**: the differences change sign, no order.\n")
        sq = refs.get("bz_seeds")
        sdm_all = max(sq[2][D] / sq[3][D] for D in sq[2]) if sq else float("nan")
        if sq:
            p_s, q_s, sd, mean, s1, s2, _ = sq
            sdm = max(sd[D] / mean[D] for D in sd)
            w(f"**The resolution** is not a converging sequence at this size: for one seed the "
              f"strength moves by {s_D:.2e} of its reference over D/d = 20 to 50, not "
              "monotonically, because each D cuts another specimen from the lattice with other "
              f"disc sizes at its sites; over seeds the standard deviation at one D is up to "
              f"{sdm * 100:.3g}% of the mean (1.99% at D = 0.5 m over 5 seeds, README). "
              + (f"The seed means give an order {p_s:.2f} and a limit {q_s:.8g} Pa, but with "
                 f"three seeds each mean is uncertain by {sdm / math.sqrt(3) * 100:.2g}% (the "
                 "standard deviation over sqrt(3)), larger than or comparable to the "
                 "differences the extrapolation uses: the limit is not better than that."
                 if p_s else
                 "The seed means fall with D ("
                 + ", ".join(f"{mean[D]:.6g}" for D in sorted(mean)) + " Pa) with differences "
                 "that do not shrink, and their standard errors (the standard deviation over "
                 f"sqrt(3), up to {sdm / math.sqrt(3) * 100:.2g}%) are comparable to those "
                 "differences" + ("; at D = 0.5 m the mean over 5 seeds, 40005.7 Pa (README), "
                                  "lies above the mean at 0.4 m" if mean[max(mean)] < 40005.7
                                  else "") +
                 ": the sequence is not in an asymptotic range, and no reference can be "
                 "extrapolated from it.") +
              " A strength to 1% needs the mean over packings, at a size where their scatter "
              "falls below it; the timestep and the jaw speed vary on one packing.\n")
        lines["brazil"] = out
        seq = [("dt", "bz_dt", "dtfrac", lambda r: BZ["dtfrac"] / r["dtfrac"]),
               ("jaw speed", "bz_tr", "transits", lambda r: r["transits"] / BZ["transits"]),
               ("resolution D/d, seed 1", "bz_D", "D", lambda r: r["D"] / BZ["D"])]
        plot(os.path.join(FIGS, "brazil.png"), "Brazilian strength against its Richardson "
             "extrapolations",
             [(name + (" (Richardson reference)" if refs[k][0] else " (against the finest)"),
               [f(r) for r in data[k]], [r["loop"] for r in data[k]],
               [r["e_ref"] for r in data[k]]) for name, k, _, f in seq] +
             ([("resolution D/d, mean of 3 seeds, Loop time of all 3 " +
                ("(Richardson reference)" if refs["bz_seeds"][0] else "(against the finest)"),) +
               refs["bz_seeds"][6]]
              if refs.get("bz_seeds") else []),
             "refinement against the default (dt, jaw speed: 1/x; D: x)", [])
        fo = lambda p: f"{p:.2f}" if p else "none"
        D1, D2 = r_D(c1_D) + " (seed 1)", r_D(c2_D) + " (seed 1)"
        dD = f"d/D {fo(p_D)} (seed 1)"
        if sq:
            D1, D2 = sq[4] + " (mean of 3 seeds)", sq[5] + " (mean of 3 seeds)"
            dD += f", {fo(sq[0])} (mean of 3 seeds)"
        ref_of = lambda p: "the extrapolation" if p else "the finest point"
        e_dt = data["bz_dt"][BZ_DT.index(BZ["dtfrac"])]["e_ref"]
        e_tr = data["bz_tr"][BZ_TR.index(BZ["transits"])]["e_ref"]
        rows["brazil"] = (
            f"| Brazilian strength 2P/(pi D) (in.quasistatic, D = {BZ['D']:g} m) | Richardson: "
            f"dt {fo(p_dt)}, jaw speed {fo(p_tr)}, {dD} | {r_dt(c1_dt)}; {r_tr(c1_tr)}; {D1} | "
            f"{r_dt(c2_dt)}; {r_tr(c2_tr)}; {D2} | the deck's 0.5 x entry 6 and 200 "
            f"transits | {base['sigma']:.8g} Pa: {pct(e_dt, 3)} from {ref_of(p_dt)} in dt, "
            f"{pct(e_tr, 3)} from {ref_of(p_tr)} in the jaw speed; in D/d no reference "
            f"(the seed scatter: {sdm_all * 100:.3g}% at one D), {base['loop']:.3g} s |")
    if "crack_ny" in data:
        lines["crack"], rows["crack"], series = crack_section(data)
        plot(os.path.join(FIGS, "crack.png"), "Beam, equal discs: first-crack strength against "
             "the resolution (h fixed)", series, "rows ny (d/h ~ 1/ny)", [])
    return lines, rows


SECTION_HEADS = {"beam": "## 5. Elastic beam", "brazil": "## 6. A failure observable",
                 "crack": "### 6b. The beam's first-crack strength"}
SECTION_NUMS = {"beam": "5", "brazil": "6", "crack": "6b"}
# the header's sentence on CTest and --sections (full() writes it, splice() updates it)
HEAD_CTEST = ("(CTest: `accuracy_order`, `accuracy_recommended`, `accuracy_beam` and "
              "`accuracy_crack`, label `examples`); `--sections beam,brazil,crack` (any of them) "
              "runs only sections 5, 6 and 6b and splices them in.")
SUMMARY_TAGS = {"beam": "| elastic beam:", "brazil": "| Brazilian strength",
                "crack": "| beam first-crack strength"}


def splice(lines, rows, notes):
    """Replaces (or inserts) sections 5, 6 and 6b and their summary rows in docs/accuracy.md,
    keeping the other sections' generated text."""
    doc = open(DOC).read().split("\n")
    doc = [l for l in doc if not l.startswith("Not done: the beam's deflection")]
    for key in ("beam", "brazil", "crack"):
        if key not in lines:
            continue
        new = "\n".join(lines[key]).split("\n")
        start = next((i for i, l in enumerate(doc) if l.startswith(SECTION_HEADS[key])), None)
        if start is None:       # a new section: before section 7
            start = end = next(i for i, l in enumerate(doc)
                               if re.match(r"## \d\. The law's integration", l))
        else:                   # to the next section or sub-section
            end = next(i for i in range(start + 1, len(doc))
                       if doc[i].startswith("## ") or doc[i].startswith("### "))
        doc[start:end] = new
        at = next((i for i, l in enumerate(doc) if l.startswith(SUMMARY_TAGS[key])), None)
        if at is not None:
            doc[at] = rows[key]
        else:                   # after the row of the section before it
            before = {"beam": ("| elastic strip:",),
                      "brazil": ("| elastic beam:", "| elastic strip:"),
                      "crack": ("| Brazilian strength", "| elastic beam:", "| elastic strip:")}
            after = next(t for t in before[key] if any(l.startswith(t) for l in doc))
            at = next(i for i, l in enumerate(doc) if l.startswith(after))
            doc.insert(at + 1, rows[key])
    doc = [re.sub(r"^## 5\. The law's integration", "## 7. The law's integration", l)
           for l in doc]
    doc = [l for l in doc if not l.startswith("- sections 5 and 6:") and
           not any(l.startswith(n.split(":")[0] + ":") for n in notes.values())]
    for old in ("(CTest: `accuracy_order` and `accuracy_recommended`, label `examples`).",
                "(CTest: `accuracy_order`, `accuracy_recommended` and `accuracy_beam`, label "
                "`examples`); `--sections beam,brazil` runs only sections 5 and 6 and splices "
                "them in."):
        doc = [l.replace(old, HEAD_CTEST) for l in doc]
    at = next(i for i, l in enumerate(doc) if l.startswith("- date:"))
    # the notes of sections 5, 6 and 6b, in that order, after the date (those not
    # regenerated now stay where they are)
    for key in ("crack", "brazil", "beam"):
        if key in notes:
            prev = [k for k in ("beam", "brazil") if SECTION_NUMS[k] < SECTION_NUMS[key]]
            at2 = at
            for i, l in enumerate(doc):
                if any(l.startswith(f"- section {SECTION_NUMS[k]} ({k}):") for k in prev):
                    at2 = max(at2, i)
            doc.insert(at2 + 1, notes[key])
    open(DOC, "w").write("\n".join(doc))


def sections(opts, which):
    """--sections: runs sections 5 (beam), 6 (brazil) and/or 6b (crack) and splices them into
    DOC."""
    import json
    bad = [x for x in which if x not in ("beam", "brazil", "crack")]
    if bad:
        sys.exit(f"--sections: unknown {bad} (beam, brazil, crack)")
    start = datetime.datetime.now()
    if opts.data and os.path.exists(opts.data):
        data = json.load(open(opts.data))
        when = datetime.datetime.fromtimestamp(os.path.getmtime(opts.data))
    else:
        with tempfile.TemporaryDirectory() as tmp:
            data = new_runs(opts, tmp, which)
        data["commit"] = git("rev-parse", "--short", "HEAD") or "unknown"
        data["src"] = git("log", "-1", "--format=%h", "--", "src")
        when = start
        if opts.data:
            json.dump(data, open(opts.data, "w"))
    lines, rows = new_sections({k: v for k, v in data.items()
                                if ("beam" in which and k.startswith("beam")) or
                                ("brazil" in which and k.startswith("bz")) or
                                ("crack" in which and k.startswith("crack"))})
    notes = {k: f"- section {SECTION_NUMS[k]} ({k}): generated by `bench/accuracy.py "
                f"--sections {','.join(which)}`, {when.strftime('%Y-%m-%d %H:%M')}, "
                f"{data['elapsed_' + k]:.0f} s of runs (each run once: its Loop time is its "
                f"cost), commit `{data['commit']}`" + (f", the kernel of `{data['src']}` (the "
                                                        "last commit to src/)"
                                                        if data.get("src") else "")
             for k in which}
    splice(lines, rows, notes)
    print(f"spliced sections {', '.join(which)} into {DOC}")

# ---------------------------------------------------------------- --check


def check(opts, which="all"):
    """The CTest subset. order: the oscillator's observed order in dt (1.8 to 2.2) and its
    fixed region; recommended: each closed-form problem within 1% at the recommended dt."""
    opts.repeat = 0
    ok = True

    def say(good, text):
        nonlocal ok
        ok &= good
        print(text + (" ok" if good else " FAILED"))

    with tempfile.TemporaryDirectory() as tmp:
        pers = (20, 40, 80, 160) if which in ("all", "order") else (40,)
        osc = [oscillator(p, opts, tmp) for p in pers] if which not in ("beam", "crack") \
            else []
        if which in ("all", "order"):
            order = fit_order([o["dt"] for o in osc], [o["e_P"] for o in osc])
            say(1.8 <= order <= 2.2,
                f"oscillator: period errors {', '.join(pct(o['e_P'], 4) for o in osc)} at "
                f"{', '.join(map(str, pers))} steps per period: observed order {order:.3f} "
                "(expected 1.8 to 2.2)")
            wmax = max(o["wspread"] for o in osc)
            say(wmax < 1e-9, f"oscillator: width spread over the runs {wmax:.1e} of b "
                "(expected < 1e-9: the region is fixed)")
        if which in ("all", "recommended"):
            rec = recommended(opts, tmp, None, osc[pers.index(40)])
            c, o = rec["col"], rec["osc"]
            say(abs(o["e_P"]) < 0.01, f"oscillator at dt = {REC_FRACTION:g} x entry 6 "
                f"({o['per']:.2f} steps per period): period error {pct(o['e_P'], 4)} "
                "(expected below 1%)")
            for name, key in (("duration", "e_dur"), ("peak overlap", "e_peak"),
                              ("rebound speed", "e_reb")):
                say(abs(c[key]) < 0.01, f"collision at dt = {REC_FRACTION:g} x entry 6 "
                    f"({c['per']:.2f} steps per contact): {name} error {pct(c[key], 4)} "
                    "(expected below 1%)")
            for p in rec["po"]:
                say(abs(p["e_F"]) < 0.01, f"pull-off at {p['per']} steps per T/kn: peak force "
                    f"error {pct(p['e_F'], 4)} (expected below 1%)")
            lt = rec["lat"]
            say(abs(lt["e_grip"]) < 0.01, f"lattice, 6 rows, at dt = {REC_FRACTION:g} x entry 6: "
                f"modulus (grip strain) {pct(lt['e_grip'], 4)} against 2 K / sqrt(3) (expected "
                "below 1%)")
            say(abs(lt["e_corr"]) < 1e-3, f"lattice, 6 rows: gauge modulus {pct(lt['e_corr'], 3)} "
                f"against 2 K / sqrt(3) times the height factor {lt['hf']:.6f} (expected below "
                "0.1%)")
            say(lt["broken"] == 0 and abs(lt["nu"] - 1 / 3) < 0.01,
                f"lattice, 6 rows: broken bonds {lt['broken']}, Poisson ratio {lt['nu']:.5f} "
                "(expected 0 and within 1% of 1/3)")
        if which in ("all", "beam"):
            # the beam at 4 rows, at the recommended dt and at the sweep's: linear (no bond
            # breaks, the regions' summed width unchanged), static (the deflection the same at
            # both dt: a fixed point of velocity Verlet), and between the beam theories' w_T
            # (Euler-Bernoulli plus the closed-form shear share) and 1.1 w_T (the lattice's
            # discreteness: docs/accuracy.md, section 5; it falls with the rows)
            b1, b5 = beam(4, REC_FRACTION, opts, tmp), beam(4, BEAM["frac"], opts, tmp)
            cf = b1["cf"]
            say(b1["broken"] == 0 and abs(b1["wchange"]) < 1e-12 and abs(b5["wchange"]) < 1e-12,
                f"beam, 4 rows: broken bonds {b1['broken']}, regions' width changed by "
                f"{b1['wchange']:.1e} (expected 0 and below 1e-12: linear)")
            dd = b1["defl"] / b5["defl"] - 1
            say(abs(dd) < 1e-6, f"beam, 4 rows: static deflection at {b1['frac']:.4f} and "
                f"{b5['frac']:.4f} x entry 6 differs by {dd:.2e} (expected below 1e-6)")
            say(abs(b1["settle"]) < 1e-3, f"beam, 4 rows: settled to {b1['settle']:.1e} "
                "(3/4 of the hold against its end; expected below 1e-3)")
            q = b1["defl"] / cf["dT"]
            say(1.0 <= q <= 1.1, f"beam, 4 rows, at dt = {REC_FRACTION:g} x entry 6: "
                f"deflection {b1['defl']:.6e} m, w / w_EB {b1['ratio']:.5f} (Euler-Bernoulli "
                f"{cf['dEB']:.6e} m with E = 2 K / sqrt(3), h = ny a sqrt(3)/2), w / w_T {q:.5f} "
                f"(Timoshenko, shear share {pct(cf['shear'], 4)}; expected 1 to 1.1)")
        if which == "crack":
            # the beam's first-crack sequence at its three coarsest resolutions (4, 6, 8 rows,
            # docs/accuracy.md section 6b): each first crack is the bottom-row bond at midspan
            # under a quasi-static load; the strength rises with the rows and its differences
            # shrink, with a Richardson order in d/h between 0.5 and 2 (the bottom bonds sit
            # d/2 inside the fibre 3PS/(2h^2) takes: an error of order d/h) and a limit 0 to
            # 15% above the finest (measured: order 0.978, limit 44079.1 Pa, 11.5% above the
            # 8 rows' 39533.651 Pa). On the deck's own supports (friction, rolling moments:
            # crack(..., smooth=False)) the differences grow and the check fails.
            cr = [crack(n, opts, tmp) for n in CR_NY[:3]]
            for r in cr:
                say(r["bottom_mid"] and r["ratio"] < 0.01,
                    f"beam first crack, {r['ny']} rows: 3PS/(2h^2) = {r['sigma']:.8g} Pa, first "
                    f"broken bond at x {r['xc']:.2g} m, y {r['yc']:.2g} m, E_kin/E_strain "
                    f"{r['ratio']:.3e} (expected: the bottom-row bond at midspan, below 1e-2)")
            q = [r["sigma"] for r in cr]
            say(q[1] - q[0] > q[2] - q[1] > 0, "beam first crack: differences "
                f"{q[1] - q[0]:.6g}, {q[2] - q[1]:.6g} Pa (expected positive and shrinking)")
            p, qi = richardson([r["d"] / r["h"] for r in cr], q)
            say(p is not None and 0.5 <= p <= 2.0 and 0 < qi / q[2] - 1 < 0.15,
                f"beam first crack: Richardson order in d/h {p if p is None else round(p, 3)}, "
                f"limit {qi if qi is None else round(qi, 1)} Pa (expected order 0.5 to 2, "
                "limit 0 to 15% above the finest)")
    print("accuracy checks: " + ("passed" if ok else "FAILED"))
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", nargs="?", const="all",
                    choices=("all", "order", "recommended", "beam", "crack"),
                    help="short subset for CTest (default all): exit status 1 if a check fails")
    ap.add_argument("--sections", help="only the sections 'beam', 'brazil' and/or 'crack' "
                    "(comma separated), spliced into docs/accuracy.md, the other sections kept")
    ap.add_argument("--data", help="with --sections: a JSON file of their runs; read if it "
                    "exists (no runs), written otherwise")
    ap.add_argument("--lmp", default=LMP, help="lmp wrapper (default tools/lmp)")
    ap.add_argument("--repeat", type=int, default=3, help="timing runs per point (best kept)")
    opts = ap.parse_args()
    if opts.lmp == LMP and not os.path.exists(os.path.join(REPO, "build", "planedem.env")) \
            and not os.environ.get("PLANEDEM_BUILD"):
        sys.exit("run tools/setup.sh first (tools/lmp needs build/planedem.env)")
    if opts.check:
        sys.exit(check(opts, opts.check))
    if opts.sections:
        sections(opts, opts.sections.split(","))
    else:
        full(opts)


if __name__ == "__main__":
    main()
