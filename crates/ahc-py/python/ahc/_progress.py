"""Progress of a long call (``progress=`` of ``ahc.simulate``, ``ahc.tune``, …).

The extension runs the pipeline on a worker thread and calls the reporter made here with
``(done, total)`` about twenty times a second, then ``close()``. In a notebook the reporter is
an HTML bar updated in place; elsewhere a line on stderr rewritten in place. Either appears
only once the call has taken a second, so quick calls stay quiet.
"""

from __future__ import annotations

import sys
import time
from typing import Any, Callable, Optional

#: How long a call runs before its progress appears [s].
DELAY_S = 1.0


def in_notebook() -> bool:
    """Whether this interpreter is a Jupyter kernel (where a bar is shown by default)."""
    shell = sys.modules.get("IPython")
    if shell is None:
        return False
    try:
        ip = shell.get_ipython()  # type: ignore[attr-defined]
    except AttributeError:
        return False
    return ip is not None and type(ip).__name__ == "ZMQInteractiveShell"


class _Bar:
    """A delayed progress display: HTML in a notebook, a rewritten stderr line elsewhere."""

    def __init__(self, label: str, unit: str, html: bool) -> None:
        self.label, self.unit, self.html = label, unit, html
        self.start = time.monotonic()
        self.handle: Any = None
        self.last = (0.0, 0.0)
        self.shown = False

    def text(self, done: float, total: float) -> str:
        return f"{self.label}: {done:.0f}/{total:.0f} {self.unit}, {time.monotonic() - self.start:.0f} s"

    def markup(self, done: float, total: float) -> str:
        share = 100.0 * min(done / total, 1.0) if total > 0 else 0.0
        return (
            '<div style="font-family:ui-monospace,monospace;font-size:12px">'
            f'<progress value="{share:.1f}" max="100" style="width:22em;vertical-align:middle"></progress> '
            f"{self.text(done, total)}</div>"
        )

    def __call__(self, done: float, total: float) -> None:
        self.last = (done, total)
        if not self.shown and time.monotonic() - self.start < DELAY_S:
            return
        self.shown = True
        if self.html:
            from IPython.display import HTML, display

            if self.handle is None:
                self.handle = display(HTML(self.markup(done, total)), display_id=True)
            else:
                self.handle.update(HTML(self.markup(done, total)))
        else:
            sys.stderr.write("\r" + self.text(done, total))
            sys.stderr.flush()

    def close(self) -> None:
        if not self.shown:
            return
        done, total = self.last
        if self.html:
            from IPython.display import HTML

            self.handle.update(HTML(self.markup(done, total)))
        else:
            sys.stderr.write("\r" + self.text(done, total) + "\n")
            sys.stderr.flush()


def reporter(progress: Any, label: str, unit: str) -> Optional[Callable[[float, float], None]]:
    """The reporter of ``progress=``: None (a bar in a notebook only), True, False, or a
    callable ``f(done, total)`` used as it is."""
    if progress is None:
        progress = in_notebook()
    if progress is False:
        return None
    if progress is True:
        return _Bar(label, unit, html=in_notebook())
    if callable(progress):
        return progress
    raise TypeError(f"progress must be None, True, False or a callable f(done, total), not {progress!r}")
