#!/usr/bin/python3
"""Checks of the curves that the mechanical examples write (NAME.curve.dat), then their plot
through tools/plot_curves.py, which must produce a PNG that is not blank.

  check_curves.py tension   PNG tension.curve.dat
      the stress-strain slope of the loading ramp (least squares over strains from 10% of the
      imposed strain to the end of the ramp) equals the Young modulus that the deck prints
      (the settled stress over the strain) within 1%; with normal springs only it also equals
      the closed form of the triangular lattice, 2 K / sqrt(3), within 3%
  check_curves.py beam      PNG beam.curve.dat BEAM.LOG
      no bond breaks before the first crack of the RESULT line (its time within 20 steps of the
      curve's), the broken bonds never decrease and reach the RESULT's count; the indenter
      carries load before the crack, and none at the end, once the beam has broken through
  check_curves.py brazilian PNG brazilian.curve.dat
      the load rises over the first 10 samples, while no bond breaks; bonds break later; the
      peak of the averaged load and 2 P / (pi D) (D from the header) are the printed figures
  check_curves.py collapse  PNG clay.curve.dat sand.curve.dat
      the sand's runout grows: it ends above 1 column width and above its value at half time,
      and never falls more than 3 disc diameters below its running maximum (discs at the front
      that parts from the others and rejoins); the clay runs out less than the sand at every
      time after 0.05 s"""
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

NUM = r"([-+0-9.eE]+)"
PLOT = Path(__file__).resolve().parents[2] / "tools" / "plot_curves.py"
failures = []


def check(ok, what):
    print(("ok      " if ok else "FAILED  ") + what)
    if not ok:
        failures.append(what)


def read(path):
    text = "".join(line for line in open(path) if line.startswith("#"))
    data = np.loadtxt(path, comments="#", ndmin=2)
    keep = np.concatenate([[True], np.diff(data[:, 0]) > 0])    # each run repeats its first step
    return data[keep], text


def number(text, pattern, where):
    m = re.search(pattern, text, re.M)
    if not m:
        sys.exit(f"FAILED: {where}: no match for '{pattern}'")
    return float(m.group(1))


def tension(curve):
    data, text = read(curve)
    E = number(text, rf"Young modulus {NUM} Pa", curve)
    Elat = number(text, rf"normal springs only {NUM} Pa", curve)
    eps, sigma = data[:, 2], data[:, 3]
    emax = eps.max()
    ramp = (eps > 0.1 * emax) & (eps < 0.999 * emax)
    slope = np.polyfit(eps[ramp], sigma[ramp], 1)[0]
    check(ramp.sum() >= 20, f"tension: {ramp.sum()} samples on the loading ramp")
    check(abs(slope / E - 1) < 0.01,
          f"tension: ramp slope {slope:.6g} Pa, printed modulus {E:.6g} Pa, ratio {slope / E:.5f}")
    if "tangential no" in text:
        check(abs(slope / Elat - 1) < 0.03, f"tension: ramp slope / lattice closed form "
              f"{Elat:.6g} Pa = {slope / Elat:.5f}")
    check(data[:, 4].max() == 0, "tension: no broken bond")


def beam(curve, log):
    data, text = read(curve)
    m = re.search(rf"^RESULT beam: first crack at t = {NUM} s .* broken through at t = {NUM} s, "
                  rf"broken bonds {NUM}", open(log).read(), re.M)
    if not m:
        sys.exit(f"FAILED: {log}: no RESULT beam line")
    tcrack, tsep, nbroken = (float(v) for v in m.groups())
    dt = number(open(log).read(), rf"^strip: .* timestep {NUM} s", log)
    step, load, broken = data[:, 0], data[:, 3], data[:, 4]
    t = step * dt
    first = np.argmax(broken > 0)
    check(broken[first] > 0 and abs(t[first] - tcrack) <= 20 * dt * 1.001,
          f"beam: first broken bond in the curve at t = {t[first]:.6g} s, RESULT {tcrack:.6g} s")
    check(np.all(np.diff(broken) >= 0) and broken[-1] == nbroken,
          f"beam: broken bonds never decrease and end at {broken[-1]:g} (RESULT {nbroken:g})")
    before = load[t < tcrack]
    after = load[t > tsep]
    check(before.mean() > 50 and len(after) >= 10 and after.mean() < 0.05 * before.mean(),
          f"beam: mean load before the first crack {before.mean():.4g} N/m, after breaking "
          f"through {after.mean():.4g} N/m ({len(after)} samples)")


def brazilian(curve):
    data, text = read(curve)
    D = number(text, rf"diameter {NUM} m", curve)
    Pmax = number(text, rf"peak load {NUM} N/m", curve)
    sigmat = number(text, rf"2P/\(pi D\) = {NUM} Pa", curve)
    P, Pa, broken = data[:, 2], data[:, 3], data[:, 4]
    check(np.all(np.diff(P[:10]) > 0) and broken[:10].max() == 0,
          f"brazilian: the load rises over the first 10 samples, to {P[9]:.4g} N/m, no bond "
          "broken")
    check(broken[-1] > 10, f"brazilian: {broken[-1]:g} broken bonds at the end")
    check(abs(Pa.max() / Pmax - 1) < 1e-6,
          f"brazilian: peak of the averaged load {Pa.max():.8g} N/m, printed {Pmax:.8g}")
    check(abs(2 * Pa.max() / (np.pi * D) / sigmat - 1) < 1e-6,
          f"brazilian: 2 P / (pi D) = {2 * Pa.max() / (np.pi * D):.8g} Pa, printed {sigmat:.8g}")


def collapse(clay, sand):
    (c, ctext), (s, stext) = read(clay), read(sand)
    check("collapse clay" in ctext and "collapse sand" in stext, "collapse: clay and sand")
    W = number(stext, rf"column {NUM} m wide", sand)
    d = number(stext, rf"discs up to {NUM} m", sand)
    ts, rs = s[:, 1], s[:, 2]
    half = rs[np.argmin(abs(ts - 0.5 * ts[-1]))]
    drop = (np.maximum.accumulate(rs) - rs).max()
    check(rs[-1] > 1 and rs[-1] > half + 0.5,
          f"collapse: sand runout {rs[-1]:.4g} widths at {ts[-1]:.3g} s, {half:.4g} at half time")
    check(drop < 3 * d / W, f"collapse: sand runout falls at most {drop:.4g} widths below its "
          f"running maximum ({drop * W / d:.3g} diameters, at most 3)")
    later = (c[:, 1] >= 0.05) & (c[:, 1] <= ts[-1])
    rsand = np.interp(c[later, 1], ts, rs)
    check(later.sum() > 10 and np.all(c[later, 2] < rsand),
          f"collapse: clay below sand at all {later.sum()} times from 0.05 s "
          f"(largest clay - sand {np.max(c[later, 2] - rsand):.4g} widths)")


def plot(kind, png, curves):
    Path(png).unlink(missing_ok=True)
    r = subprocess.run([sys.executable, str(PLOT), kind, png] + curves, capture_output=True,
                       text=True)
    print(r.stdout + r.stderr, end="")
    ok = r.returncode == 0 and Path(png).is_file()
    if ok:
        import matplotlib.image
        image = matplotlib.image.imread(png)
        ok = image.ndim == 3 and image.shape[0] > 200 and image[..., :3].std() > 0.05
    check(ok, f"{kind}: plot_curves.py wrote {png}, an image that is not blank")


def main():
    kind, png, files = sys.argv[1], sys.argv[2], sys.argv[3:]
    if kind == "tension":
        tension(files[0])
        plot(kind, png, files)
    elif kind == "beam":
        beam(files[0], files[1])
        plot(kind, png, files[:1])
    elif kind == "brazilian":
        brazilian(files[0])
        plot(kind, png, files)
    elif kind == "collapse":
        collapse(files[0], files[1])
        plot(kind, png, files)
    else:
        sys.exit(f"check_curves.py: unknown kind {kind}")
    if failures:
        print(f"FAILED: {len(failures)} check(s)")
        sys.exit(1)


if __name__ == "__main__":
    main()
