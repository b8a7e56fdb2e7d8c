"""Progress that reads well on a terminal and in a log: one helper for every long computation.

On a terminal a rich bar (or spinner) shows the work; off a terminal (a pipe, a log file, a batch job)
plain lines say what runs, how far it is (at most one line every :data:`EVERY` seconds, and at the end)
and how long it took, so that 30-60 s of work never passes in silence.
"""

from __future__ import annotations

import sys
import time
from contextlib import contextmanager

#: seconds between two progress lines off a terminal
EVERY = 5.0


def _interactive(console) -> bool:
    return bool(console.is_terminal) if console is not None else sys.stderr.isatty()


def _line(console, text: str) -> None:
    if console is not None:
        from rich.markup import escape

        console.print(escape(text), soft_wrap=True, highlight=False)
    else:
        print(text, file=sys.stderr, flush=True)


class _Lines:
    """The plain-line counterpart of a rich task: ``advance``, ``describe``."""

    def __init__(self, label, total, console):
        self.label, self.total, self.console = label, total, console
        self.done, self.start, self.last = 0, time.perf_counter(), -float("inf")

    def describe(self, label):
        self.label = label

    def advance(self, n=1):
        self.done += n
        now = time.perf_counter()
        if now - self.last >= EVERY or self.done >= self.total:
            self.last = now
            _line(self.console, f"{self.label}: {self.done}/{self.total} ({now - self.start:.0f} s)")


class _Bar:
    def __init__(self, bar, task):
        self.bar, self.task = bar, task

    def describe(self, label):
        self.bar.update(self.task, description=label)

    def advance(self, n=1):
        self.bar.advance(self.task, n)


@contextmanager
def progress(label: str, total: int, *, console=None, enabled=True, transient=False):
    """A task of ``total`` steps: ``with progress("BEM", 12) as p: ... p.advance()``.

    Examples
    --------
    >>> with progress("cases", 2, enabled=False) as p:
    ...     p.advance(); p.advance()
    """
    if not enabled:
        yield _Quiet()
        return
    if _interactive(console):
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                      console=console, transient=transient) as bar:
            yield _Bar(bar, bar.add_task(label, total=total))
        return
    yield _Lines(label, total, console)


class _Quiet:
    def describe(self, label):
        pass

    def advance(self, n=1):
        pass


@contextmanager
def status(text: str, *, console):
    """A spinner with ``text`` on a terminal; off it, one line now and one with the time taken at the end.

    Examples
    --------
    >>> from rich.console import Console
    >>> import io
    >>> out = io.StringIO()
    >>> with status("balancing the hull", console=Console(file=out)):
    ...     pass
    >>> out.getvalue().splitlines()[0]
    'balancing the hull ...'
    """
    if _interactive(console):
        with console.status(text):
            yield
        return
    start = time.perf_counter()
    text = text.rstrip(". ")
    _line(console, f"{text} ...")
    yield
    _line(console, f"{text}: done in {time.perf_counter() - start:.1f} s")
