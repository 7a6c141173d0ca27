"""Running ``stsbook ARGV`` from the tests.

:func:`run_cli` runs the command line in this process through :func:`stsbook.cli.main`, the
function the console script and ``python -m stsbook`` call: the same parsing, output and exit
codes, without a Python start-up (about a second) per call. What only a separate process
shows (``python -m stsbook`` itself, Ctrl-C, a broken pipe, a full disk, progress bars on a
terminal) is tested with :func:`run_process`.

In this process, as in a fresh one: stdout and stderr are pipes (not terminals), a warning that
escapes the CLI is printed on stderr (as Python's default warning display does), an uncaught
exception is a traceback on stderr with exit code 1, ``SystemExit`` gives its code, and a call
that runs past ``timeout`` seconds fails the test.
"""
import contextlib
import io
import signal
import subprocess
import sys
import threading
import traceback
import warnings


class CommandTimeout(BaseException):
    """A run of :func:`run_cli` went past its timeout (a BaseException: the CLI does not catch it)."""


@contextlib.contextmanager
def _deadline(seconds):
    if not seconds or threading.current_thread() is not threading.main_thread():
        yield
        return

    def expire(signum, frame):
        raise CommandTimeout(f"stsbook did not finish within {seconds} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def run_cli(*args, timeout=300):
    """``stsbook ARGS`` run in this process: ``(exit code, stdout, stderr)``."""
    from stsbook.cli import main

    out, err = io.StringIO(), io.StringIO()

    def show(message, category, filename, lineno, file=None, line=None):
        err.write(warnings.formatwarning(message, category, filename, lineno, line))

    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
            warnings.catch_warnings(record=True), _deadline(timeout):
        warnings.simplefilter("default")
        warnings.showwarning = show  # displayed on stderr, not collected by pytest
        try:
            rc = main([str(a) for a in args])
        except SystemExit as exc:  # argparse: --help, --version, usage errors
            rc = exc.code
            if rc is None:
                rc = 0
            elif not isinstance(rc, int):
                print(rc, file=sys.stderr)
                rc = 1
        except Exception:  # what the interpreter would print for an uncaught exception
            traceback.print_exc()
            rc = 1
    return rc, out.getvalue(), err.getvalue()


def run_process(*args, timeout=300, **kwargs):
    """``python -m stsbook ARGS`` as a real subprocess: ``(exit code, stdout, stderr)``."""
    p = subprocess.run([sys.executable, "-m", "stsbook", *map(str, args)], capture_output=True, text=True,
                       timeout=timeout, **kwargs)
    return p.returncode, p.stdout, p.stderr
