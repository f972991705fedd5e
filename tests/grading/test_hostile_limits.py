"""The OS boundary around the child: sandbox uids nobody else uses, totals per submission
(cgroups), nothing left behind in world-writable folders, no classmate's file, no trusted
cache written. Fixtures are ``hostile/limits_*.py``; most tests need the full sandbox (root)."""

from __future__ import annotations

import os
import pwd
import shutil
import signal
import stat
import tempfile
import time
import uuid
from pathlib import Path

import pytest
from conftest import HOSTILE, full_sandbox

from quatlearn.errors import GradingError
from quatlearn.grading import _sandbox, run
from quatlearn.grading.grade import Grader, Options
from quatlearn.grading.run import Limits, Request, child_env, run_submission
from quatlearn.grading.secret import Secret
from quatlearn.grading.submissions import Submission

#: uids these tests borrow, far from the slots the other tests lease (64100 on)
TEST_UIDS = range(64900, 64990)
#: job slots no other test uses
SLOT = 9000


def _source(name: str, **fill) -> Submission:
    text = (HOSTILE / name).read_text()
    for key, value in fill.items():
        text = text.replace("{{" + key + "}}", str(value))
    return Submission.from_source(text, name.removesuffix(".py"))


def _probe(name: str, answer: str = "probe", limits: Limits | None = None, **kwargs):
    outcome = run_submission(_source(name, **kwargs.pop("fill", {})), [Request(answer, "call", cases=[[]])],
                             limits=limits or Limits(timeout=10), preload=(), **kwargs)
    return outcome, outcome.replies[0]


def _free_uids(count: int) -> list[int]:
    """``count`` consecutive uids of TEST_UIDS that are free now."""
    for first in TEST_UIDS:
        uids = list(range(first, first + count))
        if all(not _sandbox.uid_in_use(uid) for uid in uids):
            return uids
    pytest.skip("no free test uids in 64900-64989")


class _ProcessAs:
    """A real process (``sleep``) running under ``uid``, as a service's would."""

    def __init__(self, uid: int):
        self.uid = uid
        self.pid = os.fork()
        if self.pid == 0:
            try:
                os.setgroups([])
                os.setresgid(uid, uid, uid)
                os.setresuid(uid, uid, uid)
                os.execv("/bin/sleep", ["sleep", "60"])
            finally:
                os._exit(1)
        for _ in range(500):
            if _sandbox.processes_of_uid(uid) == [self.pid]:
                return
            time.sleep(0.01)
        self.stop()
        raise AssertionError("the test process did not take its uid")

    def alive(self) -> bool:
        return self.pid in _sandbox.processes_of_uid(self.uid)

    def stop(self) -> None:
        try:
            os.kill(self.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        os.waitpid(self.pid, 0)


# -- uids ------------------------------------------------------------------------------------


def test_uid_range_from_the_environment(monkeypatch):
    monkeypatch.setenv("QUATLEARN_SANDBOX_UIDS", "200000-200511")
    assert _sandbox.uid_range() == range(200000, 200512)
    monkeypatch.setenv("QUATLEARN_SANDBOX_UIDS", "5-x")
    with pytest.raises(_sandbox.SandboxError, match="QUATLEARN_SANDBOX_UIDS"):
        _sandbox.uid_range()
    monkeypatch.delenv("QUATLEARN_SANDBOX_UIDS")
    monkeypatch.setenv("QUATLEARN_SANDBOX_UID", "70000")
    assert _sandbox.uid_range() == range(70000, 70000 + _sandbox.UID_RANGE)


def test_accounts_and_groups_are_not_free():
    assert "account 'root'" in _sandbox.uid_in_use(0)
    nobody = pwd.getpwnam("nobody").pw_uid
    assert "account 'nobody'" in _sandbox.uid_in_use(nobody)


@full_sandbox
def test_a_uid_with_a_running_process_is_skipped_and_its_process_lives(monkeypatch):
    busy, free = _free_uids(2)
    service = _ProcessAs(busy)
    try:
        assert _sandbox.uid_in_use(busy) == "processes run under it"
        monkeypatch.setenv("QUATLEARN_SANDBOX_UIDS", f"{busy}-{free}")
        try:
            assert _sandbox.slot_uid(SLOT) == free
        finally:
            _sandbox.release_slot(SLOT)
        monkeypatch.setenv("QUATLEARN_SANDBOX_UIDS", f"{busy}-{busy}")
        with pytest.raises(GradingError, match=r"no free sandbox uid in \d+-\d+ \(1: running processes\); "
                                               "set QUATLEARN_SANDBOX_UIDS"):
            run_submission(Submission.from_source("x = 1\n"), [], slot=SLOT + 1)
        assert service.alive()  # never killed: its uid was never ours
    finally:
        service.stop()
        _sandbox.release_slot(SLOT + 1)


@full_sandbox
def test_a_uid_of_an_account_is_skipped(monkeypatch):
    account, free = _free_uids(2)
    real = pwd.getpwuid

    def getpwuid(uid):
        if uid == account:
            return pwd.struct_passwd(("postgres", "x", account, account, "", "/var/lib/pg", "/bin/sh"))
        return real(uid)

    monkeypatch.setattr(pwd, "getpwuid", getpwuid)
    monkeypatch.setenv("QUATLEARN_SANDBOX_UIDS", f"{account}-{free}")
    try:
        assert _sandbox.slot_uid(SLOT) == free
    finally:
        _sandbox.release_slot(SLOT)
    monkeypatch.setenv("QUATLEARN_SANDBOX_UIDS", f"{account}-{account}")
    with pytest.raises(_sandbox.SandboxError, match="an account or group"):
        _sandbox.slot_uid(SLOT)


@full_sandbox
def test_a_uid_owning_files_in_tmp_is_skipped(monkeypatch):
    owner, free = _free_uids(2)
    path = Path(tempfile.gettempdir()) / f"quatlearn-test-owned-{uuid.uuid4().hex}"
    path.write_text("a service's file")
    os.chown(path, owner, owner)
    try:
        assert _sandbox.uid_in_use(owner) == f"it owns {path}"
        monkeypatch.setenv("QUATLEARN_SANDBOX_UIDS", f"{owner}-{free}")
        try:
            assert _sandbox.slot_uid(SLOT) == free
        finally:
            _sandbox.release_slot(SLOT)
        assert path.read_text() == "a service's file"
    finally:
        path.unlink()


@full_sandbox
def test_grade_folder_refuses_to_start_without_a_free_uid(monkeypatch, tiny_set, tmp_path):
    busy = _free_uids(1)[0]
    service = _ProcessAs(busy)
    monkeypatch.setenv("QUATLEARN_SANDBOX_UIDS", f"{busy}-{busy}")
    (tmp_path / "subs").mkdir()
    shutil.copy(HOSTILE / "limits_writes_cache.py", tmp_path / "subs" / "alice.py")
    _sandbox.release_slot(0)  # leased again, in the range, by the next run that needs it
    try:
        with Grader(tiny_set, Options(timeout=2, secret=Secret(b"7", "test")), jobs=1) as grader:
            with pytest.raises(GradingError, match="QUATLEARN_SANDBOX_UIDS"):
                grader.grade_folder(tmp_path / "subs", tmp_path / "out")
        assert service.alive()
        assert not (tmp_path / "out" / "alice.json").exists()
    finally:
        service.stop()


# -- totals per submission -------------------------------------------------------------------


@full_sandbox
def test_memory_is_capped_for_the_whole_submission_not_per_process():
    if _sandbox.cgroup_kind() is None:
        pytest.skip("no writable memory+pids cgroups here: the cap is per process (documented)")
    outcome, reply = _probe("limits_memory_fanout.py", "survivors", Limits(memory_mb=256, timeout=10))
    assert "256 MB and 64 processes in total (cgroup" in outcome.sandbox
    # 3 × 150 MB under a 256 MB total: the kernel kills at least one of them
    assert reply.failure or reply.results[0].value < 3, reply


@full_sandbox
def test_each_submission_runs_in_its_own_cgroup_which_is_removed_after():
    if _sandbox.cgroup_kind() is None:
        pytest.skip("no writable memory+pids cgroups here")
    outcome, reply = _probe("limits_cgroup_probe.py", limits=Limits(memory_mb=512, processes=32, timeout=10))
    groups, _, cwd, _ = reply.results[0].value
    lines = dict(line.split(":", 2)[1:] for line in groups.splitlines())
    scratch = os.path.basename(cwd)
    kind, parents = _sandbox._cgroup_parents()
    assert kind == "v1"
    assert lines["memory"].endswith(f"/quatlearn/{scratch}") and lines["pids"].endswith(f"/quatlearn/{scratch}")
    for parent in parents:
        assert not os.path.exists(os.path.join(parent, scratch))


@full_sandbox
def test_the_cgroup_has_the_limits():
    if _sandbox.cgroup_kind() is None:
        pytest.skip("no writable memory+pids cgroups here")
    folders = _sandbox.create_cgroup(f"quatlearn-test-{uuid.uuid4().hex}", Limits(memory_mb=300, processes=7))
    try:
        values = {name: Path(folder, name).read_text().strip() for folder in folders
                  for name in ("memory.limit_in_bytes", "pids.max") if Path(folder, name).exists()}
        assert values == {"memory.limit_in_bytes": str(300 << 20), "pids.max": "7"}
    finally:
        _sandbox.remove_cgroup(folders)
    assert not any(os.path.exists(folder) for folder in folders)


# -- nothing left behind ---------------------------------------------------------------------


@full_sandbox
def test_files_left_in_world_writable_folders_do_not_persist():
    mark = f"quatlearn-left-{uuid.uuid4().hex[:8]}"
    outcome, reply = _probe("limits_leaves_files.py", fill={"MARK": mark})
    assert reply.results[0].value, "the fixture could not write to its /tmp"  # it did write
    for top in _sandbox.WORLD_WRITABLE:
        if os.path.isdir(top):
            assert not [name for name in os.listdir(top) if name.startswith(mark)], top
    if _sandbox.can_mount():  # every folder that holds nothing the child loads is its own tmpfs
        covered = _sandbox.coverable(run.needed_paths())
        assert "/var/tmp" in covered and "/dev/shm" in covered
        assert f"private 64 MB tmpfs on {', '.join(covered)}" in outcome.sandbox


@full_sandbox
def test_the_sweep_removes_what_the_uid_owns_without_following_links(tmp_path):
    uid = _free_uids(1)[0]
    top = Path(tempfile.mkdtemp(prefix="quatlearn-sweep-test-"))
    try:
        target = top / "root-file"
        target.write_text("root's")
        mine = top / "student-dir"
        (mine / "deeper").mkdir(parents=True)
        (mine / "deeper" / "f").write_text("x")
        (mine / "link").symlink_to(target)
        (mine / "root-inside").write_text("root's, inside the student's folder")
        (top / "student-link-to-dir").symlink_to(tmp_path)
        for path in (mine, mine / "deeper", mine / "deeper" / "f", mine / "link", top / "student-link-to-dir"):
            os.lchown(path, uid, uid)
        assert _sandbox.remove_files_of_uid(uid, [str(top)]) == 4
        assert sorted(p.name for p in top.iterdir()) == ["root-file", "student-dir"]
        assert sorted(p.name for p in mine.iterdir()) == ["root-inside"]
        assert target.read_text() == "root's" and tmp_path.is_dir()
    finally:
        shutil.rmtree(top)


def _nested(top: Path, depth: int, uid: int) -> None:
    """Folders ``top/d/d/…`` ``depth`` deep, each with a file, all owned by ``uid``: deeper than
    a path can name and than a recursive walk can go (made through folder descriptors)."""
    fd = os.open(top, os.O_RDONLY | os.O_DIRECTORY)
    try:
        for _ in range(depth):
            os.mkdir("d", dir_fd=fd)
            os.chown("d", uid, uid, dir_fd=fd, follow_symlinks=False)
            handle = os.open("f", os.O_WRONLY | os.O_CREAT, 0o600, dir_fd=fd)
            os.close(handle)
            os.chown("f", uid, uid, dir_fd=fd, follow_symlinks=False)
            child = os.open("d", os.O_RDONLY | os.O_DIRECTORY, dir_fd=fd)
            os.close(fd)
            fd = child
    finally:
        os.close(fd)


@full_sandbox
def test_the_sweep_removes_a_tree_nested_thousands_deep():
    uid = _free_uids(1)[0]
    top = Path(tempfile.mkdtemp(prefix="quatlearn-sweep-test-"))
    try:
        _nested(top, 3000, uid)  # 6000 entries; its paths run to 6000 characters
        assert _sandbox.remove_files_of_uid(uid, [str(top)]) == 6000
        assert list(top.iterdir()) == []
    finally:
        shutil.rmtree(top, ignore_errors=True)


@full_sandbox
def test_the_sweep_enters_only_folders_the_uid_could_enter():
    """Below a folder of another user that others cannot search the uid can have left nothing,
    so the sweep does not look there (a big /tmp of private folders costs little); a folder
    the uid owns is entered whatever its mode, and one others may search is entered too."""
    uid = _free_uids(1)[0]
    top = Path(tempfile.mkdtemp(prefix="quatlearn-sweep-test-"))
    try:
        layout = {"private": 0o700, "searchable": 0o711, "group-only": 0o750, "own-locked": 0o000}
        for name, mode in layout.items():
            folder = top / name
            folder.mkdir()
            (folder / "f").write_text("x")
            os.lchown(folder / "f", uid, uid)
            if name == "own-locked":
                os.lchown(folder, uid, uid)
            if name == "group-only":  # the uid's own gid (the child has no other group) may search
                os.lchown(folder, 0, uid)
            folder.chmod(mode)
        # removed: the files in searchable, group-only and own-locked, and own-locked itself
        assert _sandbox.remove_files_of_uid(uid, [str(top)]) == 4
        assert sorted(p.name for p in top.iterdir()) == ["group-only", "private", "searchable"]
        assert (top / "private" / "f").exists()  # never looked at
        assert not (top / "searchable" / "f").exists() and not (top / "group-only" / "f").exists()
    finally:
        shutil.rmtree(top, ignore_errors=True)


# -- classmates, results, caches -------------------------------------------------------------


@full_sandbox
def test_a_classmate_cannot_be_read_in_folder_grading(tiny_set):
    """The submissions folder is world-readable and outside /tmp (as a course server's would
    be): only the child's mount namespace keeps bob's file from alice."""
    if not _sandbox.can_mount():
        pytest.skip("no mount namespace here: the classmates limit is documented")
    base = Path(tempfile.mkdtemp(prefix="quatlearn-classmates-", dir="/var/lib"))
    try:
        base.chmod(0o755)
        subs, out = base / "subs", base / "out"
        subs.mkdir(mode=0o755)
        text = (HOSTILE / "limits_reads_classmate.py").read_text().replace("{{FOLDER}}", str(subs))
        (subs / "alice.py").write_text(text)
        (subs / "bob.py").write_text('import time\nSECRET = "BOB-SECRET-42"\ntime.sleep(1.5)\n'
                                     + "def multiply" + text.split("def multiply", 1)[1])
        for path in subs.iterdir():
            path.chmod(0o644)
        with Grader(tiny_set, Options(timeout=4, secret=Secret(b"7", "test")), jobs=2) as grader:
            results = {r.submission: r for r in grader.grade_folder(subs, out)}
        assert "nothing found" in results["alice"].student_output, results["alice"].student_output
        assert "LEAK" not in results["bob"].student_output
        assert results["alice"].score > 0  # it ran, and multiply scored
        assert stat.S_IMODE(out.stat().st_mode) == 0o700
        assert {stat.S_IMODE(p.stat().st_mode) for p in out.glob("*.json")} == {0o600}
    finally:
        shutil.rmtree(base)


def test_the_child_keeps_home_and_caches_in_its_scratch():
    _, reply = _probe("limits_cgroup_probe.py")
    _, pairs, scratch, _ = reply.results[0].value
    env = dict(pairs)
    for name in ("HOME", "TMPDIR", "XDG_CACHE_HOME", "XDG_CONFIG_HOME", "XDG_DATA_HOME"):
        assert env[name] == scratch or env[name].startswith(scratch + "/"), name
    assert not [name for name in env if name.startswith("QUATLEARN")]
    assert child_env("/s")["XDG_CACHE_HOME"] == "/s/.cache"


@full_sandbox
def test_the_child_cannot_plant_a_cache_entry(grader, hostile, tmp_path, monkeypatch):
    cache = tmp_path / "cache"
    cache.mkdir(mode=0o755)
    monkeypatch.setenv("QUATLEARN_CACHE_DIR", str(cache))
    result = grader.grade(hostile("limits_writes_cache.py", CACHE=cache))
    assert result.score > 0
    assert not (cache / "planted.json").exists()
    assert [p.name for p in cache.iterdir()] in ([], ["trees-tiny.json"])  # the grader's own
    home = Path(os.path.expanduser("~")) / ".cache" / "quatlearn" / "planted.json"
    assert not home.exists()


@full_sandbox
def test_without_a_mount_namespace_the_files_are_removed_after_the_run(monkeypatch):
    monkeypatch.setattr(_sandbox, "can_mount", lambda: False)  # as in a container without CAP_SYS_ADMIN
    mark = f"quatlearn-left-{uuid.uuid4().hex[:8]}"
    outcome, reply = _probe("limits_leaves_files.py", fill={"MARK": mark})
    assert f"{mark}-file" in reply.results[0].value  # it wrote to the real /tmp
    assert "files it leaves in /tmp, /var/tmp, /dev/shm, /run/lock are removed after the run" in outcome.sandbox
    for top in _sandbox.WORLD_WRITABLE:
        if os.path.isdir(top):
            assert not [name for name in os.listdir(top) if name.startswith(mark)], top


@full_sandbox
@pytest.mark.parametrize("mount", [True, False], ids=["namespace", "no-namespace"])
def test_folders_nested_thousands_deep_are_removed(monkeypatch, mount):
    """Without a mount namespace the child's working folder and /tmp are the grader's own:
    a recursive clean-up would stop grading with RecursionError there."""
    if not mount:
        monkeypatch.setattr(_sandbox, "can_mount", lambda: False)
    mark = f"quatlearn-deep-{uuid.uuid4().hex[:8]}"
    outcome, reply = _probe("limits_deep_folders.py", fill={"MARK": mark}, limits=Limits(timeout=30))
    *made, scratch = reply.results[0].value
    assert made == [True, True, True], reply.results[0].error
    for top in _sandbox.WORLD_WRITABLE:
        if os.path.isdir(top):
            assert not [name for name in os.listdir(top) if name.startswith(mark)], top
    assert not os.path.exists(scratch)  # the working folder, its nest with it


def test_a_private_tmpfs_never_covers_what_the_child_loads_from(tmp_path):
    """An interpreter or quatlearn under /tmp (a venv made there, a clone in /tmp) must stay
    reachable: that folder is swept after the run instead of being covered."""
    assert _sandbox.coverable(["/usr/lib/python3"]) == _sandbox.WORLD_WRITABLE
    covered = _sandbox.coverable(["/tmp/course/venv/lib/python3.11/site-packages"])
    assert "/tmp" not in covered and "/var/tmp" in covered
    link = tmp_path / "venv"
    link.symlink_to("/var/tmp")
    assert "/var/tmp" not in _sandbox.coverable([str(link / "lib")])
