"""What the benchmark reads about processes and the machine from /proc: CPU seconds and resident memory
of a process tree, what its threads ran or waited to run, and whether the machine is idle."""
import os
import time

CLK_TCK = os.sysconf("SC_CLK_TCK")
PAGE = os.sysconf("SC_PAGE_SIZE")


def proc_table():
    """pid -> (ppid, cpu seconds, resident bytes) for every process."""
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
    return stats


def idle_share(seconds):
    """Share of the machine's CPU time that was idle over the next `seconds` (/proc/stat)."""
    def sample():
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
        return sum(v), v[3] + v[4]  # idle and iowait
    t0, i0 = sample()
    time.sleep(seconds)
    t1, i1 = sample()
    return (i1 - i0) / max(1, t1 - t0)


def settle(limit=60.0):
    """Waits (up to `limit` s) until the machine has been at least 90 % idle for a second: the previous
    run's teardown (its processes writing their logs, the master exiting) must not be measured as part of
    the next run. Returns the idle share reached."""
    deadline = time.time() + limit
    while True:
        idle = idle_share(1.0)
        if idle >= 0.9 or time.time() > deadline:
            return idle


def demand(pids):
    """Seconds the threads of these processes ran or waited to run (/proc/<pid>/task/*/schedstat): on a
    machine busy with other work, the CPU they would have used."""
    total = 0.0
    for pid in pids:
        try:
            for tid in os.listdir(f"/proc/{pid}/task"):
                with open(f"/proc/{pid}/task/{tid}/schedstat") as f:
                    run, wait = f.read().split()[:2]
                total += (int(run) + int(wait)) * 1e-9
        except (OSError, ValueError):
            continue
    return total


def descendants(root, stats):
    """root and every process below it."""
    children = {}
    for pid, (ppid, _, _) in stats.items():
        children.setdefault(ppid, []).append(pid)
    out, todo = [], [root]
    while todo:
        pid = todo.pop()
        out.append(pid)
        todo.extend(children.get(pid, []))
    return out


def tree_usage(root, stats=None):
    """(cpu seconds, resident bytes) summed over a process and all its descendants (roslaunch puts each
    node in a session of its own, so the process group is not enough)."""
    stats = stats or proc_table()
    cpu, rss = 0.0, 0
    for pid in descendants(root, stats):
        if pid in stats:
            cpu += stats[pid][1]
            rss += stats[pid][2]
    return cpu, rss


def named(root, name, stats):
    """The processes below root whose command line contains name."""
    found = []
    for pid in descendants(root, stats):
        try:
            with open(f"/proc/{pid}/cmdline") as f:
                if name in f.read():
                    found.append(pid)
        except OSError:
            pass
    return found


def cpu_of(pids, stats):
    """CPU seconds these processes have used so far."""
    return sum(stats[pid][1] for pid in pids if pid in stats)
