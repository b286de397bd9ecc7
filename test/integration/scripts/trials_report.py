"""The trials' scoring and report (test-only: the episodes were scored from ground truth): per
episode a CSV row (success, failure reason and leaf, phase times, total, falls), per task the success
rate and the median and worst of every phase and of the total beside the paper's figures, a
Markdown report with two plots (matplotlib: phase times per task beside the paper's, one episode's
leaf timeline as a Gantt chart), and BENCH lines. Pure: it reads result dicts (door_sweep --json,
whose runs carry sweep_monitor's leaf timeline), so it is tested without a simulator.
"""
import csv
import os
import statistics

import yaml
from behavior_core.leaf_timeline import phase_times

# The paper's figures (its results tables and task sections), s: the bar the trials are held to.
PAPER = {
    "door pull": {"robot": "Alex, right pull door", "phases": {"approach": 12.0, "unlatch": 4.0, "open": 15.0,
                                                              "traverse": 14.0}, "total": 45.0},
    "door push": {"robot": "Alex, push door", "phases": {}, "total": 34.0},
}


def load_phase_table(path):
    with open(path) as f:
        return yaml.safe_load(f)


def kind_of(task):
    """The task's phase list in config/tasks/phases.yaml."""
    return "door" if task.startswith("door_") or task.startswith("break_room") else "carry"


def episode_row(task, result, phase_table):
    kind = kind_of(task)
    timeline = result.get("timeline") or []
    # From when the behavior was started: sweep_monitor turns automatic execution on (started_s); a
    # run without it started with the executor at sim time 0.
    origin = result.get("started_s", 0.0)
    phases = phase_times(timeline, phase_table.get(kind, []), origin=origin)
    ends = [run[3] for run in timeline if run[3] is not None]
    total = (max(ends) - origin) if timeline and ends else None
    row = {"task": task, "seed": result.get("seed"), "success": bool(result.get("success")),
           "outcome": result.get("outcome", ""), "failed_leaf": result.get("failed_leaf") or "",
           "failed_reason": (result.get("failed_reason") or "").replace("\n", " "),
           "fall": "yes" if result.get("fall") else "no", "start_distance_m": result.get("start_distance_m"),
           "total_s": total,
           "max_open_deg": result.get("max_open_deg"), "carried_m": result.get("carried_m"),
           "wall_s": result.get("wall_s")}
    for phase, seconds in phases:
        row["phase_" + phase] = seconds
    return row


def summarize(rows):
    """Per task: episodes, successes, success rate, and for the total and every phase (successful
    episodes only) the median and worst."""
    tasks = {}
    for row in rows:
        tasks.setdefault(row["task"], []).append(row)
    summary = {}
    for task, episodes in tasks.items():
        good = [r for r in episodes if r["success"]]
        entry = {"episodes": len(episodes), "successes": len(good), "rate": len(good) / len(episodes),
                 "falls": sum(1 for r in episodes if r["fall"] == "yes"),
                 "start_m": [r["start_distance_m"] for r in episodes if r.get("start_distance_m") is not None],
                 "failures": [(r["seed"], r["failed_leaf"] or r["outcome"], r["failed_reason"])
                              for r in episodes if not r["success"]], "times": {}}
        phases = [k for k in episodes[0] if k.startswith("phase_")]  # every row has the task kind's phases
        keys = ["total_s"] + phases
        for key in keys:
            values = [r[key] for r in good if r.get(key) is not None]
            if values:
                entry["times"][key] = (statistics.median(values), max(values))
        summary[task] = entry
    return summary


def bench_lines(summary):
    lines = []
    for task, entry in summary.items():
        lines.append("BENCH trial_success_rate task=%s episodes=%d value=%.2f" % (task, entry["episodes"], entry["rate"]))
        for key, (median, worst) in entry["times"].items():
            name = "trial_time_s" if key == "total_s" else "trial_phase_s"
            phase = "" if key == "total_s" else " phase=" + key[len("phase_"):]
            lines.append("BENCH %s task=%s%s stat=median value=%.1f" % (name, task, phase, median))
            lines.append("BENCH %s task=%s%s stat=worst value=%.1f" % (name, task, phase, worst))
    return lines


def write_csv(rows, path):
    keys = []
    for row in rows:
        keys += [k for k in row if k not in keys]
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("%.2f" % v if isinstance(v, float) else v) for k, v in row.items()})


def plot_phases(summary, path):
    """Stacked bars: each task's median phase times (successful episodes) beside the paper's."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    bars = []  # (label, [(phase, seconds)])
    for task, entry in summary.items():
        phases = [(k[len("phase_"):], v[0]) for k, v in entry["times"].items() if k.startswith("phase_")]
        if phases:
            bars.append(("%s\n(median of %d)" % (task, entry["successes"]), phases))
    for key, paper in PAPER.items():
        if paper["phases"]:
            bars.append(("paper: %s" % paper["robot"], list(paper["phases"].items())))
    colors = {"approach": "#4c72b0", "unlatch": "#dd8452", "open": "#55a868", "traverse": "#c44e52",
              "pick": "#8172b3", "carry": "#937860"}
    fig, ax = plt.subplots(figsize=(8, 1.2 + 0.7 * len(bars)))
    shown = set()
    for i, (label, phases) in enumerate(bars):
        left = 0.0
        for phase, seconds in phases:
            ax.barh(i, seconds, left=left, color=colors.get(phase, "#999999"),
                    label=None if phase in shown else phase)
            if seconds >= 2.0:
                ax.text(left + seconds / 2, i, "%.0f" % seconds, ha="center", va="center", color="white", fontsize=8)
            shown.add(phase)
            left += seconds
    ax.set_yticks(range(len(bars)))
    ax.set_yticklabels([b[0] for b in bars], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("s of sim time")
    ax.set_title("Phase times: the trials' medians beside the paper's")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22 * 4 / (1.2 + 0.7 * len(bars))), ncol=6, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_gantt(task, result, path):
    """One episode's leaf timeline: a bar per leaf run, red where it failed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    timeline = result.get("timeline") or []
    begin = timeline[0][2] if timeline else 0.0
    names = []
    for run in timeline:
        if run[0] not in names:
            names.append(run[0])
    fig, ax = plt.subplots(figsize=(9, 1.0 + 0.28 * len(names)))
    for name, _type, start, end, outcome in timeline:
        end = end if end is not None else start
        ax.barh(names.index(name), max(end - start, 0.15), left=start - begin,
                color="#c44e52" if outcome == "failed" else "#4c72b0")
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels(names, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("s of sim time from the first leaf")
    ax.set_title("%s, seed %s: leaf timeline" % (task, result.get("seed")))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fmt(value):
    return "-" if value is None else "%.1f" % value


def markdown(summary, rows, pictures, command):
    lines = ["# Trials", "",
             "Seeded episodes of the paper's tasks on the simulated robot, headless, scored from the",
             "simulator's ground truth (which the behaviors never read). Written by `%s`." % command, ""]
    lines += ["| task | episodes | succeeded | rate | falls | total median / worst (s) | phases median / worst (s) | "
              "start distance (m) |", "|---|---|---|---|---|---|---|---|"]
    for task, entry in summary.items():
        total = entry["times"].get("total_s")
        phases = "; ".join("%s %s / %s" % (k[len("phase_"):], fmt(v[0]), fmt(v[1]))
                           for k, v in entry["times"].items() if k.startswith("phase_"))
        start = entry["start_m"]
        lines.append("| %s | %d | %d | %.2f | %d | %s | %s | %s |" % (
            task, entry["episodes"], entry["successes"], entry["rate"], entry["falls"],
            "%s / %s" % (fmt(total[0]), fmt(total[1])) if total else "-", phases or "-",
            "%.2f - %.2f" % (min(start), max(start)) if start else "-"))
    lines += ["", "The paper's figures: " + "; ".join(
        "%s %.0f s (%s)" % (p["robot"], p["total"], ", ".join("%s %.0f" % kv for kv in p["phases"].items()) or
                            "no phases") for p in PAPER.values()) + ".", ""]
    failures = [(task, f) for task, entry in summary.items() for f in entry["failures"]]
    if failures:
        lines += ["## Failed episodes", "", "| task | seed | leaf or outcome | reason |", "|---|---|---|---|"]
        lines += ["| %s | %s | %s | %s |" % (task, seed, leaf, (reason or "").replace("|", "/"))
                  for task, (seed, leaf, reason) in failures]
        lines.append("")
    for title, picture in pictures:
        lines += ["## %s" % title, "", "![%s](%s)" % (title, os.path.basename(picture)), ""]
    lines += ["## Episodes", "", "| task | seed | start distance (m) | ok | total (s) | phases (s) | failed leaf |",
              "|---|---|---|---|---|---|---|"]
    for row in rows:
        phases = ", ".join("%s %s" % (k[len("phase_"):], fmt(v)) for k, v in row.items() if k.startswith("phase_"))
        distance = row.get("start_distance_m")
        lines.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            row["task"], row["seed"], "-" if distance is None else "%.2f" % distance, "yes" if row["success"] else "no",
            fmt(row["total_s"]), phases, row["failed_leaf"] or "-"))
    return "\n".join(lines) + "\n"


def write_report(results_by_task, phase_table, out_dir, command, name="trials"):
    """Writes <name>.csv, <name>.md, <name>_phases.png and <name>_gantt.png under out_dir; returns
    (summary, the BENCH lines)."""
    rows = [episode_row(task, result, phase_table) for task, results in results_by_task.items() for result in results]
    summary = summarize(rows)
    os.makedirs(out_dir, exist_ok=True)
    write_csv(rows, os.path.join(out_dir, name + ".csv"))
    pictures = []
    phases_png = os.path.join(out_dir, name + "_phases.png")
    plot_phases(summary, phases_png)
    pictures.append(("Phase times beside the paper's", phases_png))
    # The Gantt chart shows a door episode where there is one: the paper's main task.
    candidates = [(task, r) for task, results in results_by_task.items() for r in results
                  if r.get("success") and r.get("timeline")]
    example = min(candidates, key=lambda c: (not c[0].startswith("door_"), c[0] != "door_right_pull"), default=None)
    if example:
        gantt_png = os.path.join(out_dir, name + "_gantt.png")
        plot_gantt(example[0], example[1], gantt_png)
        pictures.append(("One episode's leaf timeline (%s, seed %s)" % (example[0], example[1].get("seed")), gantt_png))
    with open(os.path.join(out_dir, name + ".md"), "w") as f:
        f.write(markdown(summary, rows, pictures, command))
    return summary, bench_lines(summary)
