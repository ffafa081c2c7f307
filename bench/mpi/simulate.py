#!/usr/bin/env python3
"""Replays a recorded reverse-search tree (bench_mpi_tree's output) with P ranks and the
rules of apps/polycone/mpi_convert.cpp, and prints the simulated speedup.

Up to LEAD_WORKS ranks, work stealing (simulate_steal): every rank walks, rank 0 from the
root; a rank that runs out of work takes, after a delay (the victim's next poll, two
messages, the thief's sleep), the unexplored children of the shallowest node on a busy
rank's path that has any (rank 0's first, else another's), and pays a job's start; the
victim skips them. Past LEAD_WORKS ranks, the budget rule:

The model (an event simulation, times in seconds):
- node costs: each recorded node's time scaled so that they add up to one run's time
  (serial_seconds); a job pays in addition, at its start, the recorded time's excess per
  node ((recorded - serial) / nodes: the pivots from the root to the job's start, which a
  depth-first walk does not pay per node), and, on a rank other than 0, LATENCY for its
  messages;
- a job is the subtree under one basis, walked depth first in the recorded children order
  until it has visited its budget of nodes; the children not entered on its path are its
  frontier, which goes back to the list L when the job ends;
- rank 0 keeps L, hands each other rank up to 2 jobs (FIFO, from the front), with budget
  BASES * SCALE while L holds more than LONG * P jobs, else BASES; it explores no jobs
  itself.
Usage: simulate.py TREE.tsv [P ...] (default 1 2 4 8 ... 256).
"""
import heapq
import sys

BASES, SCALE, LONG, HELD = 50, 10, 3, 2  # mpi_convert.cpp's kBases, kScale, kLong, kPerRank
LEAD_WORKS = 4  # up to this many ranks, work stealing (rank 0 walks too); beyond, budgets
LATENCY = 20e-6  # a job's two messages between ranks on one network
SPLIT_POLL = 4  # SubtreeSplit::kSplitPoll: a walk's steps between polls for requests
IDLE_SLEEP = 200e-6  # an idle rank's sleep between probes (wait_message)


def read_tree(path):
    parent, cost = [], []
    header = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                words = line[1:].split()
                header = dict(zip(words[0::2], words[1::2]))
                continue
            i, p, s, _pivots, _rays = line.split()
            parent.append(int(p))
            cost.append(float(s))
    children = [[] for _ in parent]
    for i, p in enumerate(parent):
        if p >= 0:
            children[p].append(i)
    serial = float(header["serial_seconds"])
    recorded = float(header["recorded_seconds"])
    scale = serial / recorded if recorded > 0 else 1.0
    start_cost = max(0.0, (recorded - serial) / len(parent))
    return children, [c * scale for c in cost], serial, start_cost


def walk(start, budget, children, cost):
    """A job: (its nodes' cost, its frontier), depth first from start."""
    visited, total, frontier = 0, 0.0, []
    stack = [(start, 0)]
    visited, total = 1, cost[start]
    while stack:
        node, k = stack[-1]
        if k == len(children[node]):
            stack.pop()
            continue
        stack[-1] = (node, k + 1)
        child = children[node][k]
        if visited >= budget:
            frontier.append(child)
            continue
        visited += 1
        total += cost[child]
        stack.append((child, 0))
    return total, frontier


def simulate_steal(ranks, children, cost, start_cost):
    """Work stealing: (seconds, jobs). A rank's walk is a stack of [node, next, end]: the
    node's children[next:end] are still to walk; a stolen job is one such level."""
    mean = sum(cost) / len(cost)
    delay = SPLIT_POLL * mean + 2 * LATENCY + IDLE_SLEEP
    stacks = [[] for _ in range(ranks)]
    clock = [0.0] * ranks
    stacks[0] = [[0, 0, len(children[0])]]
    clock[0] = cost[0]
    jobs = 1
    events = [(clock[0], 0)]
    idle = list(range(1, ranks))
    idle_since = {r: 0.0 for r in idle}
    walking = [r == 0 for r in range(ranks)]

    def steal(thief, t):
        nonlocal jobs
        order = [0] + [r for r in range(1, ranks) if r != thief]
        for v in order:
            if v == thief or not walking[v]:
                continue
            for level in stacks[v]:
                if level[1] < level[2]:
                    stacks[thief] = [[level[0], level[1], level[2]]]
                    level[2] = level[1]
                    clock[thief] = max(t, idle_since[thief]) + delay + start_cost
                    walking[thief] = False  # its job is on the way: nothing to give yet
                    jobs += 1
                    heapq.heappush(events, (clock[thief], thief))
                    return True
        return False

    while events:
        t, r = heapq.heappop(events)
        stack = stacks[r]
        walking[r] = True
        while stack and stack[-1][1] == stack[-1][2]:
            stack.pop()
        if not stack:
            idle_since[r] = t
            idle.append(r)
        else:
            top = stack[-1]
            child = children[top[0]][top[1]]
            top[1] += 1
            stack.append([child, 0, len(children[child])])
            clock[r] = t + cost[child]
            heapq.heappush(events, (clock[r], r))
        for thief in list(idle):
            if steal(thief, t):
                idle.remove(thief)
    return max(clock), jobs


def simulate(ranks, children, cost, start_cost):
    if ranks <= LEAD_WORKS:
        return simulate_steal(ranks, children, cost, start_cost)
    L = [0]  # the jobs' roots; L[0] is the front
    held = [[] for _ in range(ranks)]  # jobs waiting at each rank (not rank 0's)
    busy_until = [0.0] * ranks
    running = [None] * ranks  # (frontier) of the job in progress
    events = []  # (time, rank): a job ends
    now = 0.0
    jobs = 0

    def budget_now():
        return BASES * SCALE if len(L) > LONG * ranks else BASES

    def start_job(r, root, budget, t):
        nonlocal jobs
        jobs += 1
        work, frontier = walk(root, budget, children, cost)
        extra = start_cost + (LATENCY if r != 0 else 0.0)
        busy_until[r] = t + extra + work
        running[r] = frontier
        heapq.heappush(events, (busy_until[r], r))

    def hand_out(t):
        for r in range(1, ranks):
            while len(held[r]) < HELD and L:
                held[r].append((L.pop(0), budget_now()))
            if running[r] is None and held[r]:
                root, b = held[r].pop(0)
                start_job(r, root, b, t)

    hand_out(0.0)
    finished_back = []  # frontiers at rank 0's door (picked up at its next service)
    while events:
        now, r = heapq.heappop(events)
        frontier = running[r]
        running[r] = None
        if r == 0:
            L.extend(frontier)
            for f in finished_back:
                L.extend(f)
            finished_back = []
            hand_out(now)
        else:
            if running[0] is None:  # rank 0 idle: serves at once
                L.extend(frontier)
                hand_out(now)
            else:
                finished_back.append(frontier)
                if held[r]:  # its waiting job starts at once
                    root, b = held[r].pop(0)
                    start_job(r, root, b, now)
        if not events and (L or finished_back):
            for f in finished_back:
                L.extend(f)
            finished_back = []
            hand_out(now)
    return now, jobs


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    children, cost, serial, start_cost = read_tree(sys.argv[1])
    counts = [int(p) for p in sys.argv[2:]] or [1, 2, 4, 8, 16, 32, 64, 128, 256]
    print(f"# {sys.argv[1]}: {len(cost)} nodes, one run {serial:.3f} s, "
          f"a job's start {start_cost * 1e6:.1f} us")
    print("ranks\tseconds\tspeedup\tefficiency\tjobs")
    for p in counts:
        t, jobs = simulate(p, children, cost, start_cost)
        print(f"{p}\t{t:.4f}\t{serial / t:.2f}\t{serial / t / p:.2f}\t{jobs}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
