"""Operating-system isolation for the grader's child processes (standard library only).

The sandboxed child loads this file by path, before any student code runs, so it must not
import the quatlearn package (whose ``__init__`` pulls in the reference code). The trusted
parent imports it normally.

What a child gets, strongest first (``describe()`` says which one applies):

* **full** (Linux, run as root): resource limits, a dedicated unprivileged uid per job slot
  (it cannot raise its limits, signal the grader or read root-only files), no new privileges,
  fresh network and System V IPC namespaces where the kernel allows them, the uid's keyrings
  emptied before and after each run (``clear_keyrings``), and a child-subreaper supervisor
  that finds descendants which escaped with ``setsid`` or a double fork. Where the machine has
  them: a cgroup per submission (total memory and processes, ``create_cgroup``) and a mount
  namespace with private world-writable folders and the submissions folder hidden
  (``private_folders``); otherwise per-process caps and a sweep of the slot uid's files.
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
import time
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
    "clear_keyrings",
    "isolate_ipc",
    "isolate_network",
    "kill_pids",
    "mode",
    "prctl",
    "coverable",
    "private_folders",
    "processes_of_uid",
    "release_slot",
    "remove_files_of_uid",
    "remove_tree",
    "slot_uid",
    "uid_in_use",
    "uid_range",
]

PR_SET_PDEATHSIG = 1
PR_SET_CHILD_SUBREAPER = 36
PR_SET_NO_NEW_PRIVS = 38
CLONE_NEWNET = 0x40000000
CLONE_NEWIPC = 0x08000000
#: keyctl(2)'s system call number per machine (the C library has no wrapper for it)
_KEYCTL = {"x86_64": 250, "aarch64": 219, "riscv64": 219}
KEYCTL_CLEAR, KEY_SPEC_USER_KEYRING, KEY_SPEC_USER_SESSION_KEYRING = 7, -4, -5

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


def describe(limits: Limits, uid: int | None = None, private: tuple[str, ...] | None = None) -> str:
    """One sentence for reports: which isolation the children get, and its limits;
    ``private`` names the world-writable folders the child gets its own tmpfs for (default:
    all of them where a mount namespace can be made)."""
    current = mode()
    if current == "timeout-only":
        return (
            f"sandbox: timeout-only ({sys.platform} lacks the resource module or fork); "
            f"each check is killed after {limits.timeout:g} s, but memory, processes and "
            "files are not limited"
        )
    parts = [f"memory {limits.memory_mb} MB", f"file size {limits.file_mb} MB"]
    if current == "full":
        cgroups = cgroup_kind()
        if cgroups:
            parts = [f"memory {limits.memory_mb} MB and {limits.processes} processes in total "
                     f"(cgroup {cgroups})", f"file size {limits.file_mb} MB"]
        else:
            parts = [f"memory {limits.memory_mb} MB per process × {limits.processes} processes "
                     "(no cgroups)", f"file size {limits.file_mb} MB"]
        private = (WORLD_WRITABLE if can_mount() else ()) if private is None else private
        swept = ", ".join(f for f in WORLD_WRITABLE if f not in private)
        if not can_mount():
            files = f"no mount namespace: files it leaves in {swept} are removed after the run"
        else:
            files = (f"private {TMPFS_MB} MB tmpfs on {', '.join(private) or 'no folder'}, "
                     "submissions folder hidden")
            if swept:
                files += (f"; {swept} not covered (the interpreter or quatlearn lives there): "
                          "files it leaves there are removed after the run")
        who = f"uid {uid}" if uid is not None else "an unprivileged uid"
        return (
            f"sandbox: full (runs as {who}; limits: {', '.join(parts)}; {files}; "
            f"{limits.timeout:g} s per check; subreaper cleanup)"
        )
    cleanup = "subreaper cleanup" if _c() is not None else "process-group cleanup"
    return (
        f"sandbox: limits (not root, so the child runs as the grader's own user: for "
        f"trusted code only, it can read and write whatever that user can; limits: "
        f"{', '.join(parts)}; {limits.timeout:g} s per check; {cleanup})"
    )


#: how many uids, from BASE_UID on, the graders of one machine may lease
UID_RANGE = 512
#: the world-writable folders a submission could leave files in: each child gets private,
#: size-limited ones where it can (``private_folders``), and the grader removes whatever the
#: slot's uid owns in them after every run (``remove_files_of_uid``)
WORLD_WRITABLE = ("/tmp", "/var/tmp", "/dev/shm", "/run/lock")
def coverable(needed) -> tuple[str, ...]:
    """The world-writable folders a private tmpfs may cover: those that hold none of the
    paths ``needed`` (the interpreter, its libraries, quatlearn: the child still loads from
    them), whether a path is read as given or with its links resolved."""
    paths = {form for path in needed if path for form in (os.path.abspath(path), os.path.realpath(path))}
    out = []
    for folder in WORLD_WRITABLE:
        tops = {os.path.abspath(folder), os.path.realpath(folder)}
        if not any(path == top or path.startswith(top.rstrip(os.sep) + os.sep)
                   for path in paths for top in tops):
            out.append(folder)
    return tuple(out)


#: size of each private tmpfs (MB)
TMPFS_MB = 64
_leases: dict[int, tuple[int, int]] = {}  # slot -> (uid, fd of its flock'ed lock file)
_leases_lock = threading.Lock()


class SandboxError(RuntimeError):
    """The sandbox cannot be set up as asked (the caller turns it into a GradingError)."""


def uid_range() -> range:
    """The uids the grader may lease: ``QUATLEARN_SANDBOX_UIDS=first-last`` (inclusive), else
    ``QUATLEARN_SANDBOX_UID`` (first) and the UID_RANGE uids from there, else from BASE_UID."""
    spec = os.environ.get("QUATLEARN_SANDBOX_UIDS", "").strip()
    if spec:
        first, sep, last = spec.partition("-")
        try:
            first_uid, last_uid = int(first), int(last if sep else first)
        except ValueError:
            first_uid = last_uid = -1
        if not 0 < first_uid <= last_uid < 2**32 - 1:
            raise SandboxError(f"QUATLEARN_SANDBOX_UIDS={spec!r} is not a range of uids "
                               "FIRST-LAST such as 64100-64611")
        return range(first_uid, last_uid + 1)
    base = int(os.environ.get("QUATLEARN_SANDBOX_UID", BASE_UID))
    return range(base, base + UID_RANGE)


def uid_in_use(uid: int) -> str:
    """Why ``uid`` is not free for the sandbox ("" when it is): an account or a group of
    that number (NSS), a running process, or a file it owns at the top of a world-writable
    folder (a cheap check)."""
    import grp
    import pwd

    try:
        return f"it is the uid of account {pwd.getpwuid(uid).pw_name!r}"
    except KeyError:
        pass
    try:
        return f"it is the gid of group {grp.getgrgid(uid).gr_name!r}"
    except KeyError:
        pass
    if processes_of_uid(uid):
        return "processes run under it"
    for folder in WORLD_WRITABLE:
        try:
            with os.scandir(folder) as entries:
                for entry in entries:
                    try:
                        if entry.stat(follow_symlinks=False).st_uid == uid:
                            return f"it owns {entry.path}"
                    except OSError:
                        continue
        except OSError:
            continue
    return ""


def slot_uid(slot: int) -> int:
    """The dedicated uid of job slot ``slot`` of this grader process (only used as root).

    The uid is leased with an ``flock`` on ``<tmp>/quatlearn-sandbox-uids/<uid>`` (a
    root-only folder), held until this process exits, so that graders running at the same
    time on one machine (two courses, parallel CI jobs) never share a uid — and so never
    kill each other's children. Only a uid nobody uses is leased (``uid_in_use``: no
    account or group, no process, no file in a world-writable folder), so that the grader
    never kills a service's processes or hands a student somebody's files; the range is
    ``uid_range()``. SandboxError when none is free.
    """
    with _leases_lock:
        if slot in _leases:
            return _leases[slot][0]
        taken = {uid for uid, _ in _leases.values()}
        uids = uid_range()
        folder = _lock_folder()
        reasons: dict[str, int] = {}
        for uid in uids:
            if uid in taken:
                continue
            fd = os.open(os.path.join(folder, str(uid)), os.O_RDWR | os.O_CREAT, 0o600)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                os.close(fd)
                reasons["leased by another grader"] = reasons.get("leased by another grader", 0) + 1
                continue
            reason = uid_in_use(uid)
            if reason:
                os.close(fd)
                kind = ("an account or group" if reason.startswith("it is the") else
                        "running processes" if reason.startswith("processes") else
                        "files in world-writable folders")
                reasons[kind] = reasons.get(kind, 0) + 1
                continue
            _leases[slot] = (uid, fd)
            return uid
    why = "; ".join(f"{count}: {reason}" for reason, count in reasons.items()) or "all leased"
    raise SandboxError(
        f"no free sandbox uid in {uids.start}-{uids.stop - 1} ({why}); set "
        "QUATLEARN_SANDBOX_UIDS=FIRST-LAST to a range of uids that no account, group, process "
        "or file uses (for example 200000-200511)")


def release_slot(slot: int) -> None:
    """Give up the lease of ``slot`` (its uid may then go to another grader)."""
    with _leases_lock:
        lease = _leases.pop(slot, None)
    if lease is not None:
        os.close(lease[1])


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


def isolate_ipc() -> bool:
    """Move into a new System V IPC namespace (needs root; best effort): the shared memory
    segments, message queues and semaphores made in it die with its last process instead of
    staying in the kernel (holding RAM) for whoever next runs under the same uid."""
    libc = _c()
    return libc is not None and libc.unshare(CLONE_NEWIPC) == 0


def clear_keyrings() -> None:
    """Empty the user keyrings of this process's uid: kernel objects that outlive its
    processes, so a key one run leaves would reach the next run under the uid."""
    libc, number = _c(), _KEYCTL.get(os.uname().machine) if hasattr(os, "uname") else None
    if libc is not None and number is not None:
        for keyring in (KEY_SPEC_USER_KEYRING, KEY_SPEC_USER_SESSION_KEYRING):
            libc.syscall(number, KEYCTL_CLEAR, keyring)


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


# -- totals per submission: cgroups ---------------------------------------------------------

_CGROUP_ROOT = "/sys/fs/cgroup"


def _own_cgroups() -> dict[str, str]:
    """controller (or "" for the v2 hierarchy) -> this process's cgroup path."""
    found = {}
    try:
        with open("/proc/self/cgroup", encoding="utf-8") as handle:
            for line in handle:
                _, controllers, path = line.rstrip("\n").split(":", 2)
                for name in controllers.split(",") if controllers else [""]:
                    found[name] = path
    except (OSError, ValueError):
        pass
    return found


def _cgroup_parents() -> tuple[str, list[str]] | None:
    """("v1" | "v2", the folders under which a run's cgroups go): a ``quatlearn`` folder
    below this process's own cgroup (so every limit on the grader still applies), for the
    memory and pids controllers; None where they are missing or not writable."""
    own = _own_cgroups()
    v1 = [os.path.join(_CGROUP_ROOT, name) for name in ("memory", "pids")]
    if all(os.path.isfile(os.path.join(folder, "cgroup.procs")) for folder in v1) and \
            "memory" in own and "pids" in own:
        parents = [os.path.join(folder, own[name].lstrip("/"), "quatlearn")
                   for folder, name in zip(v1, ("memory", "pids"))]
        if all(os.access(os.path.dirname(parent), os.W_OK) for parent in parents):
            return "v1", parents
    here = os.path.join(_CGROUP_ROOT, own.get("", "/").lstrip("/"))
    try:
        with open(os.path.join(here, "cgroup.subtree_control"), encoding="utf-8") as handle:
            enabled = handle.read().split()
    except OSError:
        return None
    if {"memory", "pids"} <= set(enabled) and os.access(here, os.W_OK):
        return "v2", [os.path.join(here, "quatlearn")]
    return None


def cgroup_kind() -> str | None:
    """Which cgroups give a submission total limits here: "v1", "v2" or None."""
    found = _cgroup_parents() if is_root() else None
    return found[0] if found else None


def _write(path: str, text: str) -> None:
    with open(path, "w", encoding="ascii") as handle:
        handle.write(text)


def create_cgroup(name: str, limits: Limits) -> list[str]:
    """Make the cgroup(s) of one submission, with its total memory (``limits.memory_mb``,
    swap included) and process count (``limits.processes``); [] where cgroups are not
    available. The caller removes them with ``remove_cgroup``."""
    found = _cgroup_parents() if is_root() else None
    if found is None:
        return []
    kind, parents = found
    memory, created = str(limits.memory_mb * 1024 * 1024), []
    try:
        for parent in parents:
            for _ in range(5):  # another grader may remove an empty parent meanwhile
                os.makedirs(parent, mode=0o755, exist_ok=True)
                if kind == "v2":
                    _write(os.path.join(parent, "cgroup.subtree_control"), "+memory +pids")
                try:
                    os.mkdir(os.path.join(parent, name), 0o755)
                    break
                except FileNotFoundError:
                    continue
            folder = os.path.join(parent, name)
            created.append(folder)
            files = set(os.listdir(folder))
            for file, value in (("memory.limit_in_bytes", memory), ("memory.memsw.limit_in_bytes", memory),
                                ("memory.max", memory), ("memory.swap.max", "0"),
                                ("pids.max", str(limits.processes))):
                if file in files:
                    _write(os.path.join(folder, file), value)
    except OSError:
        remove_cgroup(created)
        return []
    return created


def join_cgroup(folders: list[str]) -> None:
    """Move this process into ``folders`` (done by the worker before it drops privileges)."""
    for folder in folders:
        _write(os.path.join(folder, "cgroup.procs"), str(os.getpid()))


def cgroup_pids(folders: list[str]) -> list[int]:
    pids = set()
    for folder in folders:
        try:
            with open(os.path.join(folder, "cgroup.procs"), encoding="ascii") as handle:
                pids.update(int(line) for line in handle if line.strip())
        except (OSError, ValueError):
            continue
    return sorted(pids)


def remove_cgroup(folders: list[str]) -> None:
    """Kill what is left in ``folders`` and remove them (and their parent once empty)."""
    for folder in folders:
        for _ in range(200):
            left = cgroup_pids([folder])
            if not left:
                break
            kill_pids(left)
            time.sleep(0.005)
        for path in (folder, os.path.dirname(folder)):
            try:
                os.rmdir(path)
            except OSError:
                break


# -- private folders: a mount namespace -----------------------------------------------------

CLONE_NEWNS = 0x00020000
MS_RDONLY, MS_NOSUID, MS_NODEV, MS_REC, MS_PRIVATE = 1, 2, 4, 1 << 14, 1 << 18


def can_mount() -> bool:
    """Whether this process may make a mount namespace (root with CAP_SYS_ADMIN)."""
    if not is_root() or _c() is None:
        return False
    try:
        with open("/proc/self/status", encoding="ascii") as handle:
            caps = next(line for line in handle if line.startswith("CapEff:"))
        return bool(int(caps.split()[1], 16) & (1 << 21))
    except (OSError, StopIteration, ValueError):
        return False


def _mount(source: str, target: str, kind: str | None, flags: int, data: str | None) -> None:
    libc = _c()
    if libc.mount(source.encode(), target.encode(), kind.encode() if kind else None, flags,
                  data.encode() if data else None) != 0:
        error = ctypes.get_errno()
        raise OSError(error, f"mount {target}: {os.strerror(error)}")


def private_folders(scratch: str, uid: int, hide: list[str] = (), folders=WORLD_WRITABLE) -> bool:
    """In a new mount namespace (this process and its descendants only), put an empty,
    size-limited tmpfs (TMPFS_MB, counted in the memory cgroup) on each of ``folders`` (see
    ``coverable``) and a read-only empty one on each folder of ``hide``, then recreate
    ``scratch`` (a flat folder, owned by ``uid``) inside them if they covered it. Needs root;
    False (nothing changed) where the kernel refuses a namespace."""
    libc = _c()
    if libc is None or libc.unshare(CLONE_NEWNS) != 0:
        return False
    _mount("none", "/", None, MS_REC | MS_PRIVATE, None)  # nothing propagates back out
    files = {}
    for entry in os.scandir(scratch):
        if entry.is_file(follow_symlinks=False):
            with open(entry.path, "rb") as handle:
                files[entry.name] = handle.read()
    for folder in hide:
        if os.path.isdir(folder) and not os.path.islink(folder):
            _mount("quatlearn-hidden", folder, "tmpfs", MS_RDONLY | MS_NOSUID | MS_NODEV, "size=4k,mode=0755")
    for folder in folders:
        if os.path.isdir(folder) and not os.path.islink(folder):
            _mount("quatlearn-tmp", folder, "tmpfs", MS_NOSUID | MS_NODEV,
                   f"size={TMPFS_MB}m,mode=1777")
    if not os.path.isdir(scratch):
        os.makedirs(scratch, mode=0o700)
        os.chown(scratch, uid, uid)
        for name, data in files.items():
            path = os.path.join(scratch, name)
            with open(path, "wb") as handle:
                handle.write(data)
            os.chown(path, uid, uid)
    return True


#: how a folder is opened by the sweep: never through a link, never as a controlling tty
_FOLDER_FLAGS = os.O_RDONLY | getattr(os, "O_DIRECTORY", 0) | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NOCTTY", 0)


def _enterable(info: os.stat_result, uid: int) -> bool:
    """Whether ``uid`` (with its own gid and no groups, as the child runs) could have entered
    a folder with ``info``: it owns it, or the folder lets others (or its group) search it.
    Below a folder it could not enter it can have left nothing."""
    mode = info.st_mode
    return (info.st_uid == uid or bool(mode & stat.S_IXOTH)
            or (info.st_gid == uid and bool(mode & stat.S_IXGRP)))


def _same(a: os.stat_result, b: os.stat_result) -> bool:
    return (a.st_dev, a.st_ino) == (b.st_dev, b.st_ino)


def remove_files_of_uid(uid: int, folders=WORLD_WRITABLE) -> int:
    """Remove every file, link and (emptied) folder owned by ``uid`` in ``folders``; return how
    many were removed. Run it once no process of ``uid`` is left, so nothing it owns changes
    under the walk. Only folders ``uid`` could have entered are looked into
    (:func:`_enterable`), so a large ``/tmp`` full of other users' private folders costs little."""
    def owned(info):
        return info.st_uid == uid

    return sum(_sweep(top, owned, lambda info: _enterable(info, uid)) for top in folders)


def remove_tree(folder: str) -> None:
    """Remove ``folder`` and everything in it, however deep (``shutil.rmtree`` recurses and
    stops with RecursionError about a thousand folders down); errors are ignored."""
    def everything(info):
        return True

    _sweep(folder, everything, everything)
    try:
        os.rmdir(folder)
    except OSError:
        pass


def _sweep(folder: str, remove, enter) -> int:
    """Remove what ``remove(stat)`` selects below ``folder``, looking into the sub-folders
    ``enter(stat)`` selects; return how many entries were removed (none if ``folder`` is a
    link or missing). The walk never follows a link and stays on ``folder``'s file system.
    It is a loop, not a recursion, and holds one folder open at a time (it climbs back
    through ``..``, checking it reaches the folder it left), so a tree nested thousands deep
    is removed too."""
    try:
        fd = os.open(folder, _FOLDER_FLAGS)
    except OSError:
        return 0
    removed = 0
    try:
        top = os.fstat(fd)
        stack = [(top, "", os.listdir(fd))]  # (a folder, its name in its parent, names left)
        while stack:
            names = stack[-1][2]
            if names:
                name = names.pop()
                try:
                    info = os.stat(name, dir_fd=fd, follow_symlinks=False)
                except OSError:
                    continue
                if not stat.S_ISDIR(info.st_mode):
                    if remove(info):
                        removed += _removed(os.unlink, name, fd)
                elif info.st_dev == top.st_dev and enter(info):
                    entered = _enter(fd, name, info)
                    if entered is not None:
                        os.close(fd)
                        fd, entries = entered
                        stack.append((info, name, entries))
                continue
            done, name, _ = stack.pop()
            if not stack:
                break
            parent = os.open("..", _FOLDER_FLAGS, dir_fd=fd)
            os.close(fd)
            fd = parent
            if not _same(os.fstat(fd), stack[-1][0]):  # moved under the walk: stop here
                break
            if remove(done):
                removed += _removed(os.rmdir, name, fd)
    except OSError:  # the folder cannot be listed, or its parent reopened: stop there
        pass
    finally:
        os.close(fd)
    return removed


def _enter(fd: int, name: str, info: os.stat_result) -> tuple[int, list[str]] | None:
    """The open sub-folder ``name`` of folder ``fd`` and its entries, if it is still the
    folder ``info`` describes and can be listed; else None."""
    try:
        child = os.open(name, _FOLDER_FLAGS, dir_fd=fd)
    except OSError:
        return None
    try:
        if _same(os.fstat(child), info):
            return child, os.listdir(child)
    except OSError:
        pass
    os.close(child)
    return None


def _removed(remove, name: str, fd: int) -> int:
    """1 once ``remove(name)`` relative to folder ``fd`` succeeded, 0 where it could not."""
    try:
        remove(name, dir_fd=fd)
    except OSError:
        return 0
    return 1
