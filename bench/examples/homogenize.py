#!/usr/bin/env python3
"""Homogenize a cdd file (a polyhedron or polytope) into the cone over it, as the shared
yardstick does: H rows [b, -A] (b - A x >= 0) become [0, b, -A] plus the row t >= 0
([0, 1, 0..0]); V rows [1, v] (vertices) become rays [0, 1, v] and rays [0, r] become
[0, 0, r]. Linearity lines keep their (shifted) indices. Rational entries are kept.

usage: homogenize.py IN OUT
"""
import sys


def main(src, dst):
    lines = open(src).read().splitlines()
    rep = 'H'
    linearity = []
    out_head = []
    i = 0
    while i < len(lines) and lines[i].strip() != 'begin':
        s = lines[i].strip()
        if s.startswith('V-representation'):
            rep = 'V'
        elif s.startswith('linearity'):
            linearity = [int(x) for x in s.split()[2:]]
        i += 1
    m, n, kind = lines[i + 1].split()[:3]
    m, n = int(m), int(n)
    # a row may span several lines (cddlib's kkd examples): read numbers up to 'end'
    tokens = []
    for s in lines[i + 2:]:
        if s.strip() == 'end':
            break
        tokens.extend(s.split())
    if len(tokens) < m * n:
        raise ValueError('%s: %d numbers for %d rows of %d' % (src, len(tokens), m, n))
    rows = [tokens[k * n:(k + 1) * n] for k in range(m)]
    out = []
    for r in rows:
        if rep == 'H':
            out.append(['0'] + r)
        else:
            out.append(['0'] + (['1'] + r[1:] if r[0] != '0' else ['0'] + r[1:]))
    if rep == 'H':
        out.append(['0', '1'] + ['0'] * (n - 1))
    with open(dst, 'w') as f:
        f.write('* %s homogenized (the cone over it)\n' % src.split('/')[-1])
        f.write('%s-representation\n' % rep)
        if linearity:
            f.write('linearity %d %s\n' % (len(linearity), ' '.join(map(str, linearity))))
        f.write('begin\n%d %d %s\n' % (len(out), n + 1, kind))
        for r in out:
            f.write(' '.join(r) + '\n')
        f.write('end\n')


if __name__ == '__main__':
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
