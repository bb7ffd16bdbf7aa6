#!/usr/bin/env python3
"""Scale benchmark: N simulated ROMEO-4R vehicles with the full default sensor suite in one nodelet
manager (fleet.launch, simulated time), driven by scripted commands. For each N it prints the achieved
real-time factor, the CPU use and the memory of every process the launch started, at the requested
real_time_factor 1 and flat out (0). --diagnostics off|idle|listened: diagnostic_period 0, the default (nobody
subscribes to /diagnostics), or the default with this script subscribed to /diagnostics (every component then
fills and publishes its statuses once a second). Not a test: it prints figures. Run it through
scripts/scale_benchmark."""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import rospy
from rosgraph_msgs.msg import Clock

CLK_TCK = os.sysconf("SC_CLK_TCK")
PAGE = os.sysconf("SC_PAGE_SIZE")


def fleet_yaml(n, path):
    """N vehicles on a grid over the campus's open ground, each driving a loop of arcs."""
    lines = ["vehicles:"]
    for i in range(n):
        x = -36.0 + (i % 10) * 8.0
        y = -16.0 + (i // 10) * 3.5
        turn = 0.08 if i % 2 else -0.08
        lines.append(
            f"  - {{id: {i + 1}, x: {x}, y: {y}, orientation: -90, commands: "
            f"[[0.5, 1.5, {turn}], [20.0, 2.0, {-turn}], [40.0, 1.5, {turn}], [600.0, 0.0, 0.0]]}}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def tree_usage(root):
    """(cpu seconds, resident bytes) summed over a process and all its descendants (roslaunch puts each
    node in a session of its own, so the process group is not enough)."""
    stats = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            # After "(comm)": state, ppid, ..., utime (14th field of stat), stime, ..., rss (24th).
            stats[int(pid)] = (int(fields[1]), (int(fields[11]) + int(fields[12])) / CLK_TCK, int(fields[21]) * PAGE)
        except (OSError, IndexError, ValueError):
            continue
    children = {}
    for pid, (ppid, _, _) in stats.items():
        children.setdefault(ppid, []).append(pid)
    cpu, rss, todo = 0.0, 0, [root]
    while todo:
        pid = todo.pop()
        if pid in stats:
            cpu += stats[pid][1]
            rss += stats[pid][2]
        todo.extend(children.get(pid, []))
    return cpu, rss


class DiagnosticsWatch:
    """Subscribes to /diagnostics (so every component reports) and counts the statuses."""

    def __init__(self):
        from diagnostic_msgs.msg import DiagnosticArray
        self.statuses = 0
        self.lock = threading.Lock()
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.cb, queue_size=1000)

    def cb(self, msg):
        with self.lock:
            self.statuses += len(msg.status)

    def count(self):
        with self.lock:
            return self.statuses


class ClockWatch:
    def __init__(self):
        self.t = 0.0
        self.lock = threading.Lock()
        rospy.Subscriber("/clock", Clock, self.cb, queue_size=10)

    def cb(self, msg):
        with self.lock:
            self.t = msg.clock.to_sec()

    def now(self):
        with self.lock:
            return self.t


def run(n, factor, duration, warmup, port, diagnostics="idle"):
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}")
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, f"fleet{n}.yaml")
        fleet_yaml(n, path)
        launch = subprocess.Popen(
            ["roslaunch", "-p", str(port), "romeo", "fleet.launch", f"fleet:={path}", "use_sim_time:=true",
             f"real_time_factor:={factor}", "world_markers:=false",
             f"diagnostic_period:={0.0 if diagnostics == 'off' else 1.0}"],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            os.environ["ROS_MASTER_URI"] = env["ROS_MASTER_URI"]
            deadline = time.time() + 60.0 + 1.0 * n
            watch = None
            while time.time() < deadline:
                try:
                    if watch is None:
                        rospy.init_node(f"scale_benchmark_{port}", anonymous=True, disable_signals=True)
                        watch = ClockWatch()
                        diag = DiagnosticsWatch() if diagnostics == "listened" else None
                    if watch.now() > 1.5:  # time has started (it starts at 1 s) and runs
                        break
                except Exception:
                    pass
                time.sleep(0.2)
            else:
                return None
            time.sleep(warmup)
            s0, w0 = watch.now(), time.time()
            c0, _ = tree_usage(launch.pid)
            d0 = diag.count() if diag else 0
            time.sleep(duration)
            s1, w1 = watch.now(), time.time()
            c1, rss = tree_usage(launch.pid)
            d1 = diag.count() if diag else 0
            return (s1 - s0) / (w1 - w0), 100.0 * (c1 - c0) / (w1 - w0), rss / 2**20, (d1 - d0) / (w1 - w0)
        finally:
            os.killpg(launch.pid, signal.SIGINT)
            try:
                launch.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(launch.pid, signal.SIGKILL)
            rospy.signal_shutdown("next run")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", default="1,10,50,100", help="fleet sizes, comma-separated")
    p.add_argument("--duration", type=float, default=15.0, help="wall seconds measured per run")
    p.add_argument("--warmup", type=float, default=5.0, help="wall seconds skipped after time starts")
    p.add_argument("--diagnostics", default="idle", choices=("off", "idle", "listened"),
                   help="off: diagnostic_period 0; idle: the default, nobody listens; listened: this script "
                        "subscribes to /diagnostics")
    args = p.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    print(f"romeo scale benchmark: {os.cpu_count()} CPUs; full sensor suite per vehicle (laser 361 beams "
          "10 Hz, 8 sonars 10 Hz, GPS 5 Hz, gyro 50 Hz, DCX + odometry 20 Hz, physics 100 Hz, "
          f"link frames); CPU in % of one core, all processes of the launch; diagnostics {args.diagnostics}")
    extra = f" {'statuses/s':>11}" if args.diagnostics == "listened" else ""
    print(f"{'vehicles':>8} {'requested':>10} {'achieved RTF':>13} {'CPU %':>7} {'memory MiB':>11}{extra}")
    port = 11611
    for n in sizes:
        for factor in (1.0, 0.0):
            # A fresh rospy per run: each run has its own master.
            port += 1
            r = subprocess.run([sys.executable, __file__, "--one", str(n), str(factor), str(args.duration),
                                str(args.warmup), str(port), args.diagnostics], capture_output=True, text=True)
            line = r.stdout.rstrip().splitlines()[-1] if r.stdout.strip() else "failed"
            print(f"{n:>8} {('flat out' if factor == 0 else f'{factor:g}x'):>10} {line}", flush=True)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--one":
        n, factor, duration, warmup, port, diagnostics = sys.argv[2:8]
        res = run(int(n), float(factor), float(duration), float(warmup), int(port), diagnostics)
        listened = f" {res[3]:>11.0f}" if res and diagnostics == "listened" else ""
        print("did not start" if res is None else f"{res[0]:>13.2f} {res[1]:>7.0f} {res[2]:>11.0f}{listened}")
    else:
        main()
