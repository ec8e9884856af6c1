#!/usr/bin/python3
"""Plots the curves that the mechanical examples write (NAME.curve.dat in the deck's output
folder), with the closed form or reference where one exists.

  plot_curves.py tension   OUT.png tension.curve.dat [tension.curve.dat ...]
  plot_curves.py beam      OUT.png beam.curve.dat [--modulus E_or_tension.curve.dat]
  plot_curves.py brazilian OUT.png brazilian.curve.dat
  plot_curves.py collapse  OUT.png collapse.curve.dat [collapse.curve.dat ...]

The curve files are plain columns with '#' comment lines: the first names the deck's
parameters, the column names follow, and (tension, brazilian) a last comment line holds the
figures the deck printed. tools/plots.sh runs the decks and this script."""
import argparse
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

NUM = r"([-+0-9.eE]+)"


def read(path):
    """Columns (rows with a repeated step dropped: each run's setup prints its first step
    again) and the comment text."""
    comments, rows = [], []
    for line in open(path):
        if line.startswith("#"):
            comments.append(line[1:].strip())
        elif line.strip():
            rows.append([float(v) for v in line.split()])
    data = np.array(rows)
    keep = np.concatenate([[True], np.diff(data[:, 0]) > 0])
    return data[keep], "\n".join(comments)


def value(text, pattern, path):
    m = re.search(pattern, text)
    if not m:
        raise SystemExit(f"plot_curves.py: {path}: no '{pattern}' in its comment lines")
    return float(m.group(1))


def tension(args, ax):
    for path in args.curves:
        data, text = read(path)
        E = value(text, rf"Young modulus {NUM} Pa", path)
        Elat = value(text, rf"normal springs only {NUM} Pa", path)
        tangential = re.search(r"tangential (\w+)", text).group(1)
        label = "sandstone contacts" if tangential == "yes" else "normal springs only"
        eps, sigma = data[:, 2], data[:, 3]
        line, = ax.plot(eps * 1e6, sigma * 1e-3, ".", ms=4,
                        label=f"{label}: loading, then held")
        ax.plot([0, eps.max() * 1e6], [0, E * eps.max() * 1e-3], "--", color=line.get_color(),
                lw=1, label=f"{label}: modulus printed, E = {E:.4g} Pa")
    ax.plot([0, eps.max() * 1e6], [0, Elat * eps.max() * 1e-3], "k:", lw=1.5,
            label=f"closed form, triangular lattice of central springs:\n"
                  f"E = 2 K / sqrt(3) = {Elat:.4g} Pa")
    ax.set_xlabel("strain (1e-6)")
    ax.set_ylabel("stress less its value at zero strain (kPa)")
    ax.set_title("examples/tension: uniaxial tension of the bonded strip")


def beam(args, ax):
    data, text = read(args.curves[0])
    S = value(text, rf"span {NUM} m", args.curves[0])
    h = value(text, rf"height {NUM} m", args.curves[0])
    try:
        E = float(args.modulus)
    except ValueError:
        E = value(read(args.modulus)[1], rf"Young modulus {NUM} Pa", args.modulus)
    defl, load, broken = data[:, 2], data[:, 3], data[:, 4]
    ax.plot(defl * 1e3, load, color="0.75", lw=0.8, label="load, mean over 20 steps")
    n = 10
    smooth = np.convolve(load, np.ones(n) / n, mode="same")
    ax.plot(defl[n:-n] * 1e3, smooth[n:-n], color="C0", lw=2, label="mean over 200 steps")
    k = 48 * E * h**3 / 12 / S**3    # simply supported, P S^3 / (48 E I)
    w = np.array([0, defl.max()])
    ax.plot(w * 1e3, k * w, "k--", lw=1.5,
            label=f"Euler-Bernoulli, static: P = 48 E I w / S^3\n(E = {E:.4g} Pa of examples/tension)")
    first = np.argmax(broken > 0)
    if broken[first] > 0:
        ax.axvline(defl[first] * 1e3, color="C3", lw=1, label="first broken bond")
    ax.set_xlabel("midspan deflection (mm)")
    ax.set_ylabel("indenter load (N per m of thickness)")
    ax.set_title("examples/beam: load and deflection, indenter at constant speed")
    ax2 = ax.twinx()
    ax2.step(defl * 1e3, broken, color="C3", where="post", lw=1)
    ax2.set_ylabel("broken bonds", color="C3")
    ax2.set_ylim(0, max(1, broken.max()) * 4)


def brazilian(args, ax):
    data, text = read(args.curves[0])
    D = value(text, rf"diameter {NUM} m", args.curves[0])
    Pmax = value(text, rf"peak load {NUM} N/m", args.curves[0])
    travel, P, Pa, broken = data[:, 1], data[:, 2], data[:, 3], data[:, 4]
    ax.plot(travel * 1e6, P * 1e-3, ".", color="0.7", ms=4,
            label="load, one step (the jaw contacts ring; clipped)")
    ax.plot(travel * 1e6, Pa * 1e-3, "-o", color="C0", ms=3, lw=1.5,
            label="load, mean over 200 steps (the deck's peak)")
    ax.axhline(Pmax * 1e-3, color="k", ls="--", lw=1,
               label=f"peak printed: {Pmax:.4g} N/m, 2P/(pi D) = {2 * Pmax / np.pi / D:.4g} Pa")
    first = np.argmax(broken > 0)
    if broken[first] > 0:
        ax.axvline(travel[first] * 1e6, color="C3", lw=1, label="first broken bond")
    top = max(1.3 * Pmax, 1.0) * 1e-3
    ax.set_ylim(0, top)
    ax.set_xlabel("travel of each jaw (um)")
    ax.set_ylabel("load P (kN per m of thickness)")
    ax.set_title(f"examples/brazilian: load against jaw travel, D = {D:g} m")
    ax2 = ax.twinx()
    ax2.set_ylim(0, top * 1e3 * 2 / np.pi / D * 1e-3)
    ax2.set_ylabel("2 P / (pi D) (kPa)")


def collapse(args, ax):
    aspect = None
    for path in args.curves:
        data, text = read(path)
        material = re.search(r"collapse (\w+):", text).group(1)
        W = value(text, rf"column {NUM} m wide", path)
        h0 = value(text, rf"settled {NUM} m high", path)
        aspect = aspect or h0 / W
        ax.plot(data[:, 1], data[:, 2], lw=2, label=f"{material}")
    # final runouts of experiments, for scale only (examples/collapse/README.md)
    ax.axhline(3.8 * aspect**0.73, color="k", ls="--", lw=1,
               label=f"final runout, true-2D rods: 3.8 a^0.73 (a = {aspect:.2f})")
    ax.axhline(1.2 * aspect, color="k", ls=":", lw=1.5,
               label="final runout, quasi-2D sand (Lube et al. 2005): 1.2 a")
    ax.set_xlabel("time after the gate is lifted (s)")
    ax.set_ylabel("runout (column widths)")
    ax.set_title("examples/collapse: runout of the front against time")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("kind", choices=["tension", "beam", "brazilian", "collapse"])
    p.add_argument("png")
    p.add_argument("curves", nargs="+")
    p.add_argument("--modulus", default="2.7428e8",
                   help="beam: Young's modulus (Pa) or a tension.curve.dat to read it from")
    args = p.parse_args()
    fig, ax = plt.subplots(figsize=(8, 5))
    globals()[args.kind](args, ax)
    ax.grid(alpha=0.3)
    ax.set_xlim(left=0)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(args.png, dpi=100)
    print(f"plot_curves.py: wrote {args.png}")


if __name__ == "__main__":
    main()
