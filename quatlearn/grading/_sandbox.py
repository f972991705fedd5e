"""Operating-system isolation for the grader's child processes (standard library only).

The sandboxed child loads this file by path, before any student code runs, so it must not
import the quatlearn package (whose ``__init__`` pulls in the reference code). The trusted
parent imports it normally.

What a child gets, strongest first (``describe()`` says which one applies):

* **full** (Linux, run as root): resource limits, a dedicated unprivileged uid per job slot
  (it cannot raise its limits, signal the grader or read root-only files), no new privileges,
  a fresh network namespace where the kernel allows it, and a child-subreaper supervisor that
  finds descendants which escaped with ``setsid`` or a double fork.
* **limits** (Linux or macOS, not root): resource limits and, on Linux, the subreaper; the
  child runs as the same user as the grader.
* **timeout-only** (no ``resource`` module, e.g. Windows): a wall-clock kill and nothing else.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import signal
import stat
import sys
import tempfile
import threading
from dataclasses import dataclass

try:
    import fcntl
    import resource
except ImportError:  # Windows
    fcntl = resource = None

__all__ = [
    "Limits",
    "apply_limits",
    "become_subreaper",
    "descendants",
    "describe",
    "die_with_parent",
    "drop_privileges",
    "isolate_network",
    "kill_pids",
    "mode",
    "prctl",
    "processes_of_uid",
    "slot_uid",
]

PR_SET_PDEATHSIG = 1
PR_SET_CHILD_SUBREAPER = 36
PR_SET_NO_NEW_PRIVS = 38
CLONE_NEWNET = 0x40000000

#: first uid the grader's job slots lease (see ``slot_uid``); override with
#: ``QUATLEARN_SANDBOX_UID``. Below 65534 so that it is mapped in the usual container userns.
BASE_UID = 64100

_libc = None


@dataclass(frozen=True)
class Limits:
    """Per-child limits. ``memory_mb`` caps the address space (RLIMIT_AS)."""

    memory_mb: int = 2048
    cpu_seconds: int = 60
    processes: int = 64
    file_mb: int = 16
    timeout: float = 3.0


def _c():
    global _libc
    if _libc is None and sys.platform.startswith("linux"):
        name = ctypes.util.find_library("c") or "libc.so.6"
        try:
            _libc = ctypes.CDLL(name, use_errno=True)
        except OSError:
            _libc = False
    return _libc or None


def is_root() -> bool:
    return hasattr(os, "geteuid") and os.geteuid() == 0


def mode() -> str:
    """``full``, ``limits`` or ``timeout-only`` (see the module docstring)."""
    if resource is None or not hasattr(os, "fork"):
        return "timeout-only"
    if is_root() and _c() is not None:
        return "full"
    return "limits"


def describe(limits: Limits, uid: int | None = None) -> str:
    """One sentence for reports: which isolation the children get, and its limits."""
    current = mode()
    if current == "timeout-only":
        return (
            f"sandbox: timeout-only ({sys.platform} lacks the resource module or fork); "
            f"each check is killed after {limits.timeout:g} s, but memory, processes and "
            "files are not limited"
        )
    parts = [f"memory {limits.memory_mb} MB", f"file size {limits.file_mb} MB"]
    if current == "full":
        parts.append(f"{limits.processes} processes")
        who = f"uid {uid}" if uid is not None else "an unprivileged uid"
        return (
            f"sandbox: full (runs as {who}; limits: {', '.join(parts)}; "
            f"{limits.timeout:g} s per check; subreaper cleanup)"
        )
    cleanup = "subreaper cleanup" if _c() is not None else "process-group cleanup"
    return (
        f"sandbox: limits (not root, so the child runs as the grader's own user; limits: "
        f"{', '.join(parts)}; {limits.timeout:g} s per check; {cleanup})"
    )


#: how many uids, from BASE_UID on, the graders of one machine may lease
UID_RANGE = 512
_leases: dict[int, tuple[int, int]] = {}  # slot -> (uid, fd of its flock'ed lock file)
_leases_lock = threading.Lock()


def slot_uid(slot: int) -> int:
    """The dedicated uid of job slot ``slot`` of this grader process (only used as root).

    The uid is leased with an ``flock`` on ``<tmp>/quatlearn-sandbox-uids/<uid>`` (a
    root-only folder), held until this process exits, so that graders running at the same
    time on one machine (two courses, parallel CI jobs) never share a uid — and so never
    kill each other's children. Processes left running under a newly leased uid (by a
    grader that crashed) are killed first.
    """
    with _leases_lock:
        if slot in _leases:
            return _leases[slot][0]
        taken = {uid for uid, _ in _leases.values()}
        base = int(os.environ.get("QUATLEARN_SANDBOX_UID", BASE_UID))
        folder = _lock_folder()
        for uid in range(base, base + UID_RANGE):
            if uid in taken:
                continue
            fd = os.open(os.path.join(folder, str(uid)), os.O_RDWR | os.O_CREAT, 0o600)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                os.close(fd)
                continue
            kill_pids(processes_of_uid(uid))
            _leases[slot] = (uid, fd)
            return uid
    raise RuntimeError(f"no free sandbox uid in {base}…{base + UID_RANGE - 1}")


def _lock_folder() -> str:
    folder = os.path.join(tempfile.gettempdir(), f"quatlearn-sandbox-uids-{os.geteuid()}")
    os.makedirs(folder, mode=0o700, exist_ok=True)
    info = os.lstat(folder)
    if not stat.S_ISDIR(info.st_mode) or info.st_uid != os.geteuid() or info.st_mode & 0o077:
        raise RuntimeError(f"{folder} must be a folder of user {os.geteuid()} with mode 0700")
    return folder


def prctl(option: int, arg: int) -> bool:
    """Call prctl(2); False where it is unavailable or refused."""
    libc = _c()
    if libc is None:
        return False
    return libc.prctl(option, arg, 0, 0, 0) == 0


def become_subreaper() -> bool:
    """Orphaned descendants get re-parented to this process instead of init."""
    return prctl(PR_SET_CHILD_SUBREAPER, 1)


def die_with_parent() -> bool:
    """Receive SIGKILL when the parent process exits (Linux)."""
    return _c() is not None and prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


def isolate_network() -> bool:
    """Move into a new, empty network namespace (needs root; best effort)."""
    libc = _c()
    return libc is not None and libc.unshare(CLONE_NEWNET) == 0


def apply_limits(limits: Limits, *, processes: bool) -> None:
    """Set hard and soft limits on memory, CPU time, file size and (optionally) processes."""
    if resource is None:
        return
    mb = 1024 * 1024
    wanted = [
        (resource.RLIMIT_AS, limits.memory_mb * mb),
        (resource.RLIMIT_CPU, limits.cpu_seconds),
        (resource.RLIMIT_FSIZE, limits.file_mb * mb),
        (resource.RLIMIT_CORE, 0),
    ]
    if processes:
        wanted.append((resource.RLIMIT_NPROC, limits.processes))
    for which, value in wanted:
        _, hard = resource.getrlimit(which)
        if hard != resource.RLIM_INFINITY:
            value = min(value, hard)
        try:
            resource.setrlimit(which, (value, value))
        except (ValueError, OSError):
            pass  # macOS refuses some RLIMIT_AS values; the other limits still apply


def drop_privileges(uid: int, gid: int) -> None:
    """Become ``uid``/``gid`` for good, with no supplementary groups and no new privileges."""
    prctl(PR_SET_NO_NEW_PRIVS, 1)
    os.setgroups([])
    os.setresgid(gid, gid, gid)
    os.setresuid(uid, uid, uid)
    try:
        os.setuid(0)
    except PermissionError:
        return
    raise RuntimeError("dropping privileges failed: the child could become root again")


def _parents() -> dict[int, int]:
    """pid -> ppid for every process in /proc."""
    found = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", "rb") as handle:
                stat = handle.read()
        except OSError:
            continue
        fields = stat[stat.rfind(b")") + 2 :].split()
        found[int(entry)] = int(fields[1])
    return found


def descendants(pid: int) -> list[int]:
    """Every process below ``pid`` in the process tree (Linux /proc; [] elsewhere)."""
    if not os.path.isdir("/proc"):
        return []
    children: dict[int, list[int]] = {}
    for child, parent in _parents().items():
        children.setdefault(parent, []).append(child)
    out, todo = [], list(children.get(pid, ()))
    while todo:
        current = todo.pop()
        out.append(current)
        todo.extend(children.get(current, ()))
    return out


def processes_of_uid(uid: int) -> list[int]:
    """Every process whose real uid is ``uid`` (Linux /proc; [] elsewhere)."""
    if not os.path.isdir("/proc"):
        return []
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            if os.stat(f"/proc/{entry}").st_uid == uid:
                found.append(int(entry))
        except OSError:
            continue
    return found


def kill_pids(pids: list[int]) -> int:
    """SIGKILL each pid that still exists; return how many were signalled."""
    killed = 0
    for pid in pids:
        try:
            os.kill(pid, getattr(signal, "SIGKILL", signal.SIGTERM))
            killed += 1
        except (ProcessLookupError, PermissionError):
            continue
    return killed
