"""The CLI's progress line, on a real pseudo-terminal (Python's pty module).

    check_progress_line.py POLYCONE WORKDIR

A conversion that lasts over a second (the 17-dimensional cross-polytope's vertices: 131,072
facets) is run with stderr on a pseudo-terminal and stdout in a file: stderr shows the
progress line ("polycone: conversion D/E (P%), S s", rewritten with '\r') and ends with it
erased; stdout is byte-identical to a run without a terminal, whose stderr is empty. With
--quiet, or on a run shorter than a second, stderr stays empty on the terminal too. A run
that fails after a second erases the line before its message.
"""
import os
import pty
import re
import subprocess
import sys
import tempfile

cli, workdir = sys.argv[1], sys.argv[2]
os.makedirs(workdir, exist_ok=True)


def cross_polytope(d):
    path = os.path.join(workdir, "cross%d.ext" % d)
    rows = []
    for i in range(d):
        for s in (1, -1):
            r = [1] + [0] * d
            r[1 + i] = s
            rows.append(" ".join(map(str, r)))
    with open(path, "w") as f:
        f.write("V-representation\nbegin\n%d %d integer\n%s\nend\n" % (len(rows), d + 1, "\n".join(rows)))
    return path


def run(args, terminal):
    """(exit code, stdout bytes, stderr bytes) of the CLI; stderr on a pty when `terminal`."""
    with tempfile.TemporaryFile() as out:
        if terminal:
            master, slave = pty.openpty()
            p = subprocess.Popen([cli] + args, stdin=subprocess.DEVNULL, stdout=out, stderr=slave)
            os.close(slave)
            err = b""
            while True:
                try:
                    chunk = os.read(master, 65536)
                except OSError:  # EIO: the child has closed the terminal
                    break
                if not chunk:
                    break
                err += chunk
            p.wait()
            os.close(master)
            code = p.returncode
        else:
            p = subprocess.run([cli] + args, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.PIPE)
            err, code = p.stderr, p.returncode
        out.seek(0)
        return code, out.read(), err


failures = []


def check(what, ok, detail=""):
    if not ok:
        failures.append("%s: %s" % (what, detail))


big = cross_polytope(17)
small = cross_polytope(3)

code, plain_out, plain_err = run(["convert", big], False)
check("plain run", code == 0 and plain_err == b"", (code, plain_err[:200]))
check("plain run's answer", plain_out.count(b"\n") > 131072, len(plain_out))

code, tty_out, tty_err = run(["convert", big], True)
check("terminal run's exit code", code == 0, code)
check("stdout unchanged on a terminal", tty_out == plain_out, (len(tty_out), len(plain_out)))
lines = re.findall(rb"\rpolycone: conversion (\d+)/(\d+) \((\d+)%\), (\d+\.\d) s", tty_err)
check("the progress line appears", len(lines) >= 1, tty_err[:300])
done = [int(d) for d, _, _, _ in lines]
check("its counts increase", done == sorted(done), done)
check("its times pass one second", all(float(s) >= 1.0 for _, _, _, s in lines), lines)
check("it ends erased", re.fullmatch(rb"(\r[^\r\n]*)*\r *\r", tty_err) is not None and tty_err.endswith(b"\r"),
      tty_err[-200:])

code, quiet_out, quiet_err = run(["convert", big, "--quiet"], True)
check("--quiet", code == 0 and quiet_err == b"" and quiet_out == plain_out, quiet_err[:200])
code, quiet_out, quiet_err = run(["--quiet", "convert", big], True)
check("--quiet before the command", code == 0 and quiet_err == b"", quiet_err[:200])

code, small_out, small_err = run(["convert", small], True)
check("a short run shows nothing", code == 0 and small_err == b"" and small_out.startswith(b"H-representation"),
      small_err[:200])

# a run stopped by its time limit after the line appeared: the message on a clean line
code, _, limit_err = run(["convert", big, "--time-limit", "1.6"], True)
message = b"polycone: the conversion ran past the time limit of 1.6 s; raise it (--time-limit SECONDS) to go on\r\n"
check("the limit's exit code", code == 3, code)
check("the message after the erased line", limit_err.endswith(b"\r" + message) and b"conversion " in limit_err,
      limit_err[-300:])
_, _, plain_limit_err = run(["convert", big, "--time-limit", "1.6"], False)
check("the message without a terminal", plain_limit_err == message.replace(b"\r\n", b"\n"), plain_limit_err)

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("progress line: ok (%d updates seen)" % len(lines))
