"""Long native calls made interruptible, and progress reported.

The Rust side releases the interpreter while it works, so a native call run
on a worker thread leaves the main thread free to wait in short slices: a
Ctrl-C (KeyboardInterrupt, which Python delivers to the main thread only)
then lands within one slice instead of after the whole call. The worker
finishes its computation in the background and its result is dropped.
"""

from __future__ import annotations

import threading
from typing import Any, Callable, Dict, Optional, TypeVar, cast

T = TypeVar("T")

#: Seconds between two looks at a pending interrupt (Ctrl-C lands within this).
SLICE = 0.1

#: A progress callback: called with (done, total), both counts of the call's
#: own unit (rows of a batch, finished calls of a check, ...).
Progress = Callable[[int, int], None]


def interruptible(call: Callable[..., T], *args: Any) -> T:
    """``call(*args)`` on a worker thread, waited for in slices of
    :data:`SLICE` seconds so that KeyboardInterrupt reaches the caller."""
    if threading.current_thread() is not threading.main_thread():
        return call(*args)  # signals reach the main thread only: nothing to poll
    box: Dict[str, Any] = {}

    def work() -> None:
        try:
            box["value"] = call(*args)
        except BaseException as e:  # handed to the caller's thread below
            box["error"] = e

    worker = threading.Thread(target=work, name="bevelforge-call", daemon=True)
    worker.start()
    while worker.is_alive():
        worker.join(SLICE)
    if "error" in box:
        raise box["error"]
    return cast(T, box["value"])


class Reporter:
    """Sends (done, total) to a callback and/or a tqdm bar."""

    def __init__(self, total: int, progress: Optional[Progress], bar: bool, what: str) -> None:
        self.total = total
        self.done = 0
        self.progress = progress
        self.bar: Any = None
        if bar:
            try:
                from tqdm.auto import tqdm
            except ImportError as e:
                raise ImportError(
                    "tqdm=True needs the tqdm package: pip install tqdm"
                ) from e
            self.bar = tqdm(total=total or None, desc=what, unit="")

    def step(self, n: int = 1) -> None:
        self.done += n
        if self.progress is not None:
            self.progress(self.done, self.total)
        if self.bar is not None:
            self.bar.update(n)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
