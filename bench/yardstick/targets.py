#!/usr/bin/env python3
"""The performance targets, checked on one or more runs of the shared yardstick.

    bench/yardstick/targets.py RESULTS.tsv [RESULTS2.tsv ...] > targets.md

RESULTS.tsv is the runner's output (`POLYCONE=... ./run.sh` in a copy of ../shared/bench
writes results.tsv). With several runs, each tool's time on an instance is its fastest
median over the runs (the machine is shared: the runs differ by 0.6-1.6x per tool), and the
runs are also reported one by one. Per instance, both directions:

  best exact peer / polycone >= 1   (fastest of lrs (hybrid), ppl, normaliz, cdd_gmp with
                                     the consensus count)
  cdd_f / polycone >= 1             (where cdd_f's count is right)
  geometric mean of best exact peer / polycone >= 1.5 (the performance issue: >= 3)
  no instance where an exact peer takes < 1 s and polycone > 2 s (or does not finish)
  robotics sizes (D = 3 or 6, m_in <= 16): lrs / polycone >= 2

Counts: polycone's must equal the exact tools' consensus (and the closed form). Records;
exits 0 whatever the numbers, 2 on unreadable input.
"""
import collections
import math
import sys

EXACT_PEERS = ['lrs', 'ppl', 'normaliz', 'cdd_gmp']
COUNTERS = ['cdd_gmp', 'ppl', 'normaliz', 'lrs', 'lrs_gmp']


def fmt(us):
    if us is None:
        return '-'
    if us < 1000:
        return '%.3gus' % us
    if us < 1e6:
        return '%.3gms' % (us / 1e3)
    return '%.3gs' % (us / 1e6)


def read(path):
    with open(path) as f:
        hdr = f.readline().rstrip('\n').split('\t')
        return [dict(zip(hdr, line.rstrip('\n').split('\t'))) for line in f if line.strip()]


def instances(runs):
    """(file) -> info, and per tool the fastest ok time with its count and note."""
    info = collections.OrderedDict()
    best = collections.defaultdict(dict)
    for rows in runs:
        for r in rows:
            if r['family'] == '_startup':
                continue
            key = r['file']
            info.setdefault(key, r)
            if r['status'] != 'ok':
                best[key].setdefault(r['tool'], None)
                continue
            t = float(r['time_us'])
            cur = best[key].get(r['tool'])
            if cur is None or t < cur[0]:
                best[key][r['tool']] = (t, (int(r['n_out']), int(r['n_lin'])), r.get('note', ''))
    return info, best


def consensus(per, expected):
    counts = collections.Counter(v[1] for t, v in per.items() if t in COUNTERS and v)
    if not counts:
        return None
    c = counts.most_common(1)[0][0]
    return c


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        runs = [read(p) for p in sys.argv[1:]]
    except OSError as e:
        print('targets.py: %s' % e, file=sys.stderr)
        return 2
    info, best = instances(runs)
    out = []
    logs = []
    misses, fmisses, rob, wrong, unfinished = [], [], [], [], []
    slow, methods = [], []
    rows = []
    for key, r in info.items():
        per = best[key]
        cons = consensus(per, r['expected'])
        pc = per.get('polycone')
        quick = [(t, per[t][0]) for t in EXACT_PEERS if per.get(t) and per[t][0] < 1e6]
        if quick and (not pc or pc[0] > 2e6):
            q = min(quick, key=lambda x: x[1])
            slow.append('%s %s: %s %s, polycone %s' % (r['instance'], r['dir'], q[0], fmt(q[1]),
                                                       fmt(pc[0]) if pc else 'did not finish'))
        if pc and 'method:' in pc[2] and 'method: dd,' not in pc[2]:
            methods.append('%s %s: %s' % (r['instance'], r['dir'], pc[2].split('method: ')[1].split(', peak')[0]))
        if not pc:
            done = [t for t in EXACT_PEERS if per.get(t)]
            unfinished.append('%s %s: polycone did not finish (%s)' % (
                r['instance'], r['dir'], 'finished by ' + ', '.join(done) if done
                else 'nor did any exact peer'))
            continue
        exp = r['expected']
        if (cons and pc[1] != cons) or (exp not in ('', '-') and pc[1][0] != int(exp)):
            wrong.append('%s %s: polycone %s, consensus %s, closed form %s' % (
                r['instance'], r['dir'], pc[1], cons, exp))
        peers = [(t, per[t][0]) for t in EXACT_PEERS if per.get(t) and (cons is None or per[t][1] == cons)]
        bp = min(peers, key=lambda x: x[1]) if peers else None
        ratio = bp[1] / pc[0] if bp else None
        if ratio:
            logs.append(math.log(ratio))
            if ratio < 1:
                misses.append((ratio, r, bp, pc[0]))
        f = per.get('cdd_f')
        fr = f[0] / pc[0] if f and (cons is None or f[1] == cons) else None
        if fr is not None and fr < 1:
            fmisses.append((fr, r, f[0], pc[0]))
        lrs = per.get('lrs')
        if r['D'] in ('3', '6') and int(r['m_in']) <= 16 and lrs:
            arith = lrs[2].split('arith=')[1].split()[0] if 'arith=' in lrs[2] else '?'
            rob.append((lrs[0] / pc[0], r, lrs[0], arith, pc[0]))
        rows.append((r, pc[0], bp, ratio, fr))
    n = len(logs)
    gm = math.exp(sum(logs) / n) if n else float('nan')
    out.append('| target | result |')
    out.append('|---|---|')
    out.append('| best exact peer / polycone >= 1 on every instance | %d of %d instances (misses: %d) |'
               % (n - len(misses), n, len(misses)))
    out.append('| cdd_f / polycone >= 1 on every instance | misses: %d |' % len(fmisses))
    out.append('| geometric mean of best exact peer / polycone >= 1.5 | **%.2f** over %d instances |' % (gm, n))
    rob_ok = sum(1 for x in rob if x[0] >= 2)
    out.append('| robotics sizes (D = 3, 6; m_in <= 16): lrs / polycone >= 2 | %d of %d (geometric mean %.2f) |'
               % (rob_ok, len(rob), math.exp(sum(math.log(x[0]) for x in rob) / len(rob)) if rob else 0))
    worst = min(misses, key=lambda x: x[0]) if misses else None
    out.append('| worst ratio | %s |' % ('%.2f (%s %s)' % (worst[0], worst[1]['instance'], worst[1]['dir'])
                                          if worst else 'none below 1'))
    out.append('| exact peer < 1 s, polycone > 2 s | %d instances |' % len(slow))
    out.append('| polycone counts = exact consensus | %s |' % ('all %d' % len(rows) if not wrong else
                                                               '%d wrong' % len(wrong)))
    out.append('| polycone did not finish | %s |' % (
        '%d (%s)' % (len(unfinished), '; '.join(unfinished)) if unfinished else 'none'))
    for d in ('HtoV', 'VtoH'):
        ls = [math.log(x[3]) for x in rows if x[0]['dir'] == d and x[3]]
        out.append('| geometric mean, %s only | %s (%d) |' % (
            d, '%.2f' % math.exp(sum(ls) / len(ls)) if ls else '-', len(ls)))
    out.append('')
    out.append('Misses, best exact peer faster (ratio = peer / polycone):\n')
    out.append('| instance | dir | D | m_in | polycone | best exact peer | ratio |')
    out.append('|---|---|---|---|---|---|---|')
    for ratio, r, bp, p in sorted(misses, key=lambda x: x[0]):
        out.append('| %s | %s | %s | %s | %s | %s %s | %.2f |' % (
            r['instance'], r['dir'], r['D'], r['m_in'], fmt(p), bp[0], fmt(bp[1]), ratio))
    out.append('')
    if fmisses:
        out.append('cdd_f (double precision, right count) faster than polycone:\n')
        for fr, r, f, p in sorted(fmisses, key=lambda x: x[0]):
            out.append('- %s %s: cdd_f %s, polycone %s (%.2f)' % (r['instance'], r['dir'], fmt(f), fmt(p), fr))
        out.append('')
    out.append('Robotics sizes below 2x lrs (lrs = hybrid lrs, [arithmetic it ended with]):\n')
    out.append('| instance | dir | m_in | polycone | lrs | lrs / polycone |')
    out.append('|---|---|---|---|---|---|')
    for q, r, l, arith, p in sorted(rob, key=lambda x: x[0]):
        if q < 2:
            out.append('| %s | %s | %s | %s | %s [%s] | %.2f |' % (r['instance'], r['dir'], r['m_in'], fmt(p),
                                                                  fmt(l), arith, q))
    if slow:
        out.append('\nAn exact peer under 1 s, polycone over 2 s:\n')
        out.extend('- ' + x for x in slow)
    if methods:
        out.append('\nInstances where exact LPs ran before (or instead of) the double description '
                   '(`--method auto`; every other instance: the double description alone):\n')
        out.extend('- ' + x for x in methods)
    if wrong:
        out.append('\nCount problems:\n')
        out.extend('- ' + w for w in wrong)
    print('\n'.join(out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
