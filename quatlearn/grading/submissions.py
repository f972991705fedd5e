"""Submissions: read a file, a notebook or a folder into the Python source that runs.

A submission is a ``.py`` file, an ``.ipynb`` notebook (its code cells; a ``%%`` cell magic
skips its cell, a ``%`` or ``!`` line is dropped, and the report says what was skipped) or a
folder holding one of them plus helper modules (importable from the submission). A folder
whose files sit in a single sub-folder (a Gradescope upload of a zipped folder) is read
from that sub-folder.

The grader runs as root, so nothing here follows a link or opens anything but a regular
file: each file is opened with ``O_NOFOLLOW`` (``O_NONBLOCK``, so a FIFO cannot hang the
grader) relative to its folder's descriptor, checked with ``fstat`` after opening, and read
up to ``MAX_SUBMISSION`` bytes of Python (a folder: all its files together; a notebook file
up to ``MAX_NOTEBOOK`` bytes and ``MAX_NOTEBOOK_CONTAINERS`` JSON objects and lists, for
its outputs, with its code cells up to ``MAX_SUBMISSION``). A link anywhere in a submission
(the path itself, its folder, the sub-folder, a helper) or a special file (FIFO, device,
socket) refuses the submission with the reason: a zero-score result, never the file the
link points to. A ``.py`` file is decoded the way Python reads source (a BOM or a coding
line; UTF-8 otherwise); one that does not decode, or that holds NUL bytes, is refused with
the reason.

Names come from students too: ``shown(name)`` is a file name as text (undecodable bytes and
control characters as backslash escapes), ``report_name(name)`` a short safe file stem for
its ``<stem>.json`` report (the name itself when it is plain, else a slug and a hash).

    >>> submission = notebook_source('{"cells": [{"cell_type": "code", "source": "%time\\\\nx = 1"}]}')
    >>> submission.source, submission.notes
    ('pass\\nx = 1\\n', ('cell 1, line 1: dropped the IPython line %time',))
    >>> shown(os.fsdecode(b"caf\\xe9\\n.py")), report_name("=2+5")
    ('caf\\\\xe9\\\\n.py', '2_5-908d9341aa')
"""

from __future__ import annotations

import errno
import hashlib
import io
import json
import os
import re
import stat
import tokenize
from dataclasses import dataclass
from pathlib import Path

from ..errors import GradingError
from ..exercise import is_self_check_cell

__all__ = ["MAX_HELPERS", "MAX_SUBMISSION", "Submission", "hidden_name", "list_submissions", "load_submission",
           "notebook_source", "read_regular", "report_name", "shown"]

#: the most bytes of Python a submission may hold: a .py file, a notebook's code cells, or all
#: the files of a folder submission together
MAX_SUBMISSION = 2 * 1024 * 1024
#: a notebook file's own caps: its outputs (plots, interactive figures) may be far larger than
#: its code, but it is parsed whole in the grading process, so its JSON objects and lists
#: (counted outside strings, before parsing) are capped too
MAX_NOTEBOOK = 32 * 1024 * 1024
MAX_NOTEBOOK_CONTAINERS = 200_000
_JSON_STRING = re.compile(rb'"(?:[^"\\]+|\\.)*"')
#: the most helper modules a folder submission may hold
MAX_HELPERS = 64
_SOURCES = (".py", ".ipynb")
_NOFOLLOW = getattr(os, "O_NOFOLLOW", 0)
_OPEN_FLAGS = (os.O_RDONLY | _NOFOLLOW | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
               | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_BINARY", 0))
_DIR_FDS = os.open in os.supports_dir_fd and os.scandir in os.supports_fd and bool(_NOFOLLOW)
_PLAIN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,79}")
_LINK = "is a symbolic link; the grader does not follow links (upload the file itself)"


@dataclass(frozen=True)
class Submission:
    """Python source to grade; ``line_map`` turns a line of ``source`` into the student's own
    place (e.g. "cell 3, line 2" for a notebook); ``extra_files`` are helper modules;
    ``problem`` says why there is nothing to run (e.g. a notebook that is not valid JSON);
    ``notes`` say what was left out (notebook magics)."""

    source: str
    name: str = "submission"
    line_map: tuple[str, ...] = ()
    extra_files: tuple[tuple[str, str], ...] = ()
    problem: str = ""
    notes: tuple[str, ...] = ()

    @classmethod
    def from_source(cls, source: str, name: str = "submission") -> Submission:
        return cls(source, name)

    def place(self, line: int | None) -> str:
        if not line:
            return ""
        if self.line_map and 0 < line <= len(self.line_map):
            return self.line_map[line - 1]
        return f"line {line}"


# -- names ----------------------------------------------------------------------------------


def shown(name: str | bytes) -> str:
    """A file name as printable text: bytes that are not UTF-8 as ``\\xNN``, control and other
    unprintable characters as their Python escapes (``\\n``, ``\\x1b``)."""
    raw = name if isinstance(name, bytes) else os.fsencode(name) if os.name != "nt" else name.encode(
        "utf-8", "surrogatepass")
    text = raw.decode("utf-8", "backslashreplace")
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in text)


def report_name(name: str) -> str:
    """A safe file stem for ``name``'s report: ``name`` when it is plain ASCII (letters,
    digits, ``_.-``, at most 80, not starting with a dot), else a short slug plus a hash."""
    if _PLAIN.fullmatch(name):
        return name
    slug = re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("._-")[:40] or "submission"
    digest = hashlib.sha256(name.encode("utf-8", "surrogatepass")).hexdigest()[:10]
    return f"{slug}-{digest}"


def hidden_name(name: str) -> bool:
    """A name that file browsers hide (or that Python treats as private)."""
    return name.startswith((".", "_"))


def list_submissions(folder: str | os.PathLike) -> dict[str, Path]:
    """Each ``.py``, ``.ipynb`` or sub-folder of ``folder`` (hidden names included, and links
    and special files too, which ``load_submission`` refuses with the reason), keyed by a
    unique printable name: the stem, or the whole file name where stems clash (``alice.py``
    and ``alice.ipynb``), with ``~2``... where even that clashes. The names' ``report_name``
    are distinct too. Other files (``notes.txt``) are not submissions."""
    folder = Path(folder)
    try:
        entries = sorted(os.scandir(folder), key=lambda e: os.fsencode(e.name))
    except OSError as error:
        raise GradingError(f"cannot list the submissions folder {folder}: {error.strerror or error}") from None
    chosen: list[tuple[str, os.DirEntry]] = []
    for entry in entries:
        suffix = next((s for s in _SOURCES if entry.name.endswith(s)), "")
        try:
            is_dir = entry.is_dir(follow_symlinks=False)
            is_link = entry.is_symlink()
        except OSError:
            is_dir = is_link = False
        if suffix:
            chosen.append((entry.name[: -len(suffix)] or entry.name, entry))
        elif is_dir or (is_link and not os.path.splitext(entry.name)[1]):
            chosen.append((entry.name, entry))
    stems = [stem for stem, _ in chosen]
    found: dict[str, Path] = {}
    taken: set[str] = set()
    for stem, entry in chosen:
        name = shown(stem if stems.count(stem) == 1 else entry.name)
        candidate, number = name, 1
        while candidate in found or report_name(candidate).lower() in taken:
            number += 1
            candidate = f"{name}~{number}"
        found[candidate] = folder / entry.name
        taken.add(report_name(candidate).lower())
    return found


# -- reading files without following links --------------------------------------------------


def read_regular(name: str | os.PathLike, dir_fd: int | None = None, limit: int = MAX_SUBMISSION
                 ) -> tuple[bytes | None, str]:
    """The bytes of a regular file (at most ``limit``), or ``(None, why not)``: a link, a
    special file, a folder, a file that is too large or unreadable. Never follows a link."""
    try:
        if dir_fd is None and not _NOFOLLOW and os.path.islink(name):
            return None, _LINK
        fd = os.open(name, _OPEN_FLAGS, dir_fd=dir_fd) if dir_fd is not None else os.open(name, _OPEN_FLAGS)
    except OSError as error:
        if error.errno == errno.ELOOP or (dir_fd is None and os.path.islink(name)):
            return None, _LINK
        return None, f"cannot be read ({error.strerror or error})"
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            return None, f"is {_kind(info.st_mode)}, not a regular file; only regular files are graded"
        if info.st_size > limit:
            return None, f"is larger than {limit // 2**20} MB"
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > limit:
            return None, f"is larger than {limit // 2**20} MB"
        return b"".join(chunks), ""
    except OSError as error:
        return None, f"cannot be read ({error.strerror or error})"
    finally:
        os.close(fd)


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISSOCK(mode):
        return "a socket"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISLNK(mode):
        return "a symbolic link"
    return "a special file"


def python_text(data: bytes) -> tuple[str, str]:
    """Source bytes as text, decoded as Python reads a file (BOM, coding line, else UTF-8);
    or ``("", why not)``."""
    try:
        encoding, _ = tokenize.detect_encoding(io.BytesIO(data).readline)
    except SyntaxError as error:
        return "", f"its encoding declaration is not valid ({str(error)[:120]}); save it as UTF-8"
    try:
        text = data.decode(encoding)
    except LookupError:
        return "", f"it declares the encoding {encoding[:40]!r}, which is not a text encoding; save it as UTF-8"
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        return "", (f"it is not valid {encoding} text (byte 0x{data[error.start]:02x} on line {line}, "
                    f"position {error.start}); save it as UTF-8")
    if "\x00" in text:
        return "", "it contains NUL bytes (is it really a Python file?); save it as UTF-8 text"
    return text, ""


def _refused(name: str, what: str, why: str) -> Submission:
    return Submission("", name, problem=f"{what} {why}")


def load_submission(path: str | os.PathLike, template: str = "student.py") -> Submission:
    """Read a submission; raise GradingError only when there is nothing at ``path``. A link,
    a special file or a file that does not decode is a Submission with a ``problem``."""
    path = Path(path)
    try:
        info = os.lstat(path)
    except OSError as error:
        raise GradingError(f"cannot read submission {path}: {error.strerror or error}") from None
    if stat.S_ISDIR(info.st_mode):
        return _load_folder(path, template)
    name = shown(path.stem)
    data, why = read_regular(path, limit=_read_limit(path.name))
    if data is None:
        return _refused(name, f"the submission {shown(path.name)}", why)
    return _decode_file(data, path.name, name)


def _read_limit(file_name: str) -> int:
    return MAX_NOTEBOOK if file_name.endswith(".ipynb") else MAX_SUBMISSION


def _decode_file(data: bytes, file_name: str, name: str) -> Submission:
    if file_name.endswith(".ipynb"):
        containers = sum(map(_JSON_STRING.sub(b"", data).count, (b"{", b"[")))
        if containers > MAX_NOTEBOOK_CONTAINERS:
            return Submission("", name, problem=(
                f"the notebook holds more than {MAX_NOTEBOOK_CONTAINERS:,} JSON objects and lists; "
                "clear its outputs (Edit → Clear Outputs of All Cells), save it and hand it in again"))
        try:
            text = data.decode("utf-8-sig")
        except UnicodeDecodeError as error:
            return Submission("", name, problem=f"the notebook is not valid UTF-8 (byte {error.start}); "
                                                "open it in Jupyter and save it again")
        return notebook_source(text, name)
    text, why = python_text(data)
    if why:
        return _refused(name, f"the file {shown(file_name)} cannot be read as Python source:", why)
    return Submission(text, name)


class _Folder:
    """A folder opened without following links: its descriptor where the OS has them."""

    def __init__(self, path: Path, parent: _Folder | None = None):
        self.path, self.fd = path, None
        if _DIR_FDS:
            flags = os.O_RDONLY | os.O_DIRECTORY | _NOFOLLOW | getattr(os, "O_CLOEXEC", 0)
            self.fd = (os.open(path.name, flags, dir_fd=parent.fd) if parent is not None and parent.fd is not None
                       else os.open(path, flags))
        elif os.path.islink(path):
            raise OSError(errno.ELOOP, "is a symbolic link")

    def entries(self) -> list[os.DirEntry]:
        return sorted(os.scandir(self.fd if self.fd is not None else self.path), key=lambda e: os.fsencode(e.name))

    def read(self, name: str) -> tuple[bytes | None, str]:
        limit = _read_limit(name)
        if self.fd is not None:
            return read_regular(name, dir_fd=self.fd, limit=limit)
        return read_regular(self.path / name, limit=limit)

    def close(self) -> None:
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None


def _load_folder(path: Path, template: str) -> Submission:
    name = shown(path.name)
    folders = []
    try:
        try:
            folders.append(_Folder(path))
        except OSError as error:
            why = _LINK if error.errno == errno.ELOOP else f"cannot be read ({error.strerror or error})"
            return _refused(name, f"the submission folder {name}", why)
        return _read_folder(folders, name, template)
    except OSError as error:
        return _refused(name, f"the submission folder {name}", f"cannot be read ({error.strerror or error})")
    finally:
        for folder in folders:
            folder.close()


def _read_folder(folders: list[_Folder], name: str, template: str) -> Submission:
    folder = folders[0]
    entries = folder.entries()
    links = [e for e in entries if e.is_symlink()]
    if links:
        return _refused(name, "the submission", f"holds {shown(links[0].name)}, which {_LINK}")
    sources = [e for e in entries if e.name.endswith(_SOURCES)]
    inner = [e for e in entries if e.is_dir(follow_symlinks=False) and not hidden_name(e.name)]
    if not sources and len(inner) == 1:  # an upload whose files sit in one sub-folder
        try:
            folder = _Folder(folder.path / inner[0].name, folder)
        except OSError as error:
            why = _LINK if error.errno == errno.ELOOP else f"cannot be read ({error.strerror or error})"
            return _refused(name, f"the sub-folder {shown(inner[0].name)}", why)
        folders.append(folder)
        entries = folder.entries()
        links = [e for e in entries if e.is_symlink()]
        if links:
            return _refused(name, "the submission", f"holds {shown(inner[0].name)}/{shown(links[0].name)}, "
                                                    f"which {_LINK}")
        sources = [e for e in entries if e.name.endswith(_SOURCES)]
    stem = Path(template).stem
    by_name = {e.name: e for e in sources}
    main = by_name.get(f"{stem}.py") or by_name.get(f"{stem}.ipynb")
    if main is None:
        if len(sources) != 1:
            listing = ", ".join(shown(e.name) for e in sources) or "none"
            return Submission("", name, problem=(
                f"expected {stem}.py or {stem}.ipynb (or a single .py/.ipynb file) in the "
                f"submission; found: {listing}"))
        main = sources[0]
    data, why = folder.read(main.name)
    if data is None:
        return _refused(name, f"the file {shown(main.name)}", why)
    loaded = _decode_file(data, main.name, name)
    if loaded.problem:
        return loaded
    if main.name != "submission.py" and "submission.py" in by_name:
        return Submission("", name, problem=(
            "a helper module may not be called submission.py (the grader runs your main file "
            "under that name); rename it"))
    helpers, total = [], len(loaded.source.encode("utf-8", "surrogatepass"))  # a notebook: its code
    for entry in sources:
        if entry is main or not entry.name.endswith(".py"):
            continue
        if len(helpers) == MAX_HELPERS:
            return Submission("", name, problem=f"the submission holds more than {MAX_HELPERS} helper "
                                                "modules; hand in only the files it needs")
        data, why = folder.read(entry.name)
        if data is None:
            return _refused(name, f"the helper {shown(entry.name)}", why)
        total += len(data)
        if total > MAX_SUBMISSION:  # every file is scanned and copied: the cap is for them all
            return Submission("", name, problem=f"the submission's files are larger than "
                                                f"{MAX_SUBMISSION // 2**20} MB together; hand in only "
                                                "the files it needs")
        text, why = python_text(data)
        if why:
            return _refused(name, f"the helper {shown(entry.name)} cannot be read as Python source:", why)
        helpers.append((entry.name, text))
    return Submission(loaded.source, name, loaded.line_map, tuple(helpers), loaded.problem, loaded.notes)


# -- notebooks ------------------------------------------------------------------------------


def notebook_source(text: str, name: str = "submission") -> Submission:
    """The code cells of a notebook as one Python source, with a line map to cell numbers.

    A cell starting with a ``%%`` cell magic is skipped whole, and so is a self-check cell
    (only an import of ``quatlearn.exercise`` and ``check(...)``: ``is_self_check_cell``);
    lines starting with ``%`` or ``!`` (line magics, shell escapes) become ``pass``; each is
    noted. ``from __future__``
    imports move to the top, where Python requires them. A cell whose source is not text is
    skipped and noted; a notebook that is not JSON, or whose code holds NUL bytes or text that
    is not Unicode, is refused with the reason.
    """
    if len(text) > MAX_NOTEBOOK:
        return Submission("", name, problem=f"the notebook is larger than {MAX_NOTEBOOK // 2**20} MB; clear "
                                            "its outputs (Edit → Clear Outputs of All Cells) and save it again")
    try:
        notebook = json.loads(text)
    except (ValueError, RecursionError) as error:
        return Submission("", name, problem=f"the notebook is not valid JSON ({_short(error)}); "
                                            "open it in Jupyter and save it again")
    cells = notebook.get("cells") if isinstance(notebook, dict) else None
    if not isinstance(cells, list):
        return Submission("", name, problem="the notebook has no list of cells (is it a Jupyter notebook?)")
    future, body, notes = [], [], []
    for number, cell in enumerate(cells, 1):
        if not isinstance(cell, dict) or cell.get("cell_type") != "code":
            continue
        source = cell.get("source", "")
        if isinstance(source, list) and all(isinstance(s, str) for s in source):
            source = "".join(source)
        elif not isinstance(source, str):
            notes.append(f"cell {number}: skipped the cell (its source is not text)")
            continue
        if source.lstrip().startswith("%%"):
            magic = source.lstrip().split(None, 1)[0]
            notes.append(f"cell {number}: skipped the whole cell (cell magic {shown(magic[:60])})")
            continue
        if is_self_check_cell(source):
            notes.append(f"cell {number}: skipped the self-check cell (quatlearn.exercise.check)")
            continue
        for index, line in enumerate(source.splitlines(), 1):
            place = f"cell {number}, line {index}"
            stripped = line.lstrip()
            if stripped.startswith(("%", "!")):
                kind = "shell command" if stripped.startswith("!") else "IPython line"
                notes.append(f"{place}: dropped the {kind} {shown(stripped[:60])}")
                line = line[: len(line) - len(stripped)] + "pass"
            if line.startswith("from __future__ import"):
                future.append((line, place))
                line = ""
            body.append((line, place))
    lines = future + body
    source = "\n".join(text for text, _ in lines) + "\n"
    if "\x00" in source:
        return Submission("", name, problem="the notebook's code contains NUL characters; remove them")
    if len(source) > MAX_SUBMISSION:
        return Submission("", name, problem=f"the notebook's code cells hold more than "
                                            f"{MAX_SUBMISSION // 2**20} MB of text")
    try:
        source.encode("utf-8")
    except UnicodeEncodeError:
        return Submission("", name, problem="the notebook's code contains text that is not valid Unicode "
                                            "(a lone surrogate); open it in Jupyter and save it again")
    return Submission(source, name, tuple(place for _, place in lines), notes=tuple(notes))


def _short(error: BaseException) -> str:
    try:
        return str(error)[:200]
    except Exception:  # noqa: BLE001
        return type(error).__name__
