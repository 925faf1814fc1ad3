#!/usr/bin/python3
"""Means and standard errors of gouge-shear time series over windows of strain.

    PYTHONPATH=build-release/python /usr/bin/python3 scripts/strain_windows.py \
        --window 1.5 --columns bulk_solid_fraction,bulk_q_over_p \
        --run walls-1000=out/w1000/timeseries.csv --run walls-2000=out/w2000/timeseries.csv > windows.csv

For each run and each whole window [a, a + w) of strain from --from on (the
last one also keeps the samples at its end; a partial window at the end of a
run is left out, with a note on stderr), every column's
mean and its standard error by block averaging (Flyvbjerg & Petersen 1989, the
rule of gouge.block_average, which gouge-shear's summary.json uses), and
whether the blocking found a plateau (if not, the error is a lower bound).
A run's mean thickness over the window is written too, so that a measure can
be read against d/H. CSV on standard output; with --plot, a figure of each
column against strain (one panel a column, one series a run), with optional
reference bands (--band COLUMN=MEAN,SEM,LABEL: mean ± 2 standard errors).
"""
import argparse
import csv
import sys


def read_series(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"strain_windows: cannot read {path}: {e.strerror}")
    if not rows:
        sys.exit(f"strain_windows: {path} has no rows")
    if None in rows[-1].values():  # a row cut short (a run killed while writing elsewhere)
        rows.pop()
    return rows


def parse_band(spec, columns):
    """COLUMN=MEAN,SEM,LABEL -> (column, mean, sem, label)."""
    col, sep, rest = spec.partition("=")
    parts = rest.split(",", 2)
    if not sep or len(parts) != 3:
        sys.exit(f"strain_windows: --band takes COLUMN=MEAN,SEM,LABEL, not '{spec}'")
    if col not in columns:
        sys.exit(f"strain_windows: --band names column '{col}', which is not in --columns")
    try:
        return col, float(parts[0]), float(parts[1]), parts[2]
    except ValueError:
        sys.exit(f"strain_windows: --band '{spec}': MEAN and SEM must be numbers")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", action="append", required=True, metavar="NAME=TIMESERIES",
                    help="a run's name and its timeseries.csv (repeat for several runs)")
    ap.add_argument("--columns", default="bulk_solid_fraction,bulk_q_over_p",
                    help="comma-separated columns of timeseries.csv")
    ap.add_argument("--window", type=float, default=1.0, help="window width in strain")
    ap.add_argument("--from", dest="start", type=float, default=0.0, help="strain of the first window's start")
    ap.add_argument("--plot", metavar="PNG", help="also draw the windows' means against strain")
    ap.add_argument("--band", action="append", default=[], metavar="COLUMN=MEAN,SEM,LABEL",
                    help="a reference drawn as mean ± 2 sem in COLUMN's panel")
    args = ap.parse_args()
    if not args.window > 0.0:
        sys.exit("strain_windows: --window must be positive")
    try:
        import gouge
    except ImportError:
        sys.exit("strain_windows: cannot import gouge (set PYTHONPATH to BUILD/python, docs/python.md)")
    import numpy as np

    columns = [c for c in args.columns.split(",") if c]
    bands = [parse_band(b, columns) for b in args.band]
    if bands and not args.plot:
        sys.exit("strain_windows: --band is drawn only with --plot")
    runs = []  # every input is read and checked before anything is written
    for spec in args.run:
        name, sep, path = spec.partition("=")
        if not sep or not name or not path:
            sys.exit(f"strain_windows: --run takes NAME=TIMESERIES, not '{spec}'")
        rows = read_series(path)
        missing = [c for c in columns + ["strain", "thickness"] if c not in rows[0]]
        if missing:
            sys.exit(f"strain_windows: {path} has no column {', '.join(missing)}")
        runs.append((name, path, rows))
    out = csv.writer(sys.stdout, lineterminator="\n")
    header = ["run", "strain_from", "strain_to", "samples", "thickness"]
    for c in columns:
        header += [c, c + "_sem", c + "_plateau"]
    out.writerow(header)
    drawn = {}  # run -> column -> (centres, means, sems)
    for name, path, rows in runs:
        try:
            strain = np.array([float(r["strain"]) for r in rows])
        except ValueError:
            sys.exit(f"strain_windows: {path}: a strain that is not a number")
        last = float(strain[-1])
        # a run's last sample lies within a sampling interval of its end
        spacing = float(np.median(np.diff(strain))) if len(strain) > 1 else 0.0
        slack = max(0.01 * args.window, 2.0 * spacing)
        k = 0
        while args.start + (k + 1) * args.window <= last + slack:
            a, b = args.start + k * args.window, args.start + (k + 1) * args.window
            final = b >= last - slack  # the last window keeps the run's last samples
            sel = [r for r, g in zip(rows, strain) if a <= g < b or (final and g >= b)]
            k += 1
            if len(sel) < 2:
                continue
            line = [name, f"{a:g}", f"{b:g}", len(sel), f"{np.mean([float(r['thickness']) for r in sel]):.4f}"]
            for c in columns:
                values = np.array([float(r[c]) for r in sel])
                values = values[np.isfinite(values)]
                if len(values) < 2:
                    line += ["nan", "nan", "false"]
                    continue
                res = gouge.block_average(values)
                line += [f"{float(res['mean']):.6g}", f"{float(res['sem']):.3g}", str(bool(res["plateau"])).lower()]
                series = drawn.setdefault(name, {}).setdefault(c, ([], [], []))
                series[0].append(0.5 * (a + b)), series[1].append(float(res["mean"])), series[2].append(float(res["sem"]))
            out.writerow(line)
        end = args.start + k * args.window
        if last - end > slack:
            print(f"strain_windows: {name}: the samples after strain {end:g} (to {last:g}) fill no whole window",
                  file=sys.stderr)
    if args.plot:
        plot(args.plot, columns, drawn, bands, args.window)


def plot(path, columns, drawn, bands, window):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(columns), figsize=(5.2 * len(columns), 4.0), squeeze=False)
    for ax, c in zip(axes[0], columns):
        for col, m, e, label in bands:
            if col == c:
                ax.axhspan(m - 2 * e, m + 2 * e, color="0.85", label=label + " (± 2 s.e.)")
        for name, by_column in drawn.items():
            if c in by_column:
                x, y, e = by_column[c]
                ax.errorbar(x, y, e, fmt="o-", capsize=3, label=name)
        ax.set_xlabel(f"shear strain (centres of windows of {window:g})")
        ax.set_ylabel(c)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
