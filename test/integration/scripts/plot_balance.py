#!/usr/bin/env python3
"""Plots what the controller's /wbc/balance recorded during a run (door_sweep --balance-log
--keep DIR writes DIR/seed_N/balance.csv): CoM, ZMP (from the CoM's acceleration), capture point,
the CoM reference and the support polygon's extent (both sole boxes) along x and y, the hands'
estimated external forces, the CoM offset of the external-force compensation, and the pelvis yaw
and tilt and the door's opening, with the executing leaves marked. Needs matplotlib (Debian: python3-matplotlib).

  plot_balance.py OUT.png CSV [CSV...] [--labels A,B] [--from T] [--to T] [--title TEXT]
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The sole box relative to the sole frame (config/robots/generate_humanoid_urdf.py: 0.24 x 0.11 m,
# 3 cm ahead of the ankle).
FOOT_X = (-0.09, 0.15)
FOOT_Y = (-0.055, 0.055)


def load(path, begin, end):
    rows = []
    with open(path) as f:
        for row in csv.DictReader(f):
            t = float(row["time"])
            if (begin is None or t >= begin) and (end is None or t <= end):
                rows.append(row)
    return rows


def column(rows, name):
    return [float(r[name]) for r in rows]


def support_extent(row):
    xs, ys = [], []
    for side in ("lsole", "rsole"):
        if float(row[side[0] + "contact"]) < 0.5:
            continue
        x0, y0, yaw = float(row[side + "_x"]), float(row[side + "_y"]), float(row[side + "_yaw"])
        c, s = math.cos(yaw), math.sin(yaw)
        for fx in FOOT_X:
            for fy in FOOT_Y:
                xs.append(x0 + c * fx - s * fy)
                ys.append(y0 + s * fx + c * fy)
    return (min(xs), max(xs), min(ys), max(ys)) if xs else (math.nan,) * 4


def leaf_changes(rows):
    changes, last = [], None
    for r in rows:
        if r["leaf"] != last:
            changes.append((float(r["time"]), r["leaf"]))
            last = r["leaf"]
    return changes


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--labels", default="")
    parser.add_argument("--from", dest="begin", type=float, default=None)
    parser.add_argument("--to", dest="end", type=float, default=None)
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    labels = args.labels.split(",") if args.labels else [p.split("/")[-2] if "/" in p else p for p in args.csv]
    runs = [(label, load(path, args.begin, args.end)) for label, path in zip(labels, args.csv)]
    figure, axes = plt.subplots(5, len(runs), figsize=(7 * len(runs), 13), sharex="col", squeeze=False)
    for col, (label, rows) in enumerate(runs):
        t = column(rows, "time")
        extents = [support_extent(r) for r in rows]
        for row, axis in enumerate("xy"):
            ax = axes[row][col]
            lo = [e[2 * row] for e in extents]
            hi = [e[2 * row + 1] for e in extents]
            ax.fill_between(t, lo, hi, color="0.88", label="support (sole boxes)")
            ax.plot(t, column(rows, "com_" + axis), label="CoM")
            ax.plot(t, column(rows, "zmp_" + axis), lw=0.6, alpha=0.7, label="ZMP (CoM accel.)")
            ax.plot(t, column(rows, "cp_" + axis), label="capture point")
            ax.plot(t, column(rows, "com_ref_" + axis), "--", label="CoM reference")
            ax.set_ylabel(axis + " (m, world)")
            ax.set_ylim(min(lo) - 0.15, max(hi) + 0.15)
        axes[0][col].set_title("%s %s" % (args.title, label))
        axes[0][col].legend(fontsize=7, loc="upper left")
        ax = axes[2][col]
        for side in ("rhand", "lhand"):
            for axis in "xyz":
                values = column(rows, "%s_f%s" % (side, axis))
                if max(abs(v) for v in values) > 3.0:
                    ax.plot(t, values, label="%s F%s" % (side[0], axis))
        ax.set_ylabel("hand force (N, world)")
        ax.legend(fontsize=7, loc="upper left")
        ax = axes[3][col]
        ax.plot(t, column(rows, "com_offset_x"), label="offset x")
        ax.plot(t, column(rows, "com_offset_y"), label="offset y")
        ax.set_ylabel("CoM compensation (m)")
        ax.legend(fontsize=7, loc="upper left")
        ax = axes[4][col]
        ax.plot(t, [math.degrees(v) for v in column(rows, "pelvis_yaw")], label="pelvis yaw")
        ax.plot(t, column(rows, "pelvis_tilt_deg"), label="pelvis tilt")
        if rows and "hinge_deg" in rows[0]:
            ax.plot(t, column(rows, "hinge_deg"), label="door opening")
        ax.set_ylabel("deg")
        ax.set_xlabel("sim time (s)")
        ax.legend(fontsize=7, loc="upper left")
        for time, leaf in leaf_changes(rows):
            for ax in axes[:, col]:
                ax.axvline(time, color="k", lw=0.4, alpha=0.5)
            axes[4][col].text(time, axes[4][col].get_ylim()[0], leaf.replace("|", "\n"), fontsize=6, rotation=90,
                              va="bottom")
    figure.tight_layout()
    figure.savefig(args.out, dpi=80)


if __name__ == "__main__":
    main()
