#!/usr/bin/env python3
"""Plots an arm's joints against the door's opening while one leaf runs (door_sweep --joint-log
--keep DIR writes DIR/seed_N/joints.csv), each joint with its URDF limits, to see which joint
runs out of range as the held lever turns the hand with the panel. Needs matplotlib.

  plot_arm_joints.py OUT.png CSV [CSV...] [--labels A,B] [--leaf "Pull door open"] [--urdf FILE]
"""
import argparse
import csv
import math
import os
import xml.etree.ElementTree as ElementTree

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.realpath(__file__))
URDF = os.path.normpath(os.path.join(HERE, "..", "..", "..", "config", "robots", "humanoid.urdf"))


def limits_of(path):
    limits = {}
    for joint in ElementTree.parse(path).getroot().iter("joint"):
        limit = joint.find("limit")
        if limit is not None:
            limits[joint.get("name")] = (float(limit.get("lower", 0)), float(limit.get("upper", 0)))
    return limits


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out")
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--labels", default="")
    parser.add_argument("--leaf", default="Pull door open")
    parser.add_argument("--urdf", default=URDF)
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    labels = args.labels.split(",") if args.labels else [os.path.basename(os.path.dirname(p)) for p in args.csv]
    runs = []
    for path in args.csv:
        with open(path) as f:
            rows = [r for r in csv.DictReader(f) if args.leaf in r["leaf"].split("|")]
        if not rows:
            raise SystemExit("plot_arm_joints: no rows of leaf '%s' in %s" % (args.leaf, path))
        runs.append(rows)
    joints = [name for name in runs[0][0] if name not in ("time", "leaf", "hinge_deg")]
    limits = limits_of(args.urdf)
    columns = 4
    fig, axes = plt.subplots((len(joints) + columns - 1) // columns, columns, figsize=(16, 7), squeeze=False)
    for ax, joint in zip(axes.flat, joints):
        for rows, label in zip(runs, labels):
            ax.plot([float(r["hinge_deg"]) for r in rows], [math.degrees(float(r[joint])) for r in rows], label=label)
        for bound in limits.get(joint, ()):
            ax.axhline(math.degrees(bound), color="k", linestyle="--", linewidth=1)
        ax.set_title(joint)
        ax.set_xlabel("door opening (deg)")
        ax.set_ylabel("deg")
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[len(joints):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=8)
    fig.suptitle(args.title or "arm joints during '%s' (dashed: URDF limits)" % args.leaf)
    fig.tight_layout()
    fig.savefig(args.out, dpi=80)


if __name__ == "__main__":
    main()
