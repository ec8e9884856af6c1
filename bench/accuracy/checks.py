"""--check: the subsets that CTest runs (order, recommended, beam, crack; all: the first
three), each check printed with ok or FAILED."""
import tempfile

from . import beam, crack, oscillator
from .beam import BEAM
from .common import REC_FRACTION
from .numerics import fit_order, richardson
from .report.shared import pct
from .runs import recommended


class Verdicts:
    """Prints each check with ok or FAILED; ok: whether all passed."""

    def __init__(self):
        self.ok = True

    def __call__(self, good, text):
        self.ok &= good
        print(text + (" ok" if good else " FAILED"))


def check(opts, which="all"):
    """The CTest subset. order: the oscillator's observed order in dt (1.8 to 2.2) and its
    fixed region; recommended: each closed-form problem within 1% at the recommended dt;
    beam: the beam at 4 rows; crack: the first-crack sequence at 4, 6 and 8 rows."""
    opts.repeat = 0      # no timing runs: a check reads no Loop time
    say = Verdicts()
    with tempfile.TemporaryDirectory() as tmp:
        pers = (20, 40, 80, 160) if which in ("all", "order") else (40,)
        osc = [oscillator.run(p, opts, tmp) for p in pers] if which not in ("beam", "crack") \
            else []
        if which in ("all", "order"):
            order_checks(say, osc, pers)
        if which in ("all", "recommended"):
            recommended_checks(say, recommended(opts, tmp, None, osc[pers.index(40)]))
        if which in ("all", "beam"):
            beam_checks(say, opts, tmp)
        if which == "crack":
            crack_checks(say, opts, tmp)
    print("accuracy checks: " + ("passed" if say.ok else "FAILED"))
    return 0 if say.ok else 1


def order_checks(say, osc, pers):
    order = fit_order([o["dt"] for o in osc], [o["e_P"] for o in osc])
    say(1.8 <= order <= 2.2,
        f"oscillator: period errors {', '.join(pct(o['e_P'], 4) for o in osc)} at "
        f"{', '.join(map(str, pers))} steps per period: observed order {order:.3f} "
        "(expected 1.8 to 2.2)")
    wmax = max(o["wspread"] for o in osc)
    say(wmax < 1e-9, f"oscillator: width spread over the runs {wmax:.1e} of b "
        "(expected < 1e-9: the region is fixed)")


def recommended_checks(say, rec):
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


def beam_checks(say, opts, tmp):
    # the beam at 4 rows, at the recommended dt and at the sweep's: linear (no bond
    # breaks, the regions' summed width unchanged), static (the deflection the same at
    # both dt: a fixed point of velocity Verlet), and between the beam theories' w_T
    # (Euler-Bernoulli plus the closed-form shear share) and 1.1 w_T (the lattice's
    # discreteness: docs/accuracy.md, section 5; it falls with the rows)
    b1, b5 = beam.run(4, REC_FRACTION, opts, tmp), beam.run(4, BEAM["frac"], opts, tmp)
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


def crack_checks(say, opts, tmp):
    # the beam's first-crack sequence at its three coarsest resolutions (4, 6, 8 rows,
    # docs/accuracy.md section 6b): each first crack is the bottom-row bond at midspan
    # under a quasi-static load; the strength rises with the rows and its differences
    # shrink, with a Richardson order in d/h between 0.5 and 2 (the bottom bonds sit
    # d/2 inside the fibre 3PS/(2h^2) takes: an error of order d/h) and a limit 0 to
    # 15% above the finest (measured: order 0.978, limit 44079.1 Pa, 11.5% above the
    # 8 rows' 39533.651 Pa). On the deck's own supports (friction, rolling moments:
    # crack.run(..., smooth=False)) the differences grow and the check fails.
    cr = [crack.run(n, opts, tmp) for n in crack.ROWS[:3]]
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
