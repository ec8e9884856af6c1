#!/usr/bin/python3
"""Quasi-static Brazilian test (in.quasistatic): rank agreement and seed scatter.

Runs the deck for each seed on one rank and the first seed again on more ranks, checks that
the packings are the same, and prints a table of the peak load P, 2P/(pi D), the ratio of the
kinetic to the strain energy at the peak, the load at crack initiation at the centre, and the
wall time of each run; then the mean and standard deviation over the seeds and the relative
differences between the rank counts.

  examples/brazilian/scatter.py [--D 0.5] [--seeds 1 2 3 4 5] [--ranks 4] [--out DIR]
  examples/brazilian/scatter.py --check --D 0.2 --seeds 1 --ranks 2 --slower 2   (the tests')

--check exits 1 unless the kinetic energy is below 1% of the strain energy at every peak (the
deck takes the peak among such samples) and at 0.4 to 0.6 of it (the loading), the packings
agree, the peak loads and 2P/(pi D) agree between the rank counts within 5%, and (with
--slower) the peak load with slower jaws agrees within 5%: the peak does not depend on the rate.
--plot PNG draws the first seed's load, energy ratio and final damage.
Without options it runs 5 seeds and one 4-rank run (about 17 minutes on 2 cores). Runs one
at a time, under nice; MPI runs oversubscribe (as root they need the OMPI_ALLOW_* variables,
which this script sets).
"""
import argparse
import os
import re
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(here), "common"))
from deck_runs import add_scatter_arguments, packing, rel, run_deck  # noqa: E402

deck = os.path.join(here, "in.quasistatic")

num = r"([-+0-9.eE]+)"
peak_re = re.compile(
    r"RESULT quasistatic: seed \S+, discs (\d+), peak load " + num + r" N/m, tensile strength "
    r"2P/\(pi D\) = " + num + r" Pa, at travel " + num + r" m \(closing 2 travel/D " + num +
    r", " + num + r" transit times\), kinetic energy " + num + r" J/m, strain energy " + num +
    r" J/m, ratio " + num + r" \(at 0.4 to 0.6 of the peak " + num + r"\), timestep " + num +
    r" of the estimate, broken bonds " + num + r"; largest load of all samples " + num)
centre_re = re.compile(r"RESULT quasistatic centre: seed \S+, crack initiation at the centre at "
                       r"load " + num + r" N/m, 2P/\(pi D\) = " + num + r" Pa")
end_re = re.compile(r"RESULT quasistatic centre: .*at the end \(step \d+\): broken bonds " + num +
                    r", damaged discs " + num + r", near the loaded diameter " + num +
                    r", near the centre " + num)
setup_re = re.compile(r"QUASISTATIC setup: .* jaw speed " + num + r" m/s, timestep " + num)


def run(D, seed, ranks, out, extra, mpiexec):
    status, log, wall = run_deck(deck, ranks, out,
                                 ["-var", "D", str(D), "-var", "seed", str(seed)] + extra, mpiexec)
    p, c, s = peak_re.search(log), centre_re.search(log), setup_re.search(log)
    e = end_re.search(log)
    if status != 0 or not (p and c and s and e):
        sys.exit("scatter.py: the run in %s failed (exit %d); see its log.lammps"
                 % (out, status))
    g = [float(x) for x in p.groups()]
    return dict(seed=seed, ranks=ranks, discs=int(g[0]), P=g[1], sigma=g[2], travel=g[3],
                transits=g[5], ek=g[6], es=g[7], ratio=g[8], ratio_half=g[9], dtfrac=g[10],
                broken=g[11], Pall=g[12], Pc=float(c.group(1)), sigmac=float(c.group(2)),
                speed=float(s.group(1)), dt=float(s.group(2)), wall=wall,
                damaged=float(e.group(2)), axial=float(e.group(3)), central=float(e.group(4)),
                packing=packing(out))


def plot(out, D, png):
    """The first run's load and energy ratio against the jaw travel, and its final damage."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = [list(map(float, l.split())) for l in open(os.path.join(out, "quasistatic.curve.dat"))
            if not l.startswith("#")]
    travel = [r[1] * 1e6 for r in rows]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.5))
    ax.plot(travel, [r[3] / 1e3 for r in rows], "k-", label="load (mean over a sample)")
    ax.set_xlabel("travel of each jaw (um)")
    ax.set_ylabel("load P (kN/m)")
    ax2 = ax.twinx()
    ax2.semilogy(travel, [r[4] / r[5] if r[5] > 0 else float("nan") for r in rows], "r-",
                 lw=0.8, label="kinetic / strain energy")
    ax2.axhline(0.01, color="r", ls=":")
    ax2.set_ylabel("kinetic / strain energy", color="r")
    ax.set_title("load and energy ratio (dotted: 1%)")
    atoms = open(os.path.join(out, "quasistatic.final.dump")).read().split("ITEM: ATOMS")[1]
    a = [list(map(float, l.split())) for l in atoms.split("\n")[1:] if l.strip()]
    sc = bx.scatter([r[1] for r in a], [r[2] for r in a], c=[r[3] for r in a], s=4,
                    cmap="inferno_r", vmin=0, vmax=1)
    fig.colorbar(sc, ax=bx, label="damage")
    bx.set_aspect("equal")
    bx.set_title("damage at the end of the run (D = %g m)" % D)
    fig.tight_layout()
    fig.savefig(png, dpi=90)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--D", type=float, default=0.5,
                    help="specimen diameter in m (default 0.5)")
    add_scatter_arguments(ap)
    ap.add_argument("--plot", metavar="PNG", help="draw the first run's curve and damage")
    ap.add_argument("--slower", type=float, default=0,
                    help="also run the first seed with the jaws this many times slower")
    a = ap.parse_args()
    extra = [x for nv in a.var for x in ("-var", nv[0], nv[1])]
    rows = [run(a.D, s, 1, os.path.join(a.out, "seed%d_np1" % s), extra, a.mpiexec) for s in a.seeds]
    if a.ranks > 1:
        rows.append(run(a.D, a.seeds[0], a.ranks,
                        os.path.join(a.out, "seed%d_np%d" % (a.seeds[0], a.ranks)), extra, a.mpiexec))
    if a.slower > 0:
        given = [float(v) for n, v in a.var if n == "transits"]
        others = [x for nv in a.var if nv[0] != "transits" for x in ("-var", nv[0], nv[1])]
        transits = (given[0] if given else 200) * a.slower    # the deck's default is 200
        slow = run(a.D, a.seeds[0], 1, os.path.join(a.out, "seed%d_slower" % a.seeds[0]),
                   others + ["-var", "transits", "%g" % transits], a.mpiexec)
        slow["ranks"] = 1
    if a.plot:
        plot(os.path.join(a.out, "seed%d_np1" % a.seeds[0]), a.D, a.plot)
    print("Quasi-static Brazilian test, D = %g m, jaw speed %.6g m/s, timestep %.6g s"
          % (a.D, rows[0]["speed"], rows[0]["dt"]))
    print("| seed | ranks | discs | peak P (N/m) | 2P/(pi D) (Pa) | transit times to peak "
          "| E_kin/E_strain at peak | at 0.4-0.6 peak | centre crack P (N/m) | its 2P/(pi D) (Pa) "
          "| wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %d | %d | %d | %.8g | %.8g | %.4g | %.3e | %.3e | %.8g | %.8g | %.1f |"
              % (r["seed"], r["ranks"], r["discs"], r["P"], r["sigma"], r["transits"],
                 r["ratio"], r["ratio_half"], r["Pc"], r["sigmac"], r["wall"]))
    if a.slower > 0:
        print("| %d, jaws %g times slower | 1 | %d | %.8g | %.8g | %.4g | %.3e | %.3e | %.8g | %.8g "
              "| %.1f |" % (slow["seed"], a.slower, slow["discs"], slow["P"], slow["sigma"],
                            slow["transits"], slow["ratio"], slow["ratio_half"], slow["Pc"],
                            slow["sigmac"], slow["wall"]))
    ok = all(0.0 <= r["ratio"] < 0.01 and 0.0 <= r["ratio_half"] < 0.01 for r in rows)
    # the specimen splits along the loaded diameter, through the centre
    split = all(r["damaged"] > 0 and r["axial"] >= 0.7 * r["damaged"] and r["central"] > 0
                for r in rows)
    for r in rows:
        print("seed %d on %d rank(s): %d of %d damaged discs near the loaded diameter, %d near "
              "the centre" % (r["seed"], r["ranks"], r["axial"], r["damaged"], r["central"]))
    ok = ok and split
    one = [r for r in rows if r["ranks"] == 1]
    if len(one) > 1:
        for key, name in (("sigma", "2P/(pi D) at the peak"), ("sigmac", "2P/(pi D) at the "
                                                                          "centre crack")):
            v = [r[key] for r in one]
            m, sd = statistics.mean(v), statistics.stdev(v)
            print("%s over %d seeds: mean %.6g Pa, standard deviation %.6g Pa (%.3g%%)"
                  % (name, len(v), m, sd, 100 * sd / m))
    if a.ranks > 1:
        r1, rn = rows[0], rows[-1]
        same = r1["packing"] == rn["packing"]
        dP, dPc = rel(rn["P"], r1["P"]), rel(rn["Pc"], r1["Pc"])
        print("seed %d, 1 against %d ranks: packings %s; peak load %.8g and %.8g N/m, relative "
              "difference %.3e; centre crack load %.8g and %.8g N/m, relative difference %.3e"
              % (r1["seed"], a.ranks, "identical" if same else "DIFFERENT", r1["P"], rn["P"],
                 dP, r1["Pc"], rn["Pc"], dPc))
        ok = ok and same and dP < 0.05 and rel(rn["sigma"], r1["sigma"]) < 0.05
    if a.slower > 0:
        r1 = rows[0]
        dP, dPc = rel(slow["P"], r1["P"]), rel(slow["Pc"], r1["Pc"])
        print("seed %d, jaws %g times slower: peak load %.8g N/m, relative difference %.3e; "
              "centre crack load %.8g N/m, relative difference %.3e"
              % (r1["seed"], a.slower, slow["P"], dP, slow["Pc"], dPc))
        ok = ok and dP < 0.05 and slow["ratio"] < 0.01 and slow["ratio_half"] < 0.01
    print("CHECK %s: a split along the loaded diameter, kinetic energy below 1%% of the strain "
          "energy at every peak and at 0.4 to 0.6 of it%s"
          % ("passed" if ok else "FAILED",
             ", same packing and peak within 5%% on 1 and %d ranks" % a.ranks
             if a.ranks > 1 else "") + (", peak within 5%% with the jaws %g times slower"
                                          % a.slower if a.slower > 0 else ""))
    if a.check and not ok:
        sys.exit(1)


if __name__ == "__main__":
    main()
