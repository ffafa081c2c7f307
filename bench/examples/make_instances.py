#!/usr/bin/env python3
"""The cdd example files as yardstick instances: each .ine / .ext of the given folders,
homogenized (homogenize.py) into OUT (integer and rational files: homogenize.py scales
each row with fractions to integers, since the peers' drivers read integers), with the
manifest.tsv the shared yardstick's runner reads (expected counts '-': none is known in
closed form; the runner's consensus column compares the tools).

usage: make_instances.py [--prefix P] OUT DIR...   (e.g. a cddlib snapshot's examples-ine,
       examples-ext; the instances are named P + the file name, P = cdd_ by default)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import homogenize  # noqa: E402


def rows_and_cols(path):
    lines = open(path).read().splitlines()
    for i, s in enumerate(lines):
        if s.strip() == 'begin':
            m, n = lines[i + 1].split()[:2]
            return int(m), int(n)
    raise ValueError(path + ': no begin line')


def number_type(path):
    lines = open(path).read().splitlines()
    for i, s in enumerate(lines):
        if s.strip() == 'begin':
            t = lines[i + 1].split()
            return t[2] if len(t) > 2 else '?'
    return '?'


def main(out, dirs, prefix='cdd_'):
    os.makedirs(out, exist_ok=True)
    rows = []
    for d in dirs:
        for name in sorted(os.listdir(d)):
            if not name.endswith(('.ine', '.ext')):
                continue
            src = os.path.join(d, name)
            base = prefix + name.replace('.', '_')
            if any(r[0] == base for r in rows):  # the same name in another folder
                base += '_' + os.path.basename(os.path.normpath(d)).replace('-', '_')
            dst = os.path.join(out, base + name[-4:])
            if number_type(src) not in ('integer', 'rational'):  # 'real': not exact
                print('skipped', src, '(number type %s)' % number_type(src), file=sys.stderr)
                continue
            try:
                homogenize.main(src, dst)
                m, n = rows_and_cols(dst)
            except (ValueError, IndexError) as e:
                print('skipped', src, e, file=sys.stderr)
                continue
            direction = 'HtoV' if name.endswith('.ine') else 'VtoH'
            # each file its own family: the runner skips the larger instances of a family
            # after a timeout, which must not skip unrelated files
            rows.append((base, os.path.basename(dst), base, direction, n - 1, m, '-', '-'))
    with open(os.path.join(out, 'manifest.tsv'), 'w') as f:
        f.write('name\tfile\tfamily\tdir\tD\tm_in\texpected_out\texpected_lin\n')
        for r in sorted(rows, key=lambda r: (r[4], r[5])):
            f.write('\t'.join(map(str, r)) + '\n')
    print('wrote %d instances to %s' % (len(rows), out))


if __name__ == '__main__':
    args = sys.argv[1:]
    prefix = 'cdd_'
    if args[:1] == ['--prefix'] and len(args) > 1:
        prefix, args = args[1], args[2:]
    if len(args) < 2:
        sys.exit(__doc__)
    main(args[0], args[1:], prefix)
