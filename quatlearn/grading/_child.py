"""The sandboxed child program: a trusted supervisor, and the worker that runs student code.

The grader starts this file as a script, ``python -I _child.py CONFIG STATUS_FD REPLY_FD REQUEST_FD``
(or as a zygote that forks a supervisor per run, ``_child.py --zygote SOCKET PRELOAD``, see
``_spawn``); it is never imported, and it never imports the quatlearn package (only its sibling modules
``_sandbox``, ``_wire``, ``exprtree`` and ``_guard``, loaded by path), so that quatlearn's reference code
is not sitting in the student's ``sys.modules``.

Supervisor (this process, still trusted): reads the JSON config file (limits and paths, no
requests and nothing secret), makes itself a child
subreaper, forks the worker, waits for it, then kills every descendant that is left —
including ones that escaped with ``setsid`` or a double fork, which the subreaper gets back
— and writes one JSON status line (exit code or signal) on STATUS_FD, which the worker
cannot reach.

Worker: moves to its own process group, applies the resource limits, takes network and IPC
namespaces of its own, drops to the slot's uid (emptying the uid's keyrings), installs the
import guard, then compiles and executes the submission, and then reads
the requests from REQUEST_FD one JSON line at a time, answering each on REPLY_FD before it reads
the next: the grader sends a request only after the previous one was answered, so at any
moment the student's code has seen no request after the one it is answering (hidden inputs
included). One JSON line per event::

    {"event": "ready", "warnings": [...], "violations": [...]}
    {"event": "import-failed", "error": {...}, "violations": [...]}
    {"event": "done", "i": 0, "results": [{"value": ...} | {"error": {...}}, ...], "violations": [...]}
"""

from __future__ import annotations

import builtins
import importlib.util
import json
import os
import signal
import sys
import time
import traceback
import types

HERE = os.path.dirname(os.path.abspath(__file__))


def _load(name: str):
    spec = importlib.util.spec_from_file_location(
        f"_quatlearn_grading_{name}", os.path.join(HERE, f"{name}.py")
    )
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


#: the import guard and audit hook (``_guard``), loaded while this process is still trusted
guard = _load("_guard")


# -- supervisor -----------------------------------------------------------------------------


def main(argv: list[str]) -> int:
    sandbox = _load("_sandbox")
    wire = _load("_wire")
    if argv[1] == "--zygote":
        return _zygote(int(argv[2]), json.loads(argv[3]), sandbox, wire)
    config = _config(argv[1])
    if argv[2] == "-":  # no fork (Windows): this process is the worker, replying on stdout
        reply = os.fdopen(os.dup(1), "w", buffering=1, encoding="utf-8")
        os.dup2(2, 1)
        requests = os.dup(0)  # requests come on stdin, which the worker points at devnull
        _exit_like_python(_run_worker(config, reply, sandbox, wire, requests))
    return _supervise_run(config, int(argv[2]), int(argv[3]), int(argv[4]), sandbox, wire)


def _config(path: str) -> dict:
    with open(path, encoding="utf-8") as handle:
        return json.load(handle)


def _supervise_run(config: dict, status_fd: int, reply_fd: int, request_fd: int, sandbox, wire) -> int:
    """Fork the worker, wait for it, kill what it left behind, report on ``status_fd``."""
    sandbox.die_with_parent()
    subreaper = sandbox.become_subreaper()
    pid = os.fork()
    if pid == 0:
        os.close(status_fd)
        _confine(config, sandbox)
        reply = os.fdopen(reply_fd, "w", buffering=1, encoding="utf-8")
        _exit_like_python(_run_worker(config, reply, sandbox, wire, request_fd))
    os.close(reply_fd)
    os.close(request_fd)
    status = _supervise(pid, config, sandbox)
    status["subreaper"] = subreaper
    with os.fdopen(status_fd, "w", encoding="utf-8") as out:
        out.write(json.dumps(status) + "\n")
    return 0


def _confine(config: dict, sandbox) -> None:
    """In the worker, as root, before anything else: join the submission's cgroup (its
    total memory and processes), then take private, size-limited world-writable folders and
    hide the submissions folder (a mount namespace). A step that fails ends the worker
    (exit 70, the grader's own error) rather than run it with less than it was promised."""
    uid = config.get("uid")
    if uid is None:
        return
    try:
        sandbox.join_cgroup(config.get("cgroups") or [])
        if config.get("namespace") and not sandbox.private_folders(
                config["scratch"], uid, config.get("hide") or [], config.get("private_folders") or []):
            raise RuntimeError("the kernel refused a mount namespace for the child")
    except BaseException:  # noqa: BLE001 — reported as the grader's internal error
        traceback.print_exc()
        os._exit(70)


def _zygote(socket_fd: int, preload: list[str], sandbox, wire) -> int:
    """Import the libraries once, then fork one supervisor per request on the socket.

    Requests are datagrams: ``{"config": PATH}`` with the status, reply and output pipes
    and the request pipe's read end attached (SCM_RIGHTS), answered with ``{"pid": N}``; ``{"release": N}`` reaps a
    finished supervisor. The zygote exits when the grader closes the socket.
    """
    import socket

    channel = socket.socket(fileno=socket_fd)
    _preload(STDLIB + tuple(preload))
    channel.send(b'{"ready": true}')
    while True:
        try:
            data, fds, _, _ = socket.recv_fds(channel, 1 << 12, 4)
        except OSError:
            return 0
        if not data:
            return 0
        request = json.loads(data)
        if "release" in request:
            try:
                os.waitpid(int(request["release"]), 0)
            except ChildProcessError:
                pass
            continue
        pid = os.fork()
        if pid == 0:
            channel.close()
            os.setsid()
            status_fd, reply_fd, out_fd, request_fd = fds
            os.dup2(out_fd, 1)
            os.dup2(out_fd, 2)
            os.close(out_fd)
            code = 70
            try:
                code = _supervise_run(_config(request["config"]), status_fd, reply_fd, request_fd,
                                      sandbox, wire)
            finally:
                os._exit(code)
        for fd in fds:
            os.close(fd)
        channel.send(json.dumps({"pid": pid}).encode())


def _run_worker(config: dict, reply, sandbox, wire, request_fd: int) -> int:
    """The worker's exit code; 70 (reported by the grader as its own internal error) if the
    runner itself broke."""
    try:
        return _worker(config, reply, sandbox, wire, request_fd)
    except BaseException:  # noqa: BLE001 — our bug, or the student broke the runner
        traceback.print_exc()
        return 70


def _exit_like_python(code: int) -> None:
    """Run atexit hooks and flush output as a normal exit would, then leave at once."""
    import atexit

    try:
        atexit._run_exitfuncs()
    except BaseException:  # noqa: BLE001, S110 — a failing hook must not stop the exit
        pass
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except BaseException:  # noqa: BLE001, S110 — the student may have closed it
            pass
    os._exit(code)


def _supervise(pid: int, config: dict, sandbox) -> dict:
    def stop(signum, frame):  # the grader's wall-clock kill
        try:
            os.killpg(pid, signal.SIGKILL)
        except OSError:
            pass

    signal.signal(signal.SIGTERM, stop)
    while True:
        try:
            _, raw = os.waitpid(pid, 0)
            break
        except InterruptedError:
            continue
        except ChildProcessError:
            raw = 0
            break
    status = {"code": os.WEXITSTATUS(raw) if os.WIFEXITED(raw) else None,
              "signal": os.WTERMSIG(raw) if os.WIFSIGNALED(raw) else None}
    status["descendants_killed"] = _kill_leftovers(config.get("uid"), sandbox)
    return status


def _kill_leftovers(uid, sandbox) -> int:
    """Kill everything the worker left behind; return how many processes were signalled."""
    killed = 0
    if uid is not None:  # one kill(-1) as the slot's uid reaches every process it owns
        helper = os.fork()
        if helper == 0:
            try:
                os.setresuid(uid, uid, uid)
                os.kill(-1, signal.SIGKILL)
                sandbox.clear_keyrings()
            finally:
                os._exit(0)
        os.waitpid(helper, 0)
    for _ in range(200):
        left = sandbox.descendants(os.getpid())
        if uid is not None:
            left += [p for p in sandbox.processes_of_uid(uid) if p not in left]
        _reap()
        left = [p for p in left if _alive(p)]
        if not left:
            break
        killed += sandbox.kill_pids(left)
        time.sleep(0.005)
    _reap()
    return killed


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat", "rb") as handle:
            return handle.read().rsplit(b")", 1)[1].split()[0] != b"Z"
    except OSError:
        return False


def _reap() -> None:
    while True:
        try:
            pid, _ = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            return


# -- worker ---------------------------------------------------------------------------------


#: standard-library modules loaded before privileges are dropped, for the libraries' own lazy
#: imports where the interpreter's files are not readable by the sandbox uid; a submission
#: itself may import only its set's list (see _guard.Guard), which the child also loads up front
STDLIB = (
    "abc", "array", "atexit", "bisect", "cmath", "collections", "contextlib", "copy",
    "dataclasses", "decimal", "enum", "fractions", "functools", "heapq", "inspect", "itertools",
    "json", "math", "numbers", "operator", "random", "re", "signal", "statistics", "string",
    "struct", "subprocess", "sysconfig", "textwrap", "threading", "time", "traceback", "typing",
    "warnings",
)


def _preload(names) -> None:
    for name in names:
        try:
            importlib.import_module(name)
        except Exception:  # noqa: BLE001, S112 — a missing library is the student's error later
            continue


def _worker(config: dict, reply, sandbox, wire, request_fd: int) -> int:
    if hasattr(os, "setpgid"):
        os.setpgid(0, 0)
    sandbox.die_with_parent()
    limits = sandbox.Limits(**config["limits"])
    uid = config.get("uid")
    _preload(STDLIB + tuple(config.get("preload", ())))
    import sysconfig

    python_paths = [sysconfig.get_paths()[key] for key in ("stdlib", "purelib")]
    if uid is not None:
        if config.get("isolate_network", True):
            sandbox.isolate_network()
        sandbox.isolate_ipc()
        sandbox.apply_limits(limits, processes=True)
        sandbox.drop_privileges(uid, uid)
        sandbox.clear_keyrings()  # what an earlier run under this uid left, if it outlived a grader
    elif config.get("apply_limits", True):
        sandbox.apply_limits(limits, processes=False)
    os.chdir(config["scratch"])
    os.environ.clear()
    os.environ.update(config["env"])
    devnull = os.open(os.devnull, os.O_RDONLY)
    os.dup2(devnull, 0)
    os.close(devnull)
    sys.argv = [config["path"]]
    requests = os.fdopen(request_fd, "rb")
    return Runner(config, reply, wire, python_paths, requests).run()


class Runner:
    """Imports the submission and answers the requests, one reply line per request."""

    def __init__(self, config: dict, reply, wire, python_paths: list[str], requests=None):
        self.config, self.reply, self.wire = config, reply, wire
        #: the request pipe (binary): one JSON line per request, sent by the
        #: grader only once the previous one is answered; end of file: no more requests
        self.requests = requests
        self.python_paths = python_paths
        self.path = config["path"]
        self.guard = guard.Guard(config.get("allow", []), config.get("forbid", []), config.get("imports"),
                                 config.get("helpers", []), config.get("scratch", ""))
        self.fields_of = tuple(config.get("allow", []))
        self.watch = guard.Watch(self.guard)

    def send(self, message: dict, answer: str | None = None) -> None:
        """One reply line, with the violations seen since the last one; those of reference
        code name the answer being computed (``answer``; none while importing: all answers)."""
        if builtins.__import__ is not self.guard or sys.meta_path[:1] != [self.guard]:
            self.guard.record("the import guard", None, "removes")
            builtins.__import__ = self.guard
            sys.meta_path[:] = [self.guard, *(f for f in sys.meta_path if f is not self.guard)]
        for violation in self.guard.violations:
            if violation.get("kind") == "reference" and answer is not None:
                violation["answer"] = answer
        message["violations"] = self.guard.violations
        self.guard.violations = []
        self.reply.write(json.dumps(message) + "\n")
        self.reply.flush()

    def run(self) -> int:
        # helper modules next to the submission are importable, as from the student's folder
        sys.path.insert(0, self.config["scratch"])
        builtins.__import__ = self.guard
        sys.meta_path.insert(0, self.guard)
        sys.addaudithook(self.watch)
        self.watch.armed = True
        module = types.ModuleType("submission")
        module.__file__ = self.path
        sys.modules["submission"] = module
        self.send({"event": "started"})  # the import's own time limit starts now
        try:
            with open(self.path, encoding="utf-8") as handle:
                source = handle.read()
            code = compile(source, self.path, "exec", dont_inherit=True)
        except SyntaxError as error:
            self.send({"event": "import-failed", "error": self.wire.describe_syntax_error(error)})
            return 0
        try:
            exec(code, module.__dict__)  # noqa: S102 — running the submission is this process's job
        except BaseException as error:  # noqa: BLE001 — everything the student raised
            self.send({"event": "import-failed", "error": self.describe(error)})
            return 0
        self.send({"event": "ready", "warnings": _unreadable(self.python_paths)})
        index = 0
        while (request := self.next_request()) is not None:
            self.send({"event": "done", "i": index, "results": self.answer(module, request)},
                      answer=str(request.get("answer")))
            index += 1
        return 0

    def next_request(self) -> dict | None:
        """The next request from the grader, or None at the end (or a broken pipe). The
        grader writes request k+1 only after it has read the answer to request k, so there
        is never more than this one line in the pipe to read."""
        if self.requests is None:
            return None
        try:
            line = self.requests.readline()
        except OSError:
            return None
        if not line.endswith(b"\n"):
            return None
        try:
            request = json.loads(line)
        except (ValueError, RecursionError):
            return None
        return request if isinstance(request, dict) else None

    def answer(self, module, request: dict) -> list[dict]:
        return self.wire.answer(module, request, path=self.path, fields_of=self.fields_of)

    def describe(self, error: BaseException) -> dict:
        return self.wire.describe_error(error, self.path)


def _unreadable(paths: list[str]) -> list[str]:
    """Parts of the Python installation this (sandbox) user cannot read: modules imported
    lazily from there will fail, which the grader reports to the instructor."""
    return [f"the sandbox user cannot read {path}; only modules loaded before the sandbox "
            "started can be imported from it" for path in paths
            if not os.access(path, os.R_OK | os.X_OK)]


if __name__ == "__main__":
    sys.exit(main(sys.argv))
