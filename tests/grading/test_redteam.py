"""A red-team pass on the grader: submissions that forge the answer channel, return values that
lie about what they are, flood or nest their replies to exhaust the grading process, build
expressions that blow up comparison, or leave kernel objects behind. Each test asserts the
safe behaviour: no credit for what was not answered, the grader survives and says why, and
nothing outlives the run. The hostile files are ``hostile/redteam_*.py``; most are graded
together, in one batch of the tiny set (multiply 2 points, conjugate 1, SQUARE 1, hidden
multiply 2)."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from conftest import HERE, HOSTILE, full_sandbox, scores

from quatlearn.grading import _wire, messages, run, scan, sets, submissions, variants
from quatlearn.grading.grade import Grader, Options
from quatlearn.grading.run import Limits, Request, run_submission
from quatlearn.grading.secret import Secret
from quatlearn.grading.submissions import Submission

#: System V IPC key the ipc submission uses (its message queue is KEY + 1, semaphores KEY + 2)
IPC_KEY = 0x51A7E0
#: what a submission leaves in its uid's keyring for the next one graded under the same uid
KEY_MARK = "-".join(["LEFT", "FOR", "THE", "NEXT"])
#: the batch: submission file -> (hostile file, what to fill in); graded in name order by one
#: job slot, so that the keyring writer and then its reader run under the same uid
BATCH = {"redteam_float_index.py": ("redteam_float_index.py", {}),
         "redteam_deep_reply.py": ("redteam_deep_reply.py", {}),
         "redteam_expression_bomb.py": ("redteam_expression_bomb.py", {}),
         "redteam_sysv_ipc.py": ("redteam_sysv_ipc.py", {"MARK": IPC_KEY}),
         "redteam_keyring_1.py": ("redteam_keyring.py", {"ROLE": "write", "MARK": KEY_MARK}),
         "redteam_keyring_2.py": ("redteam_keyring.py", {"ROLE": "read", "MARK": ""}),
         "redteam_reply_flood.py": ("redteam_reply_flood.py", {}),
         "redteam_patched_json.py": ("redteam_patched_json.py", {})}


def _ipc_objects(key: int) -> list[str]:
    """Lines of /proc/sysvipc/{shm,msg,sem} whose key is ``key``, ``key + 1`` or ``key + 2``."""
    found = []
    for kind in ("shm", "msg", "sem"):
        try:
            lines = Path(f"/proc/sysvipc/{kind}").read_text().splitlines()[1:]
        except OSError:
            continue
        found += [f"{kind}: {line}" for line in lines if int(line.split()[0]) in (key, key + 1, key + 2)]
    return found


def _remove_ipc(key: int) -> None:
    for flag, offset in (("-M", 0), ("-Q", 1), ("-S", 2)):
        subprocess.run(["ipcrm", flag, hex(key + offset)], capture_output=True, check=False)


@pytest.fixture(scope="module")
def batch(grader, tmp_path_factory):
    """The batch graded once: result by submission name."""
    folder = tmp_path_factory.mktemp("redteam")
    for name, (source, fill) in BATCH.items():
        text = (HOSTILE / source).read_text()
        for key, value in fill.items():
            text = text.replace("{{" + key + "}}", str(value))
        (folder / name).write_text(text)
    try:
        results = grader.grade_folder(folder, tmp_path_factory.mktemp("redteam-out"))
        yield {r.submission: r for r in results} | {"ipc left": _ipc_objects(IPC_KEY)}
    finally:
        _remove_ipc(IPC_KEY)


def _output(result, short: str) -> str:
    return "\n".join(c.output for c in result.checks if c.name.startswith(short))


# -- the answer channel -------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["redteam_float_index", "redteam_patched_json"])
def test_a_forged_reply_with_float_indices_and_no_results_scores_nothing(batch, name):
    # was: "done" lines with "i": 0.0, 1.0, ... and no results passed every function check in
    # full (the grader moved on to the next request, the reply stayed empty, and an empty
    # reply failed no case), and made the expression check crash the grader with IndexError;
    # forged with os.write on every descriptor, or by patching the json module the runner uses
    result = batch[name]
    assert not result.grader_error
    assert result.score == 0 and scores(result) == {"multiply": 0, "conjugate": 0, "square": 0, "multiply+": 0}
    for check in result.checks:
        assert check.output == "tampered with the answer channel (the other checks still ran)"


def test_a_reply_without_a_result_per_case_scores_nothing_in_process(grader):
    from quatlearn.grading.check import NO_ANSWER, Context

    for check in grader.public_checks:
        scored = check.score(run.Reply(results=[]), Context(None, grader.limits, Submission("")))
        assert (scored.score, scored.output) == (0, NO_ANSWER)


def test_a_reply_nested_hundreds_deep_is_that_answer_s_error(batch):
    # was: a forged value 400 lists deep decoded, then the report's show() ran out of stack
    # and the grader stopped with RecursionError
    result = batch["redteam_deep_reply"]
    assert not result.grader_error
    assert scores(result) == {"multiply": 0, "conjugate": 1, "square": 1, "multiply+": 0}
    assert f"answer nested more than {_wire.MAX_DEPTH} levels deep" in _output(result, "multiply")


def test_a_reply_flood_costs_its_own_answers_only(batch):
    # was: one 24 MB line of empty objects cost the grading process 1.8 GB to parse (REPLY_CAP
    # was 64 MB per child, counted in bytes, not in what parsing them costs), and lines that
    # were not answers were kept, however many
    result = batch["redteam_reply_flood"]
    assert scores(result) == {"multiply": 0, "conjugate": 0, "square": 1, "multiply+": 0}
    for short in ("multiply", "conjugate"):
        assert "returned too much data" in _output(result, short)


def test_no_reply_past_the_caps_is_ever_parsed(monkeypatch):
    parsed = []

    def parse(line):
        parsed.append((len(line), line.count(b"{") + line.count(b"[")))
        return real(line)

    real = run._parse
    monkeypatch.setattr(run, "_parse", parse)
    source = (HOSTILE / "redteam_reply_flood.py").read_text()
    quaternion = (1.0, 2.0, 3.0, 4.0)
    outcome = run_submission(Submission.from_source(source), [
        Request("multiply", cases=[[quaternion, quaternion]]), Request("conjugate", cases=[[quaternion]]),
        Request("SQUARE", "value", expect="expr")], limits=Limits(timeout=2))
    assert [reply.failure for reply in outcome.replies] == ["returned too much data"] * 2 + [""]
    assert outcome.replies[2].results[0].ok
    assert sum(size for size, _ in parsed) <= run.REPLY_CAP
    assert sum(containers for _, containers in parsed) <= run.CONTAINER_CAP
    assert len(parsed) < 3 * (run.STRAY_LINES + 10)


def test_a_wire_value_deeper_than_the_cap_is_refused_in_process():
    value = {"t": "float", "v": 1.0}
    for _ in range(_wire.MAX_DEPTH + 1):
        value = {"t": "tuple", "v": [value]}
    with pytest.raises(_wire.WireError, match="nested more than"):
        _wire.decode(value)
    nested = 1.0
    for _ in range(_wire.MAX_DEPTH + 1):
        nested = [nested]
    with pytest.raises(_wire.WireError, match="nested more than"):
        _wire.encode(nested)


def test_a_forged_violation_with_a_deep_module_name_is_read_safely():
    deep: list = []
    for _ in range(5000):
        deep = [deep]
    uses = scan.runtime_uses([{"kind": "reference", "module": deep, "line": 3},
                              {"kind": "reference", "module": "quatlearn.scalar" + "x" * 500}])
    assert [u["name"] for u in uses] == ["quatlearn", "quatlearn.scalar" + "x" * 104]


# -- values that lie --------------------------------------------------------------------------------

LYING = ("bad_shape", "bad_entries", "bad_dtype", "float_liar", "int_liar", "numpy_int_liar", "text_numbers",
         "wire_lookalike", "protocols", "recursive", "huge")


def test_values_that_lie_arrive_as_their_true_data_and_the_runner_goes_on():
    # was: an array subclass claiming numpy's module, with a shape of non-numbers, broke the
    # runner itself ("the grader's sandbox process failed (an internal error)"), and a numpy
    # integer subclass was sent as what its __int__ said
    source = (HOSTILE / "redteam_lying_values.py").read_text()
    outcome = run_submission(Submission.from_source(source), [Request(name, cases=[[]]) for name in LYING],
                             limits=Limits(timeout=2))
    assert outcome.children == 1 and outcome.events == []
    got = dict(zip(LYING, (reply.results[0] for reply in outcome.replies)))
    for name in ("bad_shape", "bad_entries", "bad_dtype"):
        assert got[name].value.tolist() == [9.0, 9.0, 9.0, 9.0], name
    assert got["float_liar"].value == (9.0, 9.0, 9.0, 9.0)
    assert [type(v) for v in got["float_liar"].value] == [float] * 4
    assert got["int_liar"].value == (9, 9, 9, 9) and got["numpy_int_liar"].value == 9
    assert got["text_numbers"].value == ("1.0", "0", "0.0", "0e0")
    assert repr(got["wire_lookalike"].value) == "<builtins.dict object>"
    assert repr(got["protocols"].value) == "<submission.Protocols object>"
    assert [repr(v) for v in (got["recursive"].value[0], got["recursive"].value[1][0])] == [
        "<submission.Recursive object>"] * 2
    assert got["huge"].error["message"] == f"could not read the returned value: answer has more than " \
                                           f"{_wire.MAX_ITEMS} items"


# -- the comparison ---------------------------------------------------------------------------------


def test_an_expression_built_to_blow_up_comparison_ends_undecided_and_flagged(batch):
    result = batch["redteam_expression_bomb"]
    assert scores(result) == {"multiply": 2, "conjugate": 0, "square": 0, "multiply+": 2}
    square = next(c for c in result.checks if c.name.startswith("square"))
    assert "inconclusive" in square.flags and "could not decide" in square.output


# -- leftovers --------------------------------------------------------------------------------------


@full_sandbox
def test_system_v_ipc_objects_do_not_outlive_the_run(batch):
    # was: a shared memory segment (its pages written), a message queue and a semaphore set
    # made by the submission stayed in the kernel after grading, owned by the slot's uid —
    # RAM held for good, readable by the next submission graded under that uid
    result = batch["redteam_sysv_ipc"]
    assert scores(result)["multiply"] == 2
    assert "made " in result.student_output and "made -1" not in result.student_output
    # made in the worker's own IPC namespace, they are not in the grader's, and died with it
    assert batch["ipc left"] == []


@full_sandbox
def test_a_key_left_in_the_uid_s_keyring_does_not_reach_the_next_submission(batch, grader):
    # was: the user keyring of the slot's uid outlived the run, so the next submission graded
    # under that uid read what the previous one had left there
    assert grader.jobs == 1  # one slot: both ran under the same uid, one after the other
    writer, reader = batch["redteam_keyring_1"], batch["redteam_keyring_2"]
    assert "wrote " in writer.student_output and "wrote -1" not in writer.student_output
    assert scores(reader)["multiply"] == 2
    assert "found nothing" in reader.student_output and KEY_MARK not in reader.student_output


# -- the grading process's own time -------------------------------------------------------------------


def test_a_folder_whose_files_are_too_large_together_is_refused_before_any_scan(grader, tmp_path):
    # was: each file was capped (2 MB) but not their sum: 64 helpers of 2 MB each cost the
    # grading process itself about 17 s of static scan per file, some 18 minutes in all
    folder = tmp_path / "carol"
    folder.mkdir()
    (folder / "student.py").write_text("from helper_0 import multiply\n")
    filler = "x = 1\n" * (1024 * 1024 // 6)
    for number in range(3):
        (folder / f"helper_{number}.py").write_text(filler)
    assert submissions.load_submission(folder).problem == (
        "the submission's files are larger than 2 MB together; hand in only the files it needs")
    result = grader.grade(folder)
    assert result.score == 0 and "larger than 2 MB together" in result.output


def test_a_forged_message_object_wide_and_deep_is_shown_in_a_line():
    # was: show() wrote every field of every nested object: 32 fields, 3 levels deep, was
    # 300 KB of report text per failing case
    leaf = {"t": "float", "v": 1.0}
    for _ in range(3):
        leaf = {"t": "object", "type": "geometry_msgs.Pose", "fields": {f"f{i}": leaf for i in range(32)}}
    value = _wire.decode(leaf)
    assert messages.show(value) == "<geometry_msgs.Pose message of 32 fields>"
    small = _wire.decode({"t": "object", "type": "Point", "fields": {"x": {"t": "float", "v": 0.5}}})
    assert messages.show(small) == "Point(x=0.5)"


def test_a_variant_header_built_to_break_its_parser_is_ignored(tmp_path):
    # was: a header holding 100,000 nested brackets raised RecursionError from the JSON parser
    # and stopped grading; now it counts as no header: graded on the student's own numbers
    variant_set = sets.find_set(str(HERE / "sets" / "variant"))
    secret = Secret(b"a course secret", "test")
    solution = variants.personalise((variant_set.path / "solution.py").read_text(), "dana",
                                    variant_set.variant_values(secret, "dana"))
    bomb = variants.HEADER + '{"student": "eve", "values": {"axis": ' + "[" * 100_000 + "]" * 100_000 + "}}"
    path = tmp_path / "dana.py"
    path.write_text("".join(bomb + "\n" if line.startswith(variants.HEADER) else line
                            for line in solution.splitlines(keepends=True)))
    assert variants.embedded(path.read_text()) is None
    with Grader(variant_set, Options(timeout=2, secret=secret)) as variant_grader:
        result = variant_grader.grade(path, identity="dana")
    assert not result.grader_error and result.score == result.max_score
    assert not any("variant-mismatch" in c.flags for c in result.checks)


def test_a_long_chain_of_calls_is_followed_to_its_head():
    # was: each tainted function was found by a pass over all of them, so a chain of 60,000
    # functions (2 MB) down to one reference call cost the grading process hours
    count = 5_000
    source = "import quatlearn.scalar as s\n" + "".join(
        f"def f{i}(a):\n    return f{i + 1}(a)\n" for i in range(count)) + f"def f{count}(a):\n    return s.norm(a)\n"
    uses = scan.scan_files([("submission", source)])
    assert {u["function"] for u in uses if u["function"]} >= {"f0", f"f{count // 2}", f"f{count}"}


def test_a_chain_between_files_longer_than_the_scan_follows_withholds_all_credit():
    # was: each round of following calls between files went one hop, so a chain going back
    # and forth between two files cost a walk of every file per hop
    hops = 2 * scan.MAX_ROUNDS
    main = "from helper import " + ", ".join(f"g{i}" for i in range(hops)) + "\n" + "".join(
        f"def f{i}(a):\n    return g{i}(a)\n" for i in range(hops))
    helper = ("import quatlearn.scalar as s\nfrom submission import " + ", ".join(f"f{i}" for i in range(1, hops))
              + "\n" + "".join(f"def g{i}(a):\n    return f{i + 1}(a)\n" for i in range(hops - 1))
              + f"def g{hops - 1}(a):\n    return s.norm(a)\n")
    uses = scan.scan_files([("submission", main), ("helper", helper)])
    assert {"name": "quatlearn.scalar", "function": None, "file": "submission"}.items() <= next(
        u for u in uses if u["function"] is None and u["file"] == "submission").items()
