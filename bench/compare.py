#!/usr/bin/env python3
"""Side-by-side benchmark of gran/plane/history against LAMMPS's own granular and bonded styles.

  /usr/bin/python3 bench/compare.py                 # all scenes, best of 3 (several minutes)
  /usr/bin/python3 bench/compare.py --quick         # smoke test: tiny sizes, well under a minute
  /usr/bin/python3 bench/compare.py --scenes none --scaling     # strong scaling, 1 and 2 ranks
  /usr/bin/python3 bench/compare.py --scenes none --million     # ~10^6 bonded discs, 2 ranks

Needs tools/setup.sh first (tools/lmp runs LAMMPS with the plugin). The chart needs matplotlib
(the system /usr/bin/python3 has it); without it the report is written and the chart skipped.

Scenes (hexagonal packings of discs of diameter 0.02 m, periodic box, 2 discs per cell):
  unbonded  bench/scene.lmp, 200 x 100 cells, spacing 0.0199: every contact compressed by 1e-4 m
  bonded    bench/scene.lmp, 200 x 100 cells, spacing 0.019998: bonds form at first touch
  small     bench/packing.lmp, 40 x 40 cells (3200 bonded discs)
Each style runs the same scene; BPM (bond_style bpm/rotational) runs bench/bpm.lmp, the same
packing with explicit bonds. Times are the "avg" column of LAMMPS's "MPI task timing breakdown"
(Pair, plus Bond for BPM); a row reports the best of --repeat runs and their spread, the runs
taken round-robin (every style once, then every style again). Ratios are against
gran/hooke/history on the same scene in the same invocation. Memory is the peak resident set of
the LAMMPS process(es) divided by the number of discs.
"""
import argparse
import os
import re
import shlex
import signal
import subprocess
import sys
import tempfile
import textwrap
import time

BENCH = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(BENCH)
LMP = os.path.join(REPO, "tools", "lmp")
TIMEOUT = 600  # seconds per LAMMPS run (default of --timeout)

BASELINE = "gran/hooke/history"
HOOKE = ("pair_style gran/hooke/history 2e7 NULL 0 NULL 0.5 0", "pair_coeff * *")
GRANULAR = ("pair_style granular",
            "pair_coeff * * dmt 3e10 0.5 0.3 0 tangential linear_history 1e7 0.5 0.5 "
            "rolling sds 1e6 0.5 0.1")
BONDED_CT = "1e5 tension 2e6"  # c and [tension T] of the bonded scenes
UNBONDED_CT = "0"

SCENES = {
    "unbonded": {"deck": "scene.lmp", "nx": 200, "ny": 100, "a": "0.0199", "bonded": False,
                 "large": True},
    "bonded": {"deck": "scene.lmp", "nx": 200, "ny": 100, "a": "0.019998", "bonded": True,
               "large": True},
    "small": {"deck": "packing.lmp", "nx": 40, "ny": 40, "a": None, "bonded": True,
              "large": False},
}


def variants(bonded):
    """The styles timed on a scene: list of (name, deck or None for the scene's, pair, coeff)."""
    ct = BONDED_CT if bonded else UNBONDED_CT
    plane = "pair_style gran/plane/history"
    rows = [
        (BASELINE, None) + HOOKE,
        ("gran/plane/history, all features", None, plane,
         f"pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 {ct}"),
        ("gran/plane/history, slip quadratic", None, plane + " slip quadratic",
         f"pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 {ct}"),
        ("gran/plane/history, damping no", None, plane + " damping no",
         f"pair_coeff 1 1 1e10 5e9 0 0 0.5 {ct}"),
        ("gran/plane/history, tangential no", None, plane + " tangential no",
         f"pair_coeff 1 1 1e10 0 0.1 0.1 0.5 {ct}"),
    ]
    if bonded:
        rows.append(("gran/plane/history, cohesion no", None, plane + " cohesion no",
                     "pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 0"))
    rows += [
        ("gran/plane/history, slip elastic", None, plane + " slip elastic",
         f"pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 {ct}"),
        ("gran/plane/history, all off", None, plane + " damping no cohesion no tangential no",
         "pair_coeff 1 1 1e10 0 0 0 0 0"),
        ("granular (dmt, linear_history, rolling sds)", None) + GRANULAR,
    ]
    if bonded:
        rows.append(("bpm/rotational bonds + gran/hooke/history (pair + bond)", "bpm.lmp",
                     None, None))
    return rows


def descendants(pid):
    """Process ids below pid (children, grandchildren, ...), read from /proc."""
    parent = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = open(f"/proc/{entry}/stat").read()
            except OSError:
                continue
            parent[int(entry)] = int(stat.rsplit(")", 1)[1].split()[1])
    found, todo = [], [pid]
    while todo:
        p = todo.pop()
        kids = [c for c, pp in parent.items() if pp == p]
        found += kids
        todo += kids
    return found


def is_lmp(pid):
    """Whether a process runs the LAMMPS binary (named lmp)."""
    try:
        return os.path.basename(os.readlink(f"/proc/{pid}/exe")) == "lmp"
    except OSError:
        return False


def vm_hwm_kib(pid):
    """VmHWM (peak resident set, KiB) of a running process, or None."""
    try:
        for line in open(f"/proc/{pid}/status"):
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    except OSError:
        pass
    return None


def run_lammps(deck, variables, np=1, timeout=TIMEOUT):
    """Runs one LAMMPS deck (serial through tools/lmp, or under mpirun -np np).

    Returns a dict: log (text), the parsed times (see parse_log), rss_kib and rank_max_kib.
    Serial, both are the peak resident set of the LAMMPS process (os.wait4's ru_maxrss;
    tools/lmp execs LAMMPS, so the child is LAMMPS itself). Under mpirun, rss_kib is the sum
    over the ranks of their VmHWM, sampled from /proc every 0.05 s while they run (a rank
    that ends within 0.05 s of its last sample may be counted a little low), and rank_max_kib
    is os.wait4's ru_maxrss of mpirun, which on Linux includes the largest peak of the
    processes it waited for: the largest rank."""
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "log.lammps")
        cmd = [LMP, "-in", os.path.join(BENCH, deck), "-log", log, "-screen", "none", "-nocite"]
        for k, v in variables.items():
            cmd += ["-var", k, str(v)]
        env = dict(os.environ)
        if np > 1:
            cmd = ["mpirun", "-np", str(np)] + cmd
            env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        screen = open(os.path.join(tmp, "screen"), "w+")
        proc = subprocess.Popen(cmd, cwd=tmp, env=env, stdout=screen, stderr=subprocess.STDOUT,
                                start_new_session=True)
        deadline = time.monotonic() + timeout
        hwm = {}  # rank pid -> VmHWM last read (KiB)
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() > deadline:
                os.killpg(proc.pid, signal.SIGKILL)
                os.wait4(proc.pid, 0)
                proc.returncode = -9
                raise RuntimeError(f"timed out after {timeout} s: {shlex.join(cmd)}")
            if np > 1:
                ranks = hwm if len(hwm) == np else [c for c in descendants(proc.pid) if is_lmp(c)]
                for rank in list(ranks):
                    kib = vm_hwm_kib(rank)
                    if kib:
                        hwm[rank] = max(hwm.get(rank, 0), kib)
            time.sleep(0.02 if np == 1 else 0.05)
        proc.returncode = os.waitstatus_to_exitcode(status)
        screen.seek(0)
        output = screen.read()
        screen.close()
        text = open(log).read() if os.path.exists(log) else ""
        if proc.returncode != 0:
            errors = [l for l in (text + output).splitlines() if "ERROR" in l]
            raise RuntimeError(f"LAMMPS failed ({proc.returncode}): {shlex.join(cmd)}\n"
                               + "\n".join(errors or output.splitlines()[-5:]))
    result = parse_log(text)
    result["log"] = text
    result["rss_kib"] = usage.ru_maxrss if np == 1 else sum(hwm.values())
    result["rank_max_kib"] = usage.ru_maxrss
    return result


def parse_log(text):
    """Times and sizes from a LAMMPS log: pair and bond (avg column of the timing breakdown,
    seconds, 0 if absent), loop (loop time), atoms, steps, procs, and the per-rank memory
    line (min, avg, max in MB) if present."""
    section = {}
    for name, avg in re.findall(r"^(\w+)\s*\|\s*\S+\s*\|\s*(\S+)\s*\|", text, re.M):
        section[name] = float(avg)
    loop = re.findall(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if not loop:
        raise RuntimeError("no 'Loop time' line in the LAMMPS log")
    t, procs, steps, atoms = loop[-1]
    mem = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+)",
                     text)
    return {"pair": section.get("Pair", 0.0), "bond": section.get("Bond", 0.0),
            "loop": float(t), "procs": int(procs), "steps": int(steps), "atoms": int(atoms),
            "memory_mb": tuple(float(x) for x in mem[-1]) if mem else None}


def fixed_footprint_kib():
    """Peak resident set of a LAMMPS process (plugin loaded) that creates nothing, in KiB."""
    with tempfile.TemporaryDirectory() as tmp:
        deck = os.path.join(tmp, "empty.lmp")
        open(deck, "w").write("units si\ndimension 2\n")
        proc = subprocess.Popen([LMP, "-in", deck, "-log", "none", "-screen", "none", "-nocite"],
                                cwd=tmp)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
    return usage.ru_maxrss


def bench_scene(name, scene, steps, repeat, np, quick, timeout, footprint_kib):
    """Times every variant of one scene, round-robin over the repeats.

    Returns the rows (dicts: name, best, worst, ratio, kb and net_kb (peak resident set per
    disc, and the same less footprint_kib per rank), atoms, pair, coeff, deck) and the deck
    variables common to all."""
    nx, ny = (20, 10) if quick else (scene["nx"], scene["ny"])
    common = {"nx": nx, "ny": ny, "steps": steps}
    if scene["a"]:
        common["a"] = scene["a"]
    todo = variants(scene["bonded"])
    times = {v[0]: [] for v in todo}
    rss = {v[0]: 0 for v in todo}
    atoms = {}
    for r in range(repeat):
        for vname, own_deck, pair, coeff in todo:
            variables = dict(common)
            if own_deck is None:
                deck = scene["deck"]
                variables.update(pair=pair, coeff=coeff)
            else:
                deck = own_deck
                variables.setdefault("a", "0.019998")  # bpm.lmp takes a; packing.lmp fixes it
            print(f"  {name}: {vname} (run {r + 1}/{repeat})", file=sys.stderr)
            res = run_lammps(deck, variables, np, timeout)
            times[vname].append(res["pair"] + res["bond"])
            rss[vname] = max(rss[vname], res["rss_kib"])
            atoms[vname] = res["atoms"]
    base = min(times[BASELINE])
    rows = []
    for vname, own_deck, pair, coeff in todo:
        t = times[vname]
        rows.append({"name": vname, "best": min(t), "worst": max(t), "ratio": min(t) / base,
                     "kb": rss[vname] * 1.024 / atoms[vname],
                     "net_kb": (rss[vname] - np * footprint_kib) * 1.024 / atoms[vname],
                     "atoms": atoms[vname],
                     "pair": pair, "coeff": coeff, "deck": own_deck or scene["deck"]})
    return rows, common


def scene_table(name, rows, common, repeat, np, footprint_kib):
    """Markdown section for one scene."""
    atoms = rows[0]["atoms"]
    steps = common["steps"]
    out = [f"## Scene `{name}`: {atoms} discs, {steps} steps, best of {repeat}"
           + (f", {np} MPI ranks" if np > 1 else ""), ""]
    out += ["| style | pair time (s) best | spread (min-max) | ratio to gran/hooke/history "
            "| KB per disc | net KB per disc |", "| --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        out.append(f"| {r['name']} | {r['best']:.4g} | {r['best']:.4g} - {r['worst']:.4g} | "
                   f"{r['ratio']:.2f} | {r['kb']:.2f} | {r['net_kb']:.2f} |")
    out.append("")
    how = "ru_maxrss of the LAMMPS process" if np == 1 else "sum of the ranks' VmHWM"
    out.append(f"Pair time: the avg column of the Pair line of LAMMPS's timing breakdown (BPM: "
               f"Pair + Bond). KB per disc: peak resident set ({how}) / discs, 1 KB = 1000 "
               f"bytes; it includes the fixed footprint of a LAMMPS process that creates "
               f"nothing, {footprint_kib * 1.024 / 1000:.1f} MB per rank, which net KB per "
               f"disc leaves out. Lines run (deck, variables "
               f"{', '.join(f'{k}={v}' for k, v in common.items())}):")
    out.append("")
    for r in rows:
        lines = f"`{r['pair']}` / `{r['coeff']}`" if r["pair"] else "its own styles and fixes"
        out.append(f"- {r['name']}: bench/{r['deck']}, {lines}")
    out.append("")
    return "\n".join(out)


def scaling(nx, ny, steps, timeout):
    """Strong scaling on the unbonded scene: loop time on 1 and 2 ranks; Markdown section."""
    ct = UNBONDED_CT
    cases = [(BASELINE,) + HOOKE,
             ("gran/plane/history, all features", "pair_style gran/plane/history",
              f"pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 {ct}")]
    out = [f"## Strong scaling: unbonded scene, {nx} x {ny} cells, {steps} steps", "",
           "| style | discs | loop time 1 rank (s) | loop time 2 ranks (s) | speed-up |",
           "| --- | --- | --- | --- | --- |"]
    for vname, pair, coeff in cases:
        loop = {}
        for np in (1, 2):
            print(f"  scaling: {vname}, {np} rank(s)", file=sys.stderr)
            res = run_lammps("scene.lmp", {"nx": nx, "ny": ny, "a": "0.0199", "steps": steps,
                                           "pair": pair, "coeff": coeff}, np, timeout)
            loop[np] = res["loop"]
        out.append(f"| {vname} | {res['atoms']} | {loop[1]:.4g} | {loop[2]:.4g} | "
                   f"{loop[1] / loop[2]:.2f} |")
    out.append("")
    return "\n".join(out)


def million(nx, ny, steps, np, timeout):
    """A large bonded packing (gran/plane/history, all features) on np ranks; Markdown section."""
    print(f"  million: {nx} x {ny} cells on {np} ranks", file=sys.stderr)
    res = run_lammps("scene.lmp", {"nx": nx, "ny": ny, "a": "0.019998", "steps": steps,
                                   "pair": "pair_style gran/plane/history",
                                   "coeff": f"pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 {BONDED_CT}"},
                     np, timeout)
    n = res["atoms"]
    mem = res["memory_mb"]
    # the same packing at the size of the bonded scene, on as many ranks: time per disc-step
    ref_steps = 100
    print(f"  million: reference 200 x 100 cells on {np} ranks", file=sys.stderr)
    ref = run_lammps("scene.lmp", {"nx": 200, "ny": 100, "a": "0.019998", "steps": ref_steps,
                                   "pair": "pair_style gran/plane/history",
                                   "coeff": f"pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 {BONDED_CT}"},
                     np, timeout)
    per_step = res["loop"] / (n * steps)
    per_step_ref = ref["loop"] / (ref["atoms"] * ref_steps)
    out = [f"## Large bonded packing: {n} discs, {steps} steps, {np} MPI rank(s), "
           "gran/plane/history all features", "",
           "| quantity | value |", "| --- | --- |",
           f"| loop time (s) | {res['loop']:.4g} |",
           f"| pair time, avg over ranks (s) | {res['pair']:.4g} |",
           f"| wall time per disc-step (s) | {per_step:.3g} |",
           f"| the same for {ref['atoms']} discs, {ref_steps} steps, {np} rank(s) (s) | "
           f"{per_step_ref:.3g} |",
           f"| ratio | {per_step / per_step_ref:.2f} |",
           f"| peak resident set, all ranks (MB) | {res['rss_kib'] * 1.024 / 1000:.0f} |",
           f"| peak resident set per disc (KB) | {res['rss_kib'] * 1.024 / n:.2f} |",
           f"| peak resident set, largest rank (MB) | {res['rank_max_kib'] * 1.024 / 1000:.0f} |"]
    if mem:
        out.append(f"| LAMMPS 'Per MPI rank memory allocation' min/avg/max (MB) | "
                   f"{mem[0]:.4g} / {mem[1]:.4g} / {mem[2]:.4g} |")
    out += ["", "Peak resident set, all ranks: " + ("the sum over the ranks of VmHWM (/proc, "
            "sampled every 0.05 s while they run); largest rank: os.wait4's ru_maxrss of mpirun "
            "(Linux counts the peak of the processes it waited for)" if np > 1 else
            "ru_maxrss of the LAMMPS process (os.wait4)") + ". Both include each process's "
            "fixed footprint (binary, libraries, MPI: about 20 MB). LAMMPS's own per-rank figure "
            "is what its large arrays and page pools (neighbor lists, contact history) have "
            "allocated at the start of the run: reserved, not necessarily touched, so it can "
            "exceed the resident set.", ""]
    return "\n".join(out)


def chart(results, path):
    """Bar chart of the ratios to gran/hooke/history, one bar per scene in each style's group."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no chart (use /usr/bin/python3)", file=sys.stderr)
        return False
    present = {r["name"] for rows in results.values() for r in rows}
    names = [v[0] for v in variants(bonded=True) if v[0] in present]
    width = 0.8 / len(results)
    fig, ax = plt.subplots(figsize=(12, 5.5))
    for k, (scene, rows) in enumerate(results.items()):
        ratio = {r["name"]: r["ratio"] for r in rows}
        xs = [i + (k - (len(results) - 1) / 2) * width for i, n in enumerate(names) if n in ratio]
        bars = ax.bar(xs, [ratio[n] for n in names if n in ratio], width, label=scene)
        ax.bar_label(bars, fmt="%.1f", fontsize=7)
    ax.axhline(1.0, color="black", linewidth=0.8)
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels([textwrap.fill(n, 20) for n in names], fontsize=7)
    ax.set_ylabel("pair time / gran/hooke/history pair time")
    ax.set_title("Cost per step relative to gran/hooke/history (same scene, same run)")
    ax.legend(title="scene")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def machine():
    """One line naming the machine, the date and the commit the report was made on."""
    cpu = "unknown CPU"
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    git = ["git", "-C", REPO]
    commit = subprocess.run(git + ["rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    dirty = subprocess.run(git + ["status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout.strip()
    return (f"{time.strftime('%Y-%m-%d %H:%M')}, {cpu} ({os.cpu_count()} cores), commit "
            f"{commit}{' with uncommitted changes' if dirty else ''}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--scenes", default="unbonded,bonded,small",
                   help="comma-separated scenes (unbonded, bonded, small), or 'none'")
    p.add_argument("--steps-large", type=int, default=200, help="steps, 40,000-disc scenes")
    p.add_argument("--steps-small", type=int, default=2000, help="steps, scene small")
    p.add_argument("--repeat", type=int, default=3, help="runs per style (best is reported)")
    p.add_argument("--np", type=int, default=1, help="MPI ranks for the scenes (mpirun)")
    p.add_argument("--quick", action="store_true",
                   help="smoke test: scenes at 20 x 10 cells, 20 steps, 1 run")
    p.add_argument("--scaling", action="store_true",
                   help="strong scaling, unbonded scene, 1 and 2 ranks")
    p.add_argument("--scaling-nx", type=int, default=250)
    p.add_argument("--scaling-ny", type=int, default=200)
    p.add_argument("--scaling-steps", type=int, default=100)
    p.add_argument("--million", action="store_true",
                   help="bonded packing of ~10^6 discs on --million-np ranks")
    p.add_argument("--million-nx", type=int, default=1000)
    p.add_argument("--million-ny", type=int, default=500)
    p.add_argument("--million-steps", type=int, default=100)
    p.add_argument("--million-np", type=int, default=2)
    p.add_argument("--timeout", type=int, default=TIMEOUT, help="seconds per LAMMPS run")
    p.add_argument("--out", default=None,
                   help="Markdown report (default bench/compare.md; with --quick a temporary file)")
    p.add_argument("--png", default=None,
                   help="bar chart of the ratios ('none': no chart; default docs/performance.png; "
                   "with --quick none, so that a smoke test leaves the docs' chart alone)")
    args = p.parse_args()
    if args.out is None:
        args.out = (os.path.join(tempfile.gettempdir(), "planedem-compare-quick.md") if args.quick
                    else os.path.join(BENCH, "compare.md"))
    if args.png is None:
        args.png = "none" if args.quick else os.path.join(REPO, "docs", "performance.png")
    if not os.path.exists(os.path.join(REPO, "build", "planedem.env")):
        sys.exit("run tools/setup.sh first")
    if args.quick:
        args.steps_large = args.steps_small = 20
        args.repeat = 1
    scenes = [] if args.scenes == "none" else args.scenes.split(",")
    for s in scenes:
        if s not in SCENES:
            sys.exit(f"unknown scene {s!r}: choose from {', '.join(SCENES)}")

    report = ["# gran/plane/history against LAMMPS styles", "",
              "Reproduce (from the repository root): `"
              + shlex.join([sys.executable, "bench/compare.py"] + sys.argv[1:]) + "`", "",
              "Run " + machine() + ".", ""]
    results = {}
    footprint = fixed_footprint_kib()
    for s in scenes:
        steps = args.steps_large if SCENES[s]["large"] else args.steps_small
        rows, common = bench_scene(s, SCENES[s], steps, args.repeat, args.np, args.quick,
                                   args.timeout, footprint)
        results[s] = rows
        report.append(scene_table(s, rows, common, args.repeat, args.np, footprint))
    if args.scaling:
        report.append(scaling(args.scaling_nx, args.scaling_ny, args.scaling_steps, args.timeout))
    if args.million:
        report.append(million(args.million_nx, args.million_ny, args.million_steps,
                              args.million_np, args.timeout))
    if results and args.png != "none" and chart(results, args.png):
        report.append(f"Chart of the ratios: {args.png}\n")
    text = "\n".join(report)
    print(text)
    with open(args.out, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
