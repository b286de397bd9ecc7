#!/usr/bin/env python3
"""BENCH scene_cpu_share_percent: the behavior scene's perception thread's share of one core per
second of sim time (the head camera at 10 Hz of sim time), read from /proc: the executor's thread
named "scene" (ros_scene_provider), its utime + stime over --seconds of wall time, against the sim
time /clock advanced meanwhile. Runs against a live graph (scripts/bench/scene_cpu.sh starts one).

  scene_cpu_share.py [--seconds 20] [--process behavior_executor]
"""
import argparse
import os
import sys
import time

import rospy
from rosgraph_msgs.msg import Clock

TICKS = os.sysconf("SC_CLK_TCK")


def scene_threads(process):
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open("/proc/%s/cmdline" % pid, "rb") as f:
                if process.encode() not in f.read():
                    continue
            for tid in os.listdir("/proc/%s/task" % pid):
                with open("/proc/%s/task/%s/comm" % (pid, tid)) as f:
                    if f.read().strip() == "scene":
                        found.append((pid, tid))
        except OSError:
            continue
    return found


def cpu_seconds(pid, tid):
    with open("/proc/%s/task/%s/stat" % (pid, tid)) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICKS  # utime, stime (fields 14, 15)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--process", default="behavior_executor")
    parser.add_argument("--world", default="door_right_pull_at_lever", help="for the BENCH line only")
    args = parser.parse_args()
    rospy.init_node("scene_cpu_share", anonymous=True, disable_signals=True)
    deadline = time.monotonic() + 60.0
    threads = []
    while not threads and time.monotonic() < deadline:
        threads = scene_threads(args.process)
        time.sleep(0.5)
    if len(threads) != 1:
        sys.exit("scene_cpu_share: %d threads named 'scene' in '%s' processes" % (len(threads), args.process))
    pid, tid = threads[0]
    rospy.wait_for_message("/clock", Clock, 30.0)
    sim0, cpu0, wall0 = rospy.get_time(), cpu_seconds(pid, tid), time.monotonic()
    time.sleep(args.seconds)
    sim1, cpu1, wall1 = rospy.get_time(), cpu_seconds(pid, tid), time.monotonic()
    share = 100.0 * (cpu1 - cpu0) / (sim1 - sim0)
    print("scene thread: %.2f s of CPU over %.1f s of sim time (%.1f s wall)" % (cpu1 - cpu0, sim1 - sim0,
                                                                                wall1 - wall0))
    print("BENCH scene_cpu_share_percent world=%s camera_hz=10 value=%.1f" % (args.world, share))


if __name__ == "__main__":
    main()
