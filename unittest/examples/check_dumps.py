#!/usr/bin/env python3
"""Checks what the examples write, with readers that are not LAMMPS's own.

  check_dumps.py OUTDIR LOGFILE                     examples/beam
  check_dumps.py --dumps PARTICLES BONDS NATOMS     any particle dump + its dump local
  check_dumps.py --brazilian OUTDIR LOGFILE         examples/brazilian
  check_dumps.py --collapse DIR1 LOG1 DIR2 LOG2     examples/collapse: cohesive, then cohesionless

For the beam:
- the RESULT line: a first crack, then the crack running through (later);
- beam.discs.dump through ASE's LAMMPS dump reader: every frame has all discs, the columns
  that OVITO and the README promise, positions that match a plain parse of the same file;
- the damage: the discs that lost bonds sit near midspan;
- beam.bonds.dump: the header of a LAMMPS dump local file that OVITO's reader takes as bonds
  (ITEM: NUMBER OF BONDS, ITEM: BONDS with the column names), atom ids that exist.
"""
import math
import re
import sys

import ase.io

REQUIRED = ["id", "type", "x", "y", "z", "radius", "vx", "vy", "omegaz", "fx", "fy", "tqz"]
BOND_COLUMNS = ["batom1", "batom2", "Fn", "Fs", "M", "width", "tension_fraction"]


def frames(path, label):
    """Plain parse of a LAMMPS text dump: list of (timestep, columns, rows)."""
    out, lines, k = [], open(path).read().splitlines(), 0
    while k < len(lines):
        assert lines[k] == "ITEM: TIMESTEP", (path, k, lines[k])
        step = int(lines[k + 1])
        assert lines[k + 2] == f"ITEM: NUMBER OF {label}", (path, lines[k + 2])
        n = int(lines[k + 3])
        assert lines[k + 4].startswith("ITEM: BOX BOUNDS"), lines[k + 4]
        head = lines[k + 8].split()
        assert head[:2] == ["ITEM:", label], head
        cols = head[2:]
        rows = [l.split() for l in lines[k + 9:k + 9 + n]]
        assert all(len(r) == len(cols) for r in rows)
        out.append((step, cols, rows))
        k += 9 + n
    return out


def check_dump_pair(particles, bonds, natoms_expected=None):
    """Columns, counts and ids of a particle dump and its dump local of bonds; returns
    (particle frames, bond frames)."""
    discs = frames(particles, "ATOMS")
    cols = discs[0][1]
    for c in REQUIRED:
        assert c in cols, f"column {c} missing from {particles}"
    natoms = len(discs[0][2])
    if natoms_expected is not None:
        assert natoms == natoms_expected, (natoms, natoms_expected)
    ase_frames = ase.io.read(particles, format="lammps-dump-text", index=":")
    assert len(ase_frames) == len(discs), (len(ase_frames), len(discs))
    ix, iy, iid = cols.index("x"), cols.index("y"), cols.index("id")
    for atoms, (step, _, rows) in zip(ase_frames, discs):
        assert len(atoms) == natoms == len(rows), (step, len(atoms), natoms)
        plain = sorted((int(r[iid]), float(r[ix]), float(r[iy])) for r in rows)    # ASE sorts by id
        for (i, x, y), p in zip(plain, atoms.get_positions()):
            assert abs(p[0] - x) < 1e-9 and abs(p[1] - y) < 1e-9, (step, i)
    bond_frames = frames(bonds, "BONDS")
    ids = {int(r[iid]) for r in discs[0][2]}
    for step, bcols, rows in bond_frames:
        assert bcols == BOND_COLUMNS, bcols
        for r in rows:
            assert int(r[0]) in ids and int(r[1]) in ids, r
    return discs, bond_frames


def main_pair():
    """check_dumps.py --dumps PARTICLES BONDS NATOMS: the dump checks alone."""
    discs, bonds = check_dump_pair(sys.argv[2], sys.argv[3], int(sys.argv[4]))
    print(f"{sys.argv[2]}: {len(discs)} frames of {sys.argv[4]} particles; "
          f"{sys.argv[3]}: {len(bonds)} frames")
    return 0


def main_brazilian():
    """check_dumps.py --brazilian OUTDIR LOGFILE: a crack through the centre, and dumps."""
    out, log = sys.argv[2], sys.argv[3]
    num = r"([-+0-9.eE]+)"
    m = re.search(rf"^RESULT brazilian: peak load {num} N/m, tensile strength 2P/\(pi D\) = {num} "
                  rf"Pa, broken bonds {num}, damaged discs {num}, of which near the loaded "
                  rf"diameter {num} and near the centre {num}", open(log).read(), re.M)
    assert m, "no RESULT line"
    peak, sigma, broken, damaged, axial, central = (float(g) for g in m.groups())
    # The quick demo's crack pattern is chaotic (timestep fractions 0.26 to 0.36 of the estimate
    # put 25% to 100% of its damage along the diameter): the split along the loaded diameter is
    # checked on the quasi-static deck (scatter.py --check, CTest example_brazilian_quasistatic).
    assert peak > 0 and sigma > 0 and broken > 10, m.group(0)
    assert central > 0, "the crack does not pass the centre"
    discs, bonds = check_dump_pair(f"{out}/brazilian.discs.dump", f"{out}/brazilian.bonds.dump")
    print(f"brazilian: peak {peak:.4g} N/m, strength {sigma:.4g} Pa, {axial:.0f} of {damaged:.0f} "
          f"damaged discs along the loaded diameter, {central:.0f} at the centre; "
          f"{len(discs)} dump frames")
    return 0


def collapse_run(out, log):
    """RESULT and dump checks of one examples/collapse run; returns (runout, tensile, broken)."""
    text = open(log).read()
    num = r"([-+0-9.eE]+)"
    m = re.search(rf"^collapse: settled column {num} m wide, {num} m high, {num} discs of (\w+)",
                  text, re.M)
    assert m, f"{log}: no settled-column line"
    width, height, ndiscs = float(m.group(1)), float(m.group(2)), int(m.group(3))
    r = re.search(rf"^RESULT collapse (\w+): after {num} s runout {num} column widths "
                  rf"\(front at {num} m\), final height {num} of the settled height, "
                  rf"tensile contacts {num}, broken bonds {num}", text, re.M)
    assert r, f"{log}: no RESULT line"
    runout, tensile, broken = float(r.group(3)), float(r.group(6)), float(r.group(7))
    discs, bonds = check_dump_pair(f"{out}/collapse.discs.dump", f"{out}/collapse.bonds.dump",
                                   ndiscs)
    # energy bound: gravity is the only source, so no disc may move faster than a free fall
    # from the settled column's top (20% margin for momentum passed on in collisions), and
    # none may rise above that top by more than the column's diagonal allows (toppling)
    vmax = 1.2 * math.sqrt(2 * 9.81 * height)
    ytop = math.hypot(width, height) + 0.01
    for step, cols, rows in discs:
        ivx, ivy, iy = cols.index("vx"), cols.index("vy"), cols.index("y")
        for row in rows:
            v = math.hypot(float(row[ivx]), float(row[ivy]))
            assert v < vmax, f"{out}: a disc at {v:.3g} m/s at step {step} (bound {vmax:.3g})"
            assert -0.01 < float(row[iy]) < ytop, f"{out}: a disc at y = {row[iy]} at step {step}"
    # and the mechanical energy (kinetic + rotational + gravity) never grows: contacts only
    # store (a little) or dissipate; allowance 0.5% of M g h for the energy stored at the start
    step0, cols, rows = discs[0]
    im, ir = cols.index("mass"), cols.index("radius")
    iw, ivx, ivy, iy = cols.index("omegaz"), cols.index("vx"), cols.index("vy"), cols.index("y")

    def mechanical(rows):
        e = 0.0
        for row in rows:
            m, r = float(row[im]), float(row[ir])
            v2 = float(row[ivx]) ** 2 + float(row[ivy]) ** 2
            e += 0.5 * m * v2 + 0.25 * m * r * r * float(row[iw]) ** 2 + m * 9.81 * float(row[iy])
        return e

    scale = sum(float(row[im]) for row in rows) * 9.81 * height
    e_prev = mechanical(rows)
    for step, _, rows in discs[1:]:
        e = mechanical(rows)
        grew = (e - e_prev) / scale
        assert grew < 0.005, f"{out}: mechanical energy grew by {grew:.3g} M g h at step {step}"
        e_prev = min(e, e_prev)
    # the front is at or beyond the gate (a column that stands has runout ~ 0)
    assert runout > -0.1, (log, runout)
    return runout, tensile, broken, len(discs), ndiscs


def main_collapse():
    """check_dumps.py --collapse DIR1 LOG1 DIR2 LOG2: the cohesive run forms bonds and runs out
    less than the cohesionless one; both keep within the energy that gravity supplies."""
    coh = collapse_run(sys.argv[2], sys.argv[3])
    dry = collapse_run(sys.argv[4], sys.argv[5])
    assert coh[1] > 0 and coh[2] > 0, f"cohesive run: tensile contacts {coh[1]}, broken {coh[2]}"
    assert dry[1] == 0 and dry[2] == 0, f"cohesionless run with bonds: {dry[1]}, {dry[2]}"
    assert coh[0] < 0.9 * dry[0], f"runout cohesive {coh[0]} not below cohesionless {dry[0]}"
    print(f"collapse: runout {coh[0]:.4g} (cohesive, {coh[1]:.0f} tensile contacts) vs "
          f"{dry[0]:.4g} (cohesionless) column widths; {coh[3]} and {dry[3]} frames of "
          f"{coh[4]} discs")
    return 0


def main():
    if sys.argv[1] == "--collapse":
        return main_collapse()
    if sys.argv[1] == "--dumps":
        return main_pair()
    if sys.argv[1] == "--brazilian":
        return main_brazilian()
    out, log = sys.argv[1], sys.argv[2]
    text = open(log).read()
    num = r"([-+0-9.eE]+)"
    m = re.search(rf"^RESULT beam: first crack at t = {num} s .* broken through at t = {num} s", text, re.M)
    assert m, "no RESULT line"
    tcrack, tsep = float(m.group(1)), float(m.group(2))
    assert tcrack > 0 and tsep > tcrack, (tcrack, tsep)

    discs, bonds = check_dump_pair(f"{out}/beam.discs.dump", f"{out}/beam.bonds.dump")
    assert "d_damage" in discs[0][1], "column d_damage missing from beam.discs.dump"
    natoms = len(discs[0][2])
    ix = discs[0][1].index("x")

    # the last frame: damaged beam discs sit at midspan
    step, cols, rows = discs[-1]
    it, idm = cols.index("type"), cols.index("d_damage")
    damaged = [float(r[ix]) for r in rows if r[it] == "1" and float(r[idm]) > 0]
    assert damaged, "no damaged disc in the last frame"
    near = sum(1 for x in damaged if abs(x) < 0.05)
    assert near >= 0.5 * len(damaged), f"{near} of {len(damaged)} damaged discs near midspan"

    assert len(bonds[0][2]) > natoms, "too few bonds in the first frame"
    print(f"beam: {len(discs)} frames of {natoms} discs, {len(bonds[0][2])} bonds at first, "
          f"crack at {tcrack:.4g} s, through at {tsep:.4g} s, {len(damaged)} damaged discs "
          f"({near} near midspan)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
