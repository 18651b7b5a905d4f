"""progress=True for ensemble(), sweep() and validate(): a one-line bar on stderr, redrawn a few
times a second from the thread that waits for the engines (also in a notebook)."""
from __future__ import annotations

import shutil
import sys
import time
from typing import Callable, Optional, TextIO, Union

from . import _popsim

ProgressArgument = Union[bool, None, Callable[[int, int], object]]


class Bar:
    """progress(done, total) drawing "label [=====>    ] 12/64 replicates  3.4/s  ETA 0:15",
    the bar of the command line, on `stream`; a newline once done == total."""

    def __init__(self, label: str, stream: Optional[TextIO] = None):
        self.label, self.stream = label, stream or sys.stderr
        self.start, self.ended = time.monotonic(), False

    def __call__(self, done: int, total: int) -> None:
        if self.ended:
            return
        width = shutil.get_terminal_size((80, 24)).columns
        line = _popsim.progress_line(self.label, done, total, time.monotonic() - self.start,
                                     width)
        self.ended = done >= total
        self.stream.write("\r" + line + ("\n" if self.ended else ""))
        self.stream.flush()


def callback(progress: ProgressArgument, label: str) -> Optional[Callable[[int, int], object]]:
    """The callback of a progress= argument: None (False, None), a Bar (True) or the callable."""
    if progress is None or progress is False:
        return None
    if progress is True:
        return Bar(label)
    if callable(progress):
        return progress
    raise TypeError(f"progress must be True, False or a callable progress(done, total), got "
                    f"{progress!r}")
