"""Numerics shared by the problems and the report: zero crossings, peaks, observed orders,
the cost of an error level, Richardson extrapolation and a power-law fit."""
import math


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


def local_orders_of(rows, key, hs, hkey="frac"):
    """Observed orders from successive halvings (rows at the values hs of hkey), without a
    reference: log(|q(2h) - q(h)| / |q(h) - q(h/2)|) / log(2), coarse to fine."""
    h = sorted([r for r in rows if any(abs(r[hkey] - x) < 0.01 * x for x in hs)],
               key=lambda r: -r[hkey])
    d = [h[i][key] - h[i + 1][key] for i in range(len(h) - 1)]
    return [math.log(abs(d[i] / d[i + 1])) / math.log(h[i][hkey] / h[i + 1][hkey])
            if d[i] and d[i + 1] else float("nan") for i in range(len(d) - 1)]


def local_orders_dt(rows, key, halvings, finest):
    """As local_orders_of, over the rows at the halvings of dt (dt / entry 6 in halvings, none
    finer than finest), the ratios taken from dt itself."""
    h = [r for r in rows if r["frac"] > 0.7 * finest and
         any(abs(r["frac"] - f) < 0.01 * f for f in halvings)]
    h.sort(key=lambda r: -r["dt"])
    d = [h[i][key] - h[i + 1][key] for i in range(len(h) - 1)]
    return [math.log(abs(d[i] / d[i + 1])) / math.log(h[i]["dt"] / h[i + 1]["dt"])
            if d[i] and d[i + 1] else float("nan") for i in range(len(d) - 1)]


def power_law_fit(hs, qs):
    """q_inf + C h^p by least squares: p on a grid of 0.001 from 0.2 to 3 (q_inf and C linear
    at each p); returns (p, q_inf, C, rms of the residuals)."""
    best = None
    for k in range(200, 3001):
        pp = k / 1000
        xs = [h ** pp for h in hs]
        n = len(xs)
        mx, my = sum(xs) / n, sum(qs) / n
        C = sum((x - mx) * (y - my) for x, y in zip(xs, qs)) / sum((x - mx) ** 2 for x in xs)
        q0 = my - C * mx
        ss = sum((y - q0 - C * x) ** 2 for x, y in zip(xs, qs))
        if best is None or ss < best[0]:
            best = (ss, pp, q0, C)
    _, p, q0, C = best
    res = [q - q0 - C * h ** p for h, q in zip(hs, qs)]
    return p, q0, C, math.sqrt(sum(x * x for x in res) / len(res))
