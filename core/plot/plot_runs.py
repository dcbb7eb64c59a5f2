"""Figures of SoftAfford runs over time, several runs overlaid (run by `softafford plot`).

usage: plot_runs.py --out DIR (--run LOG_CSV LABEL STRAIN_MAX STRAIN_MIN MEASURE)...
       plot_runs.py --out DIR (--sweep SWEEP_DIR LABEL | --sets SETS_JSON LABEL)...

STRAIN_MAX and STRAIN_MIN are the run's limits.strain_limit bounds ("none" without a limit),
MEASURE its strain measure. Writes DIR/loss.png, DIR/max_strain.png, DIR/tracking_error.png
(when a log has the tracking_error column), DIR/actions.png and DIR/overview.png, and prints
each file written. With --sweep (a `softafford sweep` directory: sweep.csv, summary.json):
DIR/sweep.png, the estimated affordance against the final total strain of every run
(converged filled, others hollow) with the reciprocal fit strain = a / affordance + b and
Spearman's rho, p and the fit's RMSE (paper Fig. 12), one panel per sweep. With --sets (a
manipulability_sets.json of `softafford affordance` or `sweep`): DIR/manipulability_sets.png
(paper Fig. 7), one row per combination and one panel per marker, each with the single-contact
manipulability sets J_ij G_j, their Minkowski sum and the marker's loss-decrease direction
drawn to the sum's reach; 2D only (a 3D file is reported and skipped). Exit status 2 for bad
input or a missing matplotlib, 1 for other failures.
Standard library and matplotlib only (Debian's python3-matplotlib), Agg backend.
"""

import csv
import json
import math
import os
import re
import sys

ACTION_COLUMN = re.compile(r"^action(\d+)_([xyz])$")


def fail(message):
    """Exit status 2 with `message`; one located in a file starts "FILE:LINE:COL: error: "."""
    located = re.match(r"^[^ ]+:\d+(:\d+)?: error: ", message)
    sys.stderr.write(("" if located else "plot_runs.py: error: ") + message + "\n")
    sys.exit(2)


def parse_arguments(argv):
    out_dir, runs, sweeps, sets, i = None, [], [], [], 0
    while i < len(argv):
        if argv[i] == "--out" and i + 1 < len(argv):
            out_dir = argv[i + 1]
            i += 2
        elif argv[i] == "--run" and i + 5 < len(argv):
            log, label, strain_max, strain_min, measure = argv[i + 1:i + 6]
            runs.append({"log": log, "label": label, "measure": measure,
                         "strain_max": None if strain_max == "none" else float(strain_max),
                         "strain_min": None if strain_min == "none" else float(strain_min)})
            i += 6
        elif argv[i] == "--sweep" and i + 2 < len(argv):
            sweeps.append({"dir": argv[i + 1], "label": argv[i + 2]})
            i += 3
        elif argv[i] == "--sets" and i + 2 < len(argv):
            sets.append({"path": argv[i + 1], "label": argv[i + 2]})
            i += 3
        else:
            fail("unexpected argument %r (usage: --out DIR (--run LOG LABEL MAX MIN MEASURE)...)"
                 % argv[i])
    if out_dir is None or not (runs or sweeps or sets) or (runs and (sweeps or sets)):
        fail("expected --out DIR and at least one --run, or at least one --sweep or --sets")
    return out_dir, runs, sweeps, sets


def read_sweep(sweep):
    table = os.path.join(sweep["dir"], "sweep.csv")
    try:
        with open(table, newline="") as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(sweep["dir"], "summary.json")) as f:
            sweep["summary"] = json.load(f)
    except (OSError, ValueError) as e:
        fail("cannot read the sweep in %s: %s" % (sweep["dir"], e))
    sweep["rows"] = [(float(r["affordance"]), number(r["final_total_strain"]),
                      r["converged"] == "1") for r in rows]
    return sweep


def draw_sweeps(plt, out_dir, sweeps):
    fig, axes = plt.subplots(1, len(sweeps), figsize=(5.5 * len(sweeps), 4.5), squeeze=False)
    for ax, sweep in zip(axes.flat, sweeps):
        s = sweep["summary"]
        done = [(a, e) for a, e, c in sweep["rows"] if c]
        other = [(a, e) for a, e, c in sweep["rows"] if not c]
        if done:
            ax.scatter([a for a, _ in done], [e for _, e in done], s=14, label="converged")
        if other:
            ax.scatter([a for a, _ in other], [e for _, e in other], s=14,
                       facecolors="none", edgecolors="gray", label="not converged")
        a, b = s.get("fit_a"), s.get("fit_b")
        if done and a is not None and b is not None:
            lo = min(x for x, _ in done)
            hi = max(x for x, _ in done)
            xs = [lo + (hi - lo) * k / 100.0 for k in range(101)]
            ax.plot(xs, [a / x + b for x in xs], color="red",
                    label="fit %.3g / x + %.3g" % (a, b))
        ax.set_title("%s: rho %s, p %s, rmse %s" % (
            sweep["label"], "%.3f" % s["spearman_rho"] if s.get("spearman_rho") is not None
            else "-", "%.2g" % s["spearman_p"] if s.get("spearman_p") is not None else "-",
            "%.2g" % s["fit_rmse"] if s.get("fit_rmse") is not None else "-"),
            fontsize="small")
        ax.set_xlabel("estimated affordance")
        ax.set_ylabel("final total strain energy (%s)" % s.get("strain_unit", ""))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="x-small")
    fig.tight_layout()
    path = os.path.join(out_dir, "sweep.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(path)


def read_sets(entry):
    try:
        with open(entry["path"]) as f:
            entry["data"] = json.load(f)
        entry["combinations"] = entry["data"]["combinations"]
        entry["dimension"] = int(entry["data"]["dimension"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail("cannot read the manipulability sets in %s: %s" % (entry["path"], e))
    return entry


def closed(vertices):
    """x and y in mm of a polygon's vertices, closed."""
    xs = [1e3 * v[0] for v in vertices]
    ys = [1e3 * v[1] for v in vertices]
    return xs + xs[:1], ys + ys[:1]


def draw_marker_sets(ax, combination, marker, colors):
    for j, (vertices, node) in enumerate(zip(marker["contact_sets"], combination["contacts"])):
        xs, ys = closed(vertices)
        ax.fill(xs, ys, color=colors[j % len(colors)], alpha=0.35, linewidth=1.0,
                edgecolor=colors[j % len(colors)],
                label="J G, contact %d (%.3g mm^2)" % (node, 1e6 * marker["contact_areas"][j]))
    xs, ys = closed(marker["sum"])
    ax.fill(xs, ys, facecolor="red", alpha=0.15, linewidth=0)
    ax.plot(xs, ys, color="red", linewidth=1.5,
            label="Minkowski sum (%.3g mm^2)" % (1e6 * marker["sum_area"]))
    w = marker["direction"]
    norm = math.hypot(w[0], w[1])
    if norm > 0 and marker["reach"] > 0:
        reach = 1e3 * marker["reach"]
        ax.annotate("", xy=(reach * w[0] / norm, reach * w[1] / norm), xytext=(0.0, 0.0),
                    arrowprops={"arrowstyle": "->", "color": "black", "linewidth": 1.5})
        # The supporting line of the sum normal to w_i touches it at the arrow's reach.
        ux, uy = w[0] / norm, w[1] / norm
        along = [1e3 * (-uy * v[0] + ux * v[1]) for v in marker["sum"]]
        lo, hi = min(along + [0.0]), max(along + [0.0])
        lo, hi = lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo)
        ax.plot([reach * ux - lo * uy, reach * ux - hi * uy],
                [reach * uy + lo * ux, reach * uy + hi * ux], color="black",
                linestyle="--", linewidth=1.0)
        ax.plot([], [], color="black",
                label="loss-decrease direction, reach %.3g mm (dashed: support line)" % reach)
    ax.plot([0.0], [0.0], "k+", markersize=8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("marker displacement x (mm)")
    ax.set_ylabel("y (mm)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="x-small")


def draw_sets(plt, out_dir, entries):
    rows = [(entry, c) for entry in entries if entry["dimension"] == 2
            for c in entry["combinations"]]
    for entry in entries:
        if entry["dimension"] != 2:
            print("manipulability sets of %s not drawn: dimension %d (only 2D is drawn)"
                  % (entry["path"], entry["dimension"]))
    if not rows:
        return
    columns = max(len(c["markers"]) for _, c in rows)
    fig, axes = plt.subplots(len(rows), columns, figsize=(5.0 * columns, 4.6 * len(rows)),
                             squeeze=False)
    colors = [plt.get_cmap("tab10")(k) for k in (0, 2, 4, 6, 8, 9)]
    for r, (entry, combination) in enumerate(rows):
        for i in range(columns):
            ax = axes[r][i]
            if i >= len(combination["markers"]):
                ax.set_axis_off()
                continue
            draw_marker_sets(ax, combination, combination["markers"][i], colors)
            rank = " rank %d," % combination["rank"] if combination.get("rank") else ""
            affordance = combination.get("affordance")
            ax.set_title("%s %s: contacts %s,%s marker %d\naffordance %s" % (
                entry["label"], combination["label"],
                " ".join(str(n) for n in combination["contacts"]), rank, i,
                "%.3g" % affordance if affordance is not None else "-"), fontsize="small")
    fig.tight_layout()
    path = os.path.join(out_dir, "manipulability_sets.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(path)


def number(text):
    """A cell of log.csv: a float, or NaN when empty (e.g. max_strain unknown)."""
    return float(text) if text not in ("", None) else math.nan


def read_log(run):
    path = run["log"]
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail("cannot read %s: %s" % (path, e.strerror))
    if not rows:
        fail("%s:1:1: error: expected the header line of a softafford log.csv, got an empty file"
             % path)
    header = rows[0]
    for required in ("t", "loss"):
        if required not in header:
            fail("%s:1:1: error: expected a column '%s' in the header of log.csv" % (path, required))
    # Only the columns drawn are read as numbers: others (e.g. a controller's own figures)
    # may hold anything.
    used = [i for i, name in enumerate(header)
            if name in ("t", "loss", "max_strain", "tracking_error") or ACTION_COLUMN.match(name)]
    columns = {header[i]: [] for i in used}
    for line_number, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            fail("%s:%d:1: error: expected %d fields, got %d" % (path, line_number, len(header),
                                                                 len(row)))
        for i in used:
            name, cell = header[i], row[i]
            try:
                columns[name].append(number(cell))
            except ValueError:
                fail("%s:%d:1: error: column %s: expected a number, got %r"
                     % (path, line_number, name, cell))
    contacts = {}
    for name in header:
        match = ACTION_COLUMN.match(name)
        if match:
            contacts.setdefault(int(match.group(1)), []).append(name)
    action_norms = {}
    for contact, names in sorted(contacts.items()):
        action_norms[contact] = [1e3 * math.sqrt(sum(columns[n][k] ** 2 for n in names))
                                 for k in range(len(rows) - 1)]
    run.update(t=columns["t"], loss=columns["loss"], max_strain=columns.get("max_strain"),
               tracking_error=columns.get("tracking_error"), action_norms=action_norms)
    return run


def draw_loss(ax, runs, colors):
    for run, color in zip(runs, colors):
        positive = [(t, l) for t, l in zip(run["t"], run["loss"]) if l > 0]
        if positive:
            ax.semilogy(*zip(*positive), color=color, label=run["label"])
    ax.set_ylabel("loss")
    ax.set_title("loss")


def draw_strain(ax, runs, colors):
    drawn_limits = set()
    for run, color in zip(runs, colors):
        if run["max_strain"] is not None:
            ax.plot(run["t"], run["max_strain"], color=color, label=run["label"])
        for bound in ("strain_max", "strain_min"):
            value = run[bound]
            if value is not None and value > 0 and value not in drawn_limits:
                drawn_limits.add(value)
                ax.axhline(value, color="black", linestyle="--", linewidth=1.0,
                           label="limit %s %g" % (run["measure"], value))
    measures = sorted({run["measure"] for run in runs})
    ax.set_ylabel("max element strain (%s)" % ", ".join(measures))
    ax.set_title("max strain")


def draw_tracking(ax, runs, colors):
    for run, color in zip(runs, colors):
        if run["tracking_error"] is not None:
            ax.plot(run["t"], run["tracking_error"], color=color, label=run["label"])
    ax.set_ylabel("tracking error |kappa(k+1) - kappa_pred(k)|")
    ax.set_title("feature tracking error")


def draw_actions(ax, runs, colors):
    styles = ["-", "--", ":", "-."]
    for run, color in zip(runs, colors):
        for contact, norms in run["action_norms"].items():
            ax.plot(run["t"], norms, color=color, linestyle=styles[contact % len(styles)],
                    label="%s contact %d" % (run["label"], contact))
    ax.set_ylabel("|a_c| (mm per step)")
    ax.set_title("action norm per contact")


def main():
    out_dir, runs, sweeps, sets = parse_arguments(sys.argv[1:])
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail("matplotlib is not available to %s (%s): install Debian's python3-matplotlib "
             "(scripts/install-deps)" % (sys.executable, e))
    if sweeps or sets:
        os.makedirs(out_dir, exist_ok=True)
        if sweeps:
            draw_sweeps(plt, out_dir, [read_sweep(sweep) for sweep in sweeps])
        if sets:
            draw_sets(plt, out_dir, [read_sets(entry) for entry in sets])
        return 0
    runs = [read_log(run) for run in runs]
    colors = [plt.get_cmap("tab10")(i % 10) for i in range(len(runs))]
    has_tracking = any(run["tracking_error"] is not None for run in runs)
    panels = [("loss", draw_loss), ("max_strain", draw_strain)]
    if has_tracking:
        panels.append(("tracking_error", draw_tracking))
    panels.append(("actions", draw_actions))
    os.makedirs(out_dir, exist_ok=True)
    for name, draw in panels:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        draw(ax, runs, colors)
        ax.set_xlabel("t (s)")
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize="small")
        fig.tight_layout()
        path = os.path.join(out_dir, name + ".png")
        fig.savefig(path, dpi=100)
        plt.close(fig)
        print(path)
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    for ax, (name, draw) in zip(axes.flat, panels):
        draw(ax, runs, colors)
        ax.set_xlabel("t (s)")
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize="x-small")
    for ax in list(axes.flat)[len(panels):]:
        ax.set_axis_off()
    fig.tight_layout()
    path = os.path.join(out_dir, "overview.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(path)
    if not has_tracking:
        print("tracking_error.png not drawn: no log.csv has a tracking_error column")
    return 0


if __name__ == "__main__":
    sys.exit(main())
