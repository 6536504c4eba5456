"""Unexpected ParaView messages: the tests of the GUI, of pvpython and of the install fail on any
error or warning that ParaView (or VTK, Qt, Python) prints and the test does not expect.

ParaView 5.11 prints messages as "ERROR: In file, line n" / "Warning: In ..." (vtkOutputWindow) or
as log lines "(  0.1s) [paraview ] file.cxx:12  WARN| ..." and "... ERR| ..." (loguru); Python
prints "Traceback"; Qt prints "QWidget::...: ..." warnings through its own handler.

As a module: unexpected(log, allowed) -> the offending lines.
As a program: python3 ParaViewMessages.py [--allow REGEX]... -- COMMAND [ARG]...
runs COMMAND, echoes its output, and exits with 1 if COMMAND failed or printed an unexpected
message (then they are listed), else 0.
"""
import re
import subprocess
import sys

MESSAGE = re.compile(r"\bERROR\b|\bERR\||\bWARN\||\bWarning\b|\bwarning:|Traceback|^Q\w+::\w+:|^qt\.")


def unexpected(log, allowed=()):
    """The lines of log that report an error or warning not matched by a regex of allowed."""
    patterns = [re.compile(a) for a in allowed]
    return [line for line in log.splitlines()
            if MESSAGE.search(line) and not any(p.search(line) for p in patterns)]


def main(argv):
    allowed = []
    while argv and argv[0] == "--allow":
        allowed.append(argv[1])
        argv = argv[2:]
    if not argv or argv[0] != "--":
        print(__doc__)
        return 2
    run = subprocess.run(argv[1:], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(run.stdout)
    bad = unexpected(run.stdout, allowed)
    for line in bad:
        print("FAIL: unexpected message: " + line)
    if run.returncode != 0:
        print("FAIL: %s exited with %d" % (argv[1], run.returncode))
    return 1 if bad or run.returncode != 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
