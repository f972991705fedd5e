"""A section of ``RESULTS.md`` that one script owns: the text between its two markers.

``run.py`` rewrites the whole file and keeps the sections of ``accuracy.py`` and
``dask_cluster.py`` as they are; each of those rewrites only its own.

>>> s = Section("<!-- x:begin -->", "<!-- x:end -->")
>>> s.replace("a\\n<!-- x:begin -->old<!-- x:end -->\\nb\\n", "<!-- x:begin -->new<!-- x:end -->\\n")
'a\\n<!-- x:begin -->new<!-- x:end -->\\nb\\n'
"""

from __future__ import annotations

import re
from pathlib import Path


class Section:
    """The text from ``begin`` to ``end`` (markers included) in a Markdown file."""

    def __init__(self, begin: str, end: str):
        self.begin, self.end = begin, end
        self._pattern = re.compile(re.escape(begin) + r".*?" + re.escape(end) + r"\n?", re.S)

    def find(self, text: str) -> str:
        """The section in ``text`` ("" if it has none)."""
        found = self._pattern.search(text)
        return found.group(0) if found else ""

    def replace(self, text: str, section: str) -> str:
        """``text`` with its section replaced by ``section`` (appended if it has none)."""
        if self._pattern.search(text):
            return self._pattern.sub(lambda _: section, text, count=1)
        return text.rstrip("\n") + ("\n\n" if text else "") + section

    def existing(self, path: Path) -> str:
        """The section now in ``path`` ("" if none, or no such file)."""
        return self.find(path.read_text() if path.exists() else "")

    def write(self, section: str, path: Path) -> None:
        """Replace the section in ``path`` (append it if absent)."""
        path.write_text(self.replace(path.read_text() if path.exists() else "", section))
