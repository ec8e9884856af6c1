"""The report's figures: error against Loop time and against the resolution, log-log."""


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
