"""The CLI's progress line, on a real pseudo-terminal (Python's pty module).

    check_progress_line.py POLYCONE WORKDIR

A conversion of more than 10 s (the cyclic polytope C(80, 8), 1.28 million facets; C(60, 8)
takes about 4 s, and on a quiet machine its conversion ended within the limit) stopped by --time-limit
2.5 is run with stderr on a pseudo-terminal: stderr shows the progress line ("polycone:
conversion D/E (P%), S s", rewritten in place with '\r', from one second on), erased before
the limit's message, which reads as without a terminal. With --quiet the terminal gets the
message alone. A run that succeeds (C(40, 8)) writes the same stdout with stderr on a
terminal as without, and a short one (C(10, 4)) shows no line at all.
"""
import os
import pty
import re
import subprocess
import sys
import tempfile
import time

cli, workdir = sys.argv[1], sys.argv[2]
os.makedirs(workdir, exist_ok=True)


def cyclic(n, d):
    path = os.path.join(workdir, "cyclic_%d_%d.ext" % (n, d))
    rows = [" ".join(["1"] + [str(i**k) for k in range(1, d + 1)]) for i in range(1, n + 1)]
    with open(path, "w") as f:
        f.write("V-representation\nbegin\n%d %d integer\n%s\nend\n" % (n, d + 1, "\n".join(rows)))
    return path


def run(args, terminal):
    """(exit code, stdout bytes, stderr bytes, seconds) of the CLI; stderr on a pty when `terminal`."""
    start = time.monotonic()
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
        return code, out.read(), err, time.monotonic() - start


failures = []


def check(what, ok, detail=""):
    if not ok:
        failures.append("%s: %s" % (what, detail))


LINE = rb"\rpolycone: conversion (\d+)/(\d+) \((\d+)%\), (\d+\.\d) s *"
long_run = ["convert", cyclic(80, 8), "--time-limit", "2.5"]
message = b"polycone: the conversion ran past the time limit of 2.5 s; raise it (--time-limit SECONDS) to go on"

code, out, plain_err, _ = run(long_run, False)
check("without a terminal: exit code 3, the message alone", code == 3 and out == b"" and plain_err == message + b"\n",
      (code, plain_err))

code, out, err, _ = run(long_run, True)
check("on a terminal: exit code 3, no stdout", code == 3 and out == b"", (code, out[:100]))
# the terminal turns "\n" into "\r\n"
check("the message last, on a clean line", err.endswith(b"\r" + message + b"\r\n"), err[-300:])
shown = err[: len(err) - len(message) - 2]
lines = re.findall(LINE, shown)
check("the progress line appears", len(lines) >= 2, shown[:300])
check("nothing else before the message", re.fullmatch(rb"(" + LINE + rb")+\r *\r", shown) is not None, shown[-300:])
done = [int(d) for d, _, _, _ in lines]
check("its rows done never decrease", done == sorted(done), done)
check("done <= expected, the percentage", all(int(d) <= int(e) and int(p) == int(d) * 100 // int(e)
                                              for d, e, p, _ in lines), lines)
check("from one second on", all(float(t) >= 1.0 for _, _, _, t in lines), lines)

code, out, err, _ = run(long_run + ["--quiet"], True)
check("--quiet: the message alone", code == 3 and err == message + b"\r\n", err[:300])
code, out, err, _ = run(["--quiet"] + long_run, True)
check("--quiet before the command", code == 3 and err == message + b"\r\n", err[:300])

# a run that succeeds: the same stdout with stderr on a terminal
ok_run = ["convert", cyclic(40, 8)]
code, plain_out, plain_err, _ = run(ok_run, False)
check("the answer without a terminal", code == 0 and plain_err == b"" and plain_out.startswith(b"H-representation"),
      (code, plain_err[:200]))
code, tty_out, tty_err, seconds = run(ok_run, True)
check("stdout unchanged with stderr on a terminal", code == 0 and tty_out == plain_out, (code, len(tty_out)))
check("stderr ends erased, or empty", tty_err == b"" or re.fullmatch(rb"(\rpolycone: [^\r\n]* s *)+\r *\r", tty_err)
      is not None, tty_err[-300:])
if seconds > 1.6:
    check("a run past a second shows the line", tty_err != b"", seconds)

code, out, err, seconds = run(["convert", cyclic(10, 4)], True)
check("a short run shows nothing", code == 0 and (err == b"" or seconds > 1.0), (err[:200], seconds))

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("progress line: ok (%d updates seen)" % len(lines))
