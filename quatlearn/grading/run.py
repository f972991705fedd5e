"""Run one submission in a sandboxed child and collect its answers as data.

The trusted process never imports student code. ``run_submission`` copies the submission
into a fresh scratch directory, writes the child's config (paths and limits only: no request
and nothing secret, in a folder only the grader can read), starts ``_child.py`` (a supervisor
that forks the worker; see that module and ``_sandbox`` for the isolation), and then hands it
the requests (which answer to read, with which arguments) over a pipe one at a time: request
k+1 is written only once the answer to request k has been read, so the student's code never
holds an input (a hidden one included) before the check that uses it runs. Each request has its own
wall-clock limit: when it runs over, or the worker dies (``os._exit``, a signal, the memory
limit), that request is marked and a fresh child carries on with the next one, so that one
bad function does not cost the other checks. Only the answer the grader waits for is kept
(``done`` with the request's own index); replies are capped per submission, in bytes and in
JSON objects and lists counted before parsing (``REPLY_CAP``, ``CONTAINER_CAP``), so that no
reply can exhaust the grader. The student's printed output is captured and capped; it is
never parsed.

    outcome = run_submission(Submission.from_source("def f(): return 1\\n"),
                             [Request("f", "call", cases=[[]])], limits=Limits(timeout=3))
    outcome.replies[0].results[0].value    # -> 1
"""

from __future__ import annotations

import json
import os
import queue
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from ..errors import GradingError
from . import _sandbox, _spawn, _wire, messages
from ._sandbox import Limits
from ._spawn import GRACE
from .submissions import Submission

__all__ = ["CaseResult", "Limits", "Reply", "Request", "RunOutcome", "child_env", "needed_paths", "outcome_of",
           "run_submission"]

#: bytes of printed output kept per submission (the rest is counted, not stored)
OUTPUT_CAP = 64 * 1024
#: bytes of replies accepted per submission (all its children) before the grader stops reading
#: them: what parsing replies costs the grader grows with them (the built-in sets' largest
#: answer is under 0.5 MB); a child started after one ran out still gets CHILD_MINIMUM
REPLY_CAP = 16 * 1024 * 1024
#: JSON objects and lists (``{``, ``[``) accepted per submission, counted before parsing: each
#: costs the grader some 60 bytes, so a reply of empty ones would cost 30 times its size
CONTAINER_CAP = 500_000
#: the share of both caps every child gets, whatever the ones before it sent
CHILD_MINIMUM = 1 / 16
#: reply lines per child that are not the answer the grader waits for (forged, repeated or not
#: JSON) before it stops reading; the runner itself never writes one
STRAY_LINES = 100
#: why a request failed when the grader stopped reading its child early
TOO_MUCH, TAMPERED = "returned too much data", "tampered with the answer channel"
#: libraries imported in the child before privileges drop (and before the import deadline)
PRELOAD = ("numpy", "numpy.linalg", "numpy.random", "sympy")
#: seconds a child may take to start and preload (no student code runs yet: the grader's own
#: time, which a loaded machine stretches); the submission's import then gets the time limit
STARTUP_LIMIT = 60.0

_THREAD_ENV = {name: "1" for name in (
    "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS",
    "VECLIB_MAXIMUM_THREADS", "NUMBA_NUM_THREADS")}


@dataclass(frozen=True)
class Request:
    """Read ``answer`` from the submission: its value (``kind="value"``), or call it once per
    case (``kind="call"``) with the case's arguments. ``expect="expr"`` lets text answers be
    parsed (safely) into expressions."""

    answer: str
    kind: str = "call"
    cases: list = field(default_factory=list)
    expect: str = "any"

    def to_json(self) -> dict:
        return {"answer": self.answer, "kind": self.kind, "expect": self.expect,
                "cases": [[_wire.encode_arg(arg) for arg in args] for args in self.cases]}


@dataclass(frozen=True)
class CaseResult:
    """What one call (or one read) produced: a decoded value, or an error description."""

    value: object = None
    error: dict | None = None

    @property
    def ok(self) -> bool:
        return self.error is None


@dataclass
class Reply:
    """All case results of one request, or why there are none (timeout, crash)."""

    results: list[CaseResult] = field(default_factory=list)
    failure: str = ""
    #: the failure is the submission's import failing (so no check could run)
    during_import: bool = False
    violations: list[dict] = field(default_factory=list)
    #: the time limit stopped this request (or the import it waited for)
    timed_out: bool = False
    #: seconds from sending the request to its answer, measured by the grader (None: not run,
    #: or answered in process)
    seconds: float | None = None


@dataclass
class RunOutcome:
    """Everything the child told us, plus what happened to it."""

    replies: list[Reply]
    import_error: str = ""
    import_error_info: dict | None = None
    violations: list[dict] = field(default_factory=list)
    output: str = ""
    output_bytes: int = 0
    events: list[str] = field(default_factory=list)
    #: problems of the grading environment itself (for the instructor)
    warnings: list[str] = field(default_factory=list)
    sandbox: str = ""
    seconds: float = 0.0
    children: int = 0
    descendants_killed: int = 0


def run_submission(
    submission: Submission,
    requests: list[Request],
    *,
    limits: Limits | None = None,
    allow: tuple[str, ...] = (),
    forbid: tuple[str, ...] = (),
    imports: tuple[str, ...] | None = None,
    preload: tuple[str, ...] = PRELOAD,
    slot: int = 0,
    zygote: _spawn.Zygote | None = None,
    on_answer: Callable[[int, Reply], None] | None = None,
    hide: tuple[str, ...] = (),
) -> RunOutcome:
    """Run ``submission`` in the sandbox and return the decoded replies to ``requests``.

    ``imports`` lists every non-quatlearn module the submission's code (main file and helper
    modules) may import; the child refuses any other (``None``: no such rule, only
    ``allow``/``forbid`` for quatlearn's modules). A grader passes its set's list, and a
    ``preload`` that includes it, so that the verdict is the same in every sandbox mode.
    ``zygote`` (see ``_spawn``) forks the child from a warm process instead of starting a
    new interpreter; its preload list should then include ``preload``. ``on_answer(index,
    reply)`` sees each answer as it arrives, while the child runs on (a first look only:
    the returned replies are what counts). ``hide`` names folders (the folder of all the
    submissions) that the child must not see: in the full sandbox an empty read-only tmpfs
    covers each (see ``_sandbox.private_folders``).
    """
    started = time.monotonic()
    limits = limits or Limits()
    try:
        uid = _sandbox.slot_uid(slot) if _sandbox.mode() == "full" else None
    except _sandbox.SandboxError as error:
        raise GradingError(str(error)) from None
    # private world-writable folders (a mount namespace) where they hold nothing the child
    # loads; a sweep after the run of the others
    namespace = uid is not None and _sandbox.can_mount()
    own_folders = _sandbox.coverable(needed_paths()) if namespace else ()
    outcome = RunOutcome(replies=[Reply() for _ in requests],
                         sandbox=_sandbox.describe(limits, uid, own_folders if namespace else None))
    private = tempfile.mkdtemp(prefix="quatlearn-grader-")
    scratch = tempfile.mkdtemp(prefix="quatlearn-scratch-")
    # totals for the whole submission (every child and descendant): memory and processes
    cgroups = _sandbox.create_cgroup(os.path.basename(scratch), limits) if uid is not None else []
    try:
        path = _prepare_scratch(scratch, submission, uid)
        helpers = [os.path.splitext(os.path.basename(name))[0] for name, _ in submission.extra_files]
        collected, budget = _Output(), _Budget()
        first = 0
        while first < len(requests):
            config = {
                "path": path, "scratch": scratch, "uid": uid, "allow": list(allow),
                "forbid": list(forbid), "preload": list(preload),
                "imports": None if imports is None else list(imports),
                "helpers": helpers,
                "limits": {**limits.__dict__, "cpu_seconds": _cpu_budget(limits, len(requests) - first)},
                "env": child_env(scratch), "apply_limits": _sandbox.mode() != "timeout-only",
                "cgroups": cgroups, "hide": _hidden(hide, scratch),
                "namespace": namespace, "private_folders": list(own_folders),
            }
            config_path = os.path.join(private, "config.json")
            with open(config_path, "w", encoding="utf-8") as handle:
                json.dump(config, handle)
            answered = _announce(on_answer, requests, first) if on_answer else None
            step = _Child(config_path, scratch, collected, limits.timeout, zygote, answered,
                          [r.to_json() for r in requests[first:]], budget).run()
            outcome.children += 1
            outcome.descendants_killed += step.status.get("descendants_killed", 0)
            next_first = _absorb(step, first, outcome, requests, limits, submission)
            if next_first is None:
                break
            first = next_first
    finally:
        _sandbox.remove_tree(scratch)  # the submission may have nested folders thousands deep
        _sandbox.remove_tree(private)
        if uid is not None:
            _sweep_uid(uid, [f for f in _sandbox.WORLD_WRITABLE if f not in own_folders])
        _sandbox.remove_cgroup(cgroups)
    outcome.output, outcome.output_bytes = collected.text(), collected.total
    outcome.seconds = time.monotonic() - started
    return outcome


def _announce(on_answer, requests: list[Request], first: int):
    """A child's "done" message -> ``on_answer(index, decoded reply)``."""
    def answered(message: dict) -> None:
        index = message.get("i")
        if type(index) is int and 0 <= index < len(requests) - first:
            on_answer(first + index, Reply(_decode_results(message.get("results"), requests[first + index])))
    return answered


def _cpu_budget(limits: Limits, requests: int) -> int:
    return int(limits.timeout * (requests + 1)) + 5


def child_env(scratch: str) -> dict:
    """The child's whole environment: its home, caches and temporary files are in its
    scratch folder (so that even a child running as the grader's own user writes no cache
    the grader trusts), and no QUATLEARN_* variable reaches it."""
    return {
        "PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": scratch, "TMPDIR": scratch,
        "XDG_CACHE_HOME": os.path.join(scratch, ".cache"),
        "XDG_CONFIG_HOME": os.path.join(scratch, ".config"),
        "XDG_DATA_HOME": os.path.join(scratch, ".local", "share"),
        "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8", "USER": "student", "LOGNAME": "student",
        "PYTHONHASHSEED": "0", "PYTHONDONTWRITEBYTECODE": "1", "MPLBACKEND": "Agg",
        **_THREAD_ENV,
    }


def _hidden(folders, scratch: str) -> list[str]:
    """The folders of ``folders`` that the child can do without: not one that holds the
    scratch folder, the Python installation or quatlearn itself (which it still loads)."""
    needed = [os.path.realpath(p) for p in (scratch, sys.prefix, sys.base_prefix, sys.exec_prefix,
                                            os.path.dirname(os.path.abspath(__file__)))]
    found = []
    for folder in folders:
        folder = os.path.realpath(folder)
        if folder != os.sep and not any(p == folder or p.startswith(folder + os.sep) for p in needed):
            found.append(folder)
    return found


def _prepare_scratch(scratch: str, submission: Submission, uid: int | None) -> str:
    """Write the submission as ``submission.py`` and its helper modules beside it (the
    child puts this folder first on ``sys.path``). The folder is private (0700): as root it
    belongs to the slot's uid, so no other submission — another uid — can read it."""
    os.chmod(scratch, 0o700)
    path = os.path.join(scratch, "submission.py")
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(submission.source)
    for name, text in submission.extra_files:
        with open(os.path.join(scratch, os.path.basename(name)), "w", encoding="utf-8") as handle:
            handle.write(text)
    if uid is not None:
        for entry in [scratch, *(os.path.join(scratch, n) for n in os.listdir(scratch))]:
            os.chown(entry, uid, uid, follow_symlinks=False)
    return path


def needed_paths() -> list[str]:
    """What the child loads from: the interpreter, its libraries and quatlearn."""
    return [sys.prefix, sys.exec_prefix, sys.base_prefix, sys.base_exec_prefix,
            os.path.dirname(sys.executable), *sys.path, os.path.dirname(os.path.dirname(__file__))]


def _sweep_uid(uid: int, folders=_sandbox.WORLD_WRITABLE) -> None:
    """After a run: kill every process of the slot's uid (leased as free, so they are the
    submission's), then remove every file it owns in ``folders``, the world-writable folders
    the child had no private tmpfs for, entering only folders the uid could have entered
    (0.4 ms for 100,000 files in 100 private folders, which a walk of everything took 0.34 s
    for)."""
    for _ in range(100):
        left = _sandbox.processes_of_uid(uid)
        if not left:
            break
        _sandbox.kill_pids(left)
        time.sleep(0.01)
    if folders:
        _sandbox.remove_files_of_uid(uid, folders)


class _Output:
    """Captured stdout/stderr of every child of one submission, capped at OUTPUT_CAP."""

    def __init__(self):
        self.kept = bytearray()
        self.total = 0

    def add(self, chunk: bytes) -> None:
        self.total += len(chunk)
        room = OUTPUT_CAP - len(self.kept)
        if room > 0:
            self.kept += chunk[:room]

    def text(self) -> str:
        text = self.kept.decode("utf-8", errors="replace")
        if self.total > OUTPUT_CAP:
            text += f"\n[output truncated: {self.total:,} bytes printed, first {OUTPUT_CAP // 1024} KB kept]"
        return text


class _Budget:
    """What the children of one submission may still send on the answer channel, in all."""

    def __init__(self):
        self.bytes, self.containers = REPLY_CAP, CONTAINER_CAP

    def share(self) -> tuple[int, int]:
        """What the next child may send: what is left, and never less than CHILD_MINIMUM."""
        return (max(self.bytes, int(REPLY_CAP * CHILD_MINIMUM)),
                max(self.containers, int(CONTAINER_CAP * CHILD_MINIMUM)))


class _LineBuffer:
    """Reply bytes split into lines, each byte searched for a line end once (a line of
    megabytes arriving in 64 KB chunks is not searched again from its start each time)."""

    def __init__(self):
        self.data, self.searched = bytearray(), 0

    def add(self, chunk: bytes):
        self.data += chunk
        while (end := self.data.find(b"\n", self.searched)) >= 0:
            line = bytes(self.data[:end])
            del self.data[: end + 1]
            self.searched = 0
            yield line
        self.searched = len(self.data)


@dataclass
class _Step:
    messages: list[dict]
    status: dict
    timed_out_at: int | None  # request index in this child's list; -1 while importing
    progress: int  # requests answered (-1: the import never finished)
    bad_lines: int
    #: why the grader stopped reading before the child was done ("" for a time limit or none)
    stopped: str


class _Child:
    """One supervisor + worker; sends it ``requests`` one at a time and reads the replies
    with a per-request deadline.

    Each pipe is read by its own thread into one queue (portable: Windows cannot select()
    on pipes), and the requests are written by their own thread (a child that does not read
    must not block the deadline); see ``_spawn`` for how the child is started. Request k+1
    is queued only when the answer to request k ("done", i=k) has arrived; after the last
    answer the request pipe is closed, which tells the worker to finish.
    """

    def __init__(self, config_path: str, scratch: str, output: _Output, timeout: float,
                 zygote: _spawn.Zygote | None, answered: Callable[[dict], None] | None = None,
                 requests: list[dict] = (), budget: _Budget | None = None):
        self.config_path, self.scratch, self.output, self.timeout = config_path, scratch, output, timeout
        self.zygote, self.answered = zygote, answered
        self.requests = list(requests)
        self.budget = budget or _Budget()

    def run(self) -> _Step:
        env = {**child_env(self.scratch), "PATH": os.environ.get("PATH", "/usr/bin:/bin")}
        handle, channels, request_fd = _spawn.spawn(self.config_path, self.scratch, env, self.zygote)
        outbox: queue.Queue = queue.Queue()
        threading.Thread(target=_feed, args=(request_fd, outbox), daemon=True).start()
        events: queue.Queue = queue.Queue()
        for name, fd in channels.items():
            threading.Thread(target=_pump, args=(fd, name, events), daemon=True).start()
        open_channels = set(channels)
        buffers, replies = {"status": bytearray()}, _LineBuffer()
        messages, bad_lines, stopped = [], 0, ""
        room, containers = self.budget.share()
        seen: set[str] = set()  # "started" and "import-failed": the first of each counts
        progress, timed_out_at = -1, None  # request in progress; -1 while importing
        sent_at, deadline = time.monotonic(), time.monotonic() + STARTUP_LIMIT
        try:
            while open_channels - {"output"} and timed_out_at is None:
                wait = deadline - time.monotonic()
                if wait <= 0:
                    timed_out_at = progress
                    break
                name, chunk = self._next(events, min(wait, 0.5))
                if name is None:
                    continue
                if not chunk:
                    open_channels.discard(name)
                    continue
                if name == "output":
                    self.output.add(chunk)
                    continue
                if name != "reply":
                    buffers[name] += chunk
                    continue
                room -= len(chunk)
                self.budget.bytes -= len(chunk)
                stopped = TOO_MUCH if room < 0 else ""
                for line in () if stopped else replies.add(chunk):
                    cost = line.count(b"{") + line.count(b"[")  # before parsing, which costs the memory
                    containers -= cost
                    self.budget.containers -= cost
                    message = _parse(line) if containers >= 0 else None
                    kind = _kind(message, progress, seen)
                    if containers < 0 or (kind == "stray" and bad_lines >= STRAY_LINES):
                        stopped = TOO_MUCH
                        break
                    if kind == "forged":
                        stopped = TAMPERED
                        break
                    if kind == "stray":
                        # forged, repeated or not JSON: only a report of reference code is kept
                        bad_lines += 1
                        if message is not None and message.get("violations"):
                            messages.append({"violations": message["violations"]})
                        continue
                    message.pop("seconds", None)  # only the grader's own clock says how long
                    messages.append(message)
                    seen.add(kind)
                    if kind == "started":  # preloads done: the submission's import begins
                        deadline = time.monotonic() + self.timeout
                    elif kind == "answer":
                        now = time.monotonic()
                        if message["event"] == "done":
                            message["seconds"] = now - sent_at  # the grader's clock, never the child's
                            if self.answered:
                                self.answered(message)
                        progress += 1
                        sent_at, deadline = now, now + self.timeout
                        outbox.put(self.requests[progress] if progress < len(self.requests) else None)
                if stopped:
                    timed_out_at = progress
                    break
        finally:
            outbox.put(None)  # no more requests: the writer closes the pipe
            if timed_out_at is not None:
                handle.terminate()  # the supervisor kills its whole tree and reports
            self._drain(events, buffers, open_channels, GRACE)
            if "status" in open_channels:
                handle.kill()
            handle.finish()
        status = _parse(bytes(buffers["status"]).strip()) or handle.status()
        return _Step(messages, status, timed_out_at, progress, bad_lines, stopped)

    @staticmethod
    def _next(events: queue.Queue, wait: float):
        try:
            return events.get(timeout=max(0.0, wait))
        except queue.Empty:
            return None, None

    def _drain(self, events: queue.Queue, buffers: dict, open_channels: set, grace: float) -> None:
        """Take what the pumps still deliver until every pipe closed, for at most ``grace``
        seconds (a pipe held open by a leftover process must not hold up grading)."""
        end = time.monotonic() + grace
        while open_channels:
            name, chunk = self._next(events, end - time.monotonic())
            if name is None:
                return
            if not chunk:
                open_channels.discard(name)
            elif name == "output":
                self.output.add(chunk)
            elif name in buffers:  # the status; replies after the loop are not read
                buffers[name] += chunk


def _feed(fd: int, outbox: queue.Queue) -> None:
    """Write each request from ``outbox`` on the request pipe as one JSON line; close the
    pipe at the first None (or when the child is gone)."""
    try:
        while (request := outbox.get()) is not None:
            data = (json.dumps(request) + "\n").encode("utf-8")
            while data:
                data = data[os.write(fd, data):]
    except OSError:
        pass
    finally:
        try:
            os.close(fd)
        except OSError:
            pass


def _pump(fd: int, name: str, events: queue.Queue) -> None:
    """Copy a pipe into the queue until end of file (an empty chunk), then close it."""
    try:
        while True:
            try:
                chunk = os.read(fd, 1 << 16)
            except OSError:
                chunk = b""
            events.put((name, chunk))
            if not chunk:
                return
    finally:
        try:
            os.close(fd)
        except OSError:
            pass


def _kind(message: dict | None, progress: int, seen: set) -> str:
    """What a reply line is to the grader now: the child's "started" or "import-failed"
    (the first of each, while importing), the "answer" it waits for ("ready" while
    importing, then "done" with the index of the request in progress, an int), "forged" (that
    answer with an index of another type), or "stray"."""
    if message is None:
        return "stray"
    event, index = message.get("event"), message.get("i")
    if progress == -1 and event in ("started", "import-failed") and event not in seen:
        return event
    if (event == "ready" and progress == -1) or (event == "done" and type(index) is int and index == progress):
        return "answer"
    if event == "done" and index == progress:  # 0.0 or True for 0 or 1: only a forgery says that
        return "forged"
    return "stray"


def _parse(line: bytes):
    """One JSON message from the child, or None. Fields the grader reads as text (an import
    error, warnings) are cleaned here: strings only, capped, one line where they are shown."""
    try:
        message = json.loads(line)
    except (ValueError, UnicodeDecodeError, RecursionError):
        return None
    if not isinstance(message, dict):
        return None
    if message.get("event") == "import-failed":
        error = message.get("error")
        message["error"] = _clean_error(error) if isinstance(error, dict) else {"type": "Error", "message": ""}
        if isinstance(error, dict):
            for key in ("offset", "text"):
                value = error.get(key)
                if key == "text" and isinstance(value, str):
                    message["error"]["text"] = _one_line(value, 200)
                elif key == "offset" and type(value) is int:
                    message["error"]["offset"] = value
    if "warnings" in message:
        warnings = message["warnings"]
        message["warnings"] = [w[:300] for w in warnings[:5] if isinstance(w, str)] if isinstance(warnings, list) else []
    return message


# -- turning a child's messages into replies ----------------------------------------------------


def outcome_of(messages: list[dict], requests: list[Request], limits: Limits,
               submission: Submission, printed: bytes, sandbox: str) -> RunOutcome:
    """The RunOutcome the grader builds from one child's reply messages, for messages made
    elsewhere (``inprocess`` plays the child for trusted code): the same decoding, checks
    and output cap as for a real child."""
    outcome = RunOutcome(replies=[Reply() for _ in requests], sandbox=sandbox)
    ready = any(message.get("event") == "ready" for message in messages)
    step = _Step(messages, {}, None, len(requests) if ready else -1, 0, "")
    _absorb(step, 0, outcome, requests, limits, submission)
    output = _Output()
    output.add(printed)
    outcome.output, outcome.output_bytes = output.text(), output.total
    return outcome


def _absorb(step: _Step, first: int, outcome: RunOutcome, requests, limits: Limits, submission):
    """Record one child's replies; return the index of the next request to run, or None."""
    ready = False
    for message in step.messages:
        violations = message.get("violations")
        if isinstance(violations, list):
            outcome.violations.extend(v for v in violations[:20] if isinstance(v, dict))
        event = message.get("event")
        if event == "ready":
            ready = True
            warnings = message.get("warnings")
            if isinstance(warnings, list) and not outcome.warnings:
                outcome.warnings = [str(w)[:300] for w in warnings[:5]]
        elif event == "import-failed" and not ready:
            info = message.get("error") if isinstance(message.get("error"), dict) else {}
            line = info.get("line") if isinstance(info.get("line"), int) else None
            _fail_all(outcome, first, messages.import_message(info, submission.place(line), limits.memory_mb), info)
            return None
        elif event == "done" and ready:
            index = message.get("i")
            if type(index) is not int or not 0 <= index < len(requests) - first:
                continue
            reply = outcome.replies[first + index]
            if reply.results or reply.failure:
                continue  # the first answer counts; a forged repeat does not
            reply.results = _decode_results(message.get("results"), requests[first + index])
            seconds = message.get("seconds")
            reply.seconds = float(seconds) if isinstance(seconds, float) else None
            if isinstance(violations, list):
                reply.violations = [v for v in violations[:20] if isinstance(v, dict)]
    if step.timed_out_at is not None:
        what = step.stopped or f"timed out after {limits.timeout:g} s"
        if step.timed_out_at < 0:
            _fail_all(outcome, first, f"{what} while importing the submission", {"type": "Timeout"})
            for reply in outcome.replies[first:]:
                reply.timed_out = reply.during_import and not step.stopped
            return None
        index = first + step.timed_out_at
        if index >= len(requests):
            outcome.events.append(f"the process did not exit after answering; {what} and was killed")
            return None
        outcome.replies[index].failure = what
        outcome.replies[index].timed_out = not step.stopped
        outcome.replies[index].seconds = None if step.stopped else limits.timeout
        outcome.events.append(f"{requests[index].answer}: {what}")
        return index + 1
    done = first + step.progress if ready else first
    if done >= len(requests):
        return None
    death = messages.death(step.status, limits.file_mb)
    if not ready:
        _fail_all(outcome, first, f"{death} while importing the submission", {"type": "Crash"})
        return None
    outcome.replies[done].failure = death
    outcome.events.append(f"{requests[done].answer}: {death}")
    return done + 1


def _fail_all(outcome: RunOutcome, first: int, message: str, info: dict) -> None:
    outcome.import_error, outcome.import_error_info = message, info
    for reply in outcome.replies[first:]:
        if not reply.results and not reply.failure:
            reply.failure, reply.during_import = message, True


def _decode_results(raw, request: Request) -> list[CaseResult]:
    expected = 1 if request.kind == "value" else len(request.cases)
    if not isinstance(raw, list) or len(raw) != expected:
        return [CaseResult(error={"type": "Protocol", "message": "the answer channel was tampered with"})] * expected
    results = []
    for item in raw:
        if isinstance(item, dict) and isinstance(item.get("error"), dict):
            results.append(CaseResult(error=_clean_error(item["error"])))
            continue
        try:
            results.append(CaseResult(value=_wire.decode(item.get("value") if isinstance(item, dict) else None)))
        except (_wire.WireError, ArithmeticError, TypeError, ValueError, KeyError, RecursionError,
                MemoryError) as error:
            results.append(CaseResult(error={"type": "BadValue", "message": _one_line(str(error), 300)}))
    return results


def _clean_error(error: dict) -> dict:
    """An error description from the child (the student's exception, or anything a forged
    reply put there): a type name, a message of one line, a line number; strings only."""
    line, kind, message = error.get("line"), error.get("type"), error.get("message")
    return {
        "type": _one_line(kind, 80) if isinstance(kind, str) and kind else "Error",
        "message": _one_line(message, 500) if isinstance(message, str) else "",
        "line": line if type(line) is int and 0 < line < 10**9 else None,
    }


def _one_line(text: str, cap: int) -> str:
    """``text`` capped, with line breaks and other control characters as visible escapes
    (``\\n``), so that a student's message cannot start a line of the grader's report."""
    text = text[:cap]
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in text)
