"""No correct answer loses a point under any seed; no realistic wrong one wins by the draw.

Every set in ``exercises/`` is graded in this process (``quatlearn.grading.inprocess``: the
sandbox's own JSON encode → decode → score path, without the child) for its ``solution.py``
and every file of ``tests/grading/correct/<set>/``, under many (course secret, student
identity) pairs — the secret and the identity are what the hidden inputs and the
equivalence checker's sample points are drawn from. The identities look like real ones:
student numbers, e-mail addresses, names with accents and in other scripts, LMS file names.

* **function checks**: ``FUNCTION_PAIRS`` (1000) pairs per set — 5 secrets × 200
  identities — for ``solution.py``, ``CORRECT_PAIRS`` (100) of them for each correct
  alternative (several are written with sympy and cost up to 45 ms a pair, against 2–4 ms
  for the solution); every hidden function check must get full marks. The public function
  checks do not depend on the pair: they are scored in the whole grade of every trusted file
  under ``WHOLE_PAIRS`` (5) pairs (reference-code scan and summary included);
* **expression checks**: ``EXPRESSION_PAIRS`` (6) pairs per set for every trusted file; their
  inputs do not depend on the pair, only the equivalence sample points do, and a pair costs
  up to 0.9 s per set through the worker (measured on 05-rpy and 06-tf-messages, where
  correct alternatives reach the numeric stage);
* **mistakes**: every file of ``tests/grading/mistakes/<set>/`` with an ``# expect: CHECK ->``
  line loses points on that public check, and with ``# expect-loses-hidden: CHECK`` on that
  hidden check, under every one of ``MISTAKE_PAIRS`` (100) pairs when CHECK is a function
  check (``MISTAKE_PAIRS_OF`` for sets whose models integrate gyro traces in pure Python:
  25 for set 07); an expression check, whose verdict can change only with the sample points (a
  wrong answer always reaches the numeric stage, 0.1–2.6 s a pair), under
  ``MISTAKE_EXPRESSION_PAIRS`` (2);
* **the sandbox agrees**: for ``SANDBOX_PAIRS`` (3) pairs per set, the real sandbox
  (``Grader.grade``) and the in-process path give identical results (scores, outputs,
  summary) for the solution and for one mistakes file.

A failure lists every (set, file, secret, identity, check) that went wrong with the check's
output.

Work that is the same under every pair is done once: the checks a pair draws are drawn once
per (set, pair) for the module (``drawn``: the solution's sweep draws them, the correct
alternatives and the mistakes reuse them), and a wrong file's result on a public function
check — the same check object, with the same cases, under every pair of a set without
variants — is scored once and counted under every pair (``_PairFree``).
"""

from __future__ import annotations

import random
import time
from pathlib import Path

import pytest

from quatlearn.grading import sets
from quatlearn.grading.check import ExpressionCheck, FunctionCheck
from quatlearn.grading.equivalence import Equivalence
from quatlearn.grading.grade import Grader, Options
from quatlearn.grading.inprocess import InProcess
from quatlearn.grading.secret import DEFAULT, Secret

from test_corpus import expectations

HERE = Path(__file__).parent
ROOT = HERE.parents[1]
SETS = sorted(p.parent.name for p in (ROOT / "exercises").glob("*/manifest.json"))

SECRETS = (
    Secret(DEFAULT.encode(), "the documented default"),
    Secret(b"robotics-2026-spring", "test"),
    Secret("clé du cours — ключ 🔑".encode(), "test"),
    Secret(bytes(range(32)), "test"),
    Secret(b"7", "test"),
)
IDENTITIES_PER_SECRET = 200
FUNCTION_PAIRS = len(SECRETS) * IDENTITIES_PER_SECRET
CORRECT_PAIRS = 100
WHOLE_PAIRS = 5
EXPRESSION_PAIRS = 6
MISTAKE_PAIRS = 100
#: sets whose mistake models integrate whole gyro traces in pure Python, per case: fewer pairs
MISTAKE_PAIRS_OF = {"07-orientation-over-time": 25}
MISTAKE_EXPRESSION_PAIRS = 2
SANDBOX_PAIRS = 3
SHOWN = 12  # failures printed in full

FIRST = ("Zoë", "José", "Øyvind", "Siobhán", "Łukasz", "Ayşe", "Ngọc Anh", "Priya", "Kwame", "Chloé",
         "Jean-Luc", "Dmitrí", "Mei", "Ana", "Mohammed", "Hana", "Björn", "Noa", "Ti", "Lorenzo")
LAST = ("Müller", "Núñez", "Ó Briain", "Wałęsa", "Yılmaz", "Nguyễn", "Raghunathan", "Mensah", "Dubois",
        "O'Neil", "Смирнов", "李", "García Márquez", "van der Berg", "Al-Hassan", "محمد", "Kim",
        "Østergård", "田中", "Smith")
DOMAINS = ("uni.example", "student.tu-münchen.example", "mail.example.edu", "gmail.example")


def identities(count: int, seed: int) -> list[str]:
    """``count`` distinct identities of the kinds a course really has."""
    rng = random.Random(seed)
    found: dict[str, None] = {}
    while len(found) < count:
        first, last = rng.choice(FIRST), rng.choice(LAST)
        kind = rng.randrange(7)
        if kind == 0:
            text = f"s{rng.randrange(10**6, 10**7)}"
        elif kind == 1:
            text = str(rng.randrange(10**7, 10**9))
        elif kind == 2:
            text = f"{first}.{last}@{rng.choice(DOMAINS)}".lower().replace(" ", "")
        elif kind == 3:
            text = f"{first} {last}"
        elif kind == 4:
            text = f"{first} {last}_{rng.randrange(10**5, 10**6)}_assignsubmission_file_"
        elif kind == 5:
            text = f"submission_{rng.randrange(10**8, 10**9)}"
        else:
            text = f"{last.upper()}, {first} ({rng.randrange(1000, 9999)})"
        found[text] = None
    return list(found)


def pairs() -> list[tuple[Secret, str]]:
    """``FUNCTION_PAIRS`` (secret, identity) pairs, interleaved so that any prefix mixes secrets."""
    per_secret = [identities(IDENTITIES_PER_SECRET, seed) for seed in range(len(SECRETS))]
    return [(secret, per_secret[s][i]) for i in range(IDENTITIES_PER_SECRET)
            for s, secret in enumerate(SECRETS)]


PAIRS = pairs()


def trusted_files(set_name: str) -> list[Path]:
    return [ROOT / "exercises" / set_name / "solution.py",
            *sorted((HERE / "correct" / set_name).glob("*.py"))]


def mistake_targets(set_name: str) -> list[tuple[Path, str, bool]]:
    """(file, check prefix, hidden) for each ``# expect:`` / ``# expect-loses-hidden:`` line."""
    found = []
    for path in sorted((HERE / "mistakes" / set_name).glob("*.py")):
        for kind, rest in expectations(path):
            if kind == "expect":
                found.append((path, rest.partition(" -> ")[0], False))
            elif kind == "expect-loses-hidden":
                found.append((path, rest, True))
    return found


@pytest.fixture(scope="module")
def equivalence():
    with Equivalence() as worker:
        yield worker


@pytest.fixture(scope="module")
def loaded(equivalence):
    """``loaded(set_name, path)``: one InProcess per file for the whole module."""
    opened: dict[tuple[str, Path], InProcess] = {}

    def get(set_name: str, path: Path) -> InProcess:
        if (set_name, path) not in opened:
            opened[set_name, path] = InProcess(sets.find_set(str(ROOT / "exercises" / set_name)), path, equivalence)
        return opened[set_name, path]

    yield get
    for trusted in opened.values():
        trusted.close()


#: pairs whose drawn checks are kept for the module (the correct alternatives and the mistakes use them)
KEPT_PAIRS = max(CORRECT_PAIRS, MISTAKE_PAIRS, EXPRESSION_PAIRS, WHOLE_PAIRS)


@pytest.fixture(scope="module")
def drawn(loaded):
    """``drawn(set_name, number)``: the checks pair ``PAIRS[number]`` draws for the set, as
    ``InProcess.checks`` draws them (through the set's solution); kept for the first
    ``KEPT_PAIRS`` pairs, drawn afresh for later ones."""
    kept: dict[tuple[str, int], list] = {}

    def get(set_name: str, number: int) -> list:
        if (set_name, number) in kept:
            return kept[set_name, number]
        secret, identity = PAIRS[number]
        checks = loaded(set_name, trusted_files(set_name)[0]).checks(identity, secret)
        if number < KEPT_PAIRS:
            kept[set_name, number] = checks
        return checks

    return get


def _label(path: Path) -> str:
    return str(path.relative_to(ROOT))


def _report(what: str, failures: list[str], graded: int, seconds: float) -> str:
    shown = "\n\n".join(failures[:SHOWN])
    more = f"\n\n… and {len(failures) - SHOWN} more" if len(failures) > SHOWN else ""
    return f"{len(failures)} {what} (of {graded} graded, {seconds:.1f} s):\n\n{shown}{more}"


def _sweep(loaded, drawn, set_name: str, files: list[Path], count: int, keep) -> tuple[list[str], int, int]:
    """Grade ``files`` (trusted) on the checks ``keep`` selects, for each of the first
    ``count`` pairs; return the failures, the number of check results and the number of
    (pair, file) grades."""
    trusted = [loaded(set_name, path) for path in files]
    failures, results, grades = [], 0, 0
    for number, (secret, identity) in enumerate(PAIRS[:count]):
        checks = [check for check in drawn(set_name, number) if keep(check)]
        for path, one in zip(files, trusted):
            scored, outcome = one.results(checks, identity, secret)
            results += len(scored)
            grades += 1
            if outcome.import_error:
                failures.append(f"{set_name} {_label(path)} secret={secret.value!r} identity={identity!r}: "
                                f"import failed: {outcome.import_error}")
                continue
            failures += [f"{set_name} {_label(path)} secret={secret.value!r} identity={identity!r}\n"
                         f"  check {c.name!r} ({'hidden' if c.hidden else 'public'}): "
                         f"{c.score} of {c.max_score}\n  " + c.output.replace("\n", "\n  ")
                         for c in scored if not c.passed]
    return failures, results, grades


def _hidden_function(check) -> bool:
    return isinstance(check, FunctionCheck) and check.hidden


@pytest.mark.parametrize("set_name", SETS)
def test_every_hidden_function_check_gives_the_solution_full_marks_under_every_pair(loaded, drawn, set_name):
    assert len(PAIRS) == FUNCTION_PAIRS >= 1000 and len(set(PAIRS)) == len(PAIRS)
    started = time.monotonic()
    failures, results, grades = _sweep(loaded, drawn, set_name, trusted_files(set_name)[:1], FUNCTION_PAIRS,
                                       _hidden_function)
    assert grades == FUNCTION_PAIRS and results >= FUNCTION_PAIRS  # the set has hidden function checks
    assert not failures, _report("hidden function checks lost points", failures, grades, time.monotonic() - started)


@pytest.mark.parametrize("set_name", SETS)
def test_every_hidden_function_check_gives_a_correct_alternative_full_marks(loaded, drawn, set_name):
    files = trusted_files(set_name)[1:]
    if not files:
        pytest.skip(f"tests/grading/correct/{set_name}/ has no files")
    started = time.monotonic()
    failures, _, grades = _sweep(loaded, drawn, set_name, files, CORRECT_PAIRS, _hidden_function)
    assert not failures, _report("hidden function checks lost points", failures, grades, time.monotonic() - started)


@pytest.mark.parametrize("set_name", SETS)
def test_every_expression_check_gives_a_correct_file_full_marks_under_every_pair(loaded, drawn, set_name):
    started = time.monotonic()
    failures, results, grades = _sweep(loaded, drawn, set_name, trusted_files(set_name), EXPRESSION_PAIRS,
                                       lambda c: isinstance(c, ExpressionCheck))
    assert not failures, _report("expression checks lost points", failures, grades, time.monotonic() - started)


@pytest.mark.parametrize("set_name", SETS)
def test_a_whole_grade_of_each_correct_file_is_full_marks(loaded, set_name):
    """The complete grade (reference-code scan and summary included) for a few pairs."""
    failures = []
    for secret, identity in PAIRS[:WHOLE_PAIRS]:
        for path in trusted_files(set_name):
            result = loaded(set_name, path).grade(identity, secret)
            if result.score != result.max_score or result.max_score == 0:
                failures.append(f"{_label(path)} identity={identity!r}: {result.score} of {result.max_score}\n"
                                + "\n".join(f"  {c.name}: {c.output}" for c in result.checks if not c.passed))
    assert not failures, "\n".join(failures)


class _PairFree:
    """A wrong file's result on a check that does not depend on the pair, scored once.

    That is a public function check (not a variant's) that the pair draws as the very same
    object: the same cases and expected values, answered by the same (deterministic) file,
    scored by code that uses no seed — the one result holds under every pair."""

    def __init__(self):
        self.scored: dict[tuple[Path, int], list] = {}

    @staticmethod
    def applies(check, first) -> bool:
        return (check is first and isinstance(check, FunctionCheck) and not check.hidden
                and not getattr(check, "variant", False))

    def results(self, trusted: InProcess, path: Path, check, first, identity: str, secret: Secret) -> list:
        if not self.applies(check, first):
            return trusted.results([check], identity, secret)[0]
        if (path, id(check)) not in self.scored:
            self.scored[path, id(check)] = trusted.results([check], identity, secret)[0]
        return self.scored[path, id(check)]


@pytest.mark.parametrize("set_name", SETS)
def test_a_realistic_mistake_loses_points_under_every_pair(loaded, drawn, set_name):
    targets = mistake_targets(set_name)
    if not targets:
        pytest.skip(f"{set_name} has no mistakes file with an # expect: line")
    wrong = {path: loaded(set_name, path) for path, _, _ in targets}
    first = drawn(set_name, 0)  # the draw depends on the set and the pair only
    once = _PairFree()
    failures, graded = [], 0
    for number, (secret, identity) in enumerate(PAIRS[:MISTAKE_PAIRS_OF.get(set_name, MISTAKE_PAIRS)]):
        checks = drawn(set_name, number)
        for path, prefix, hidden in targets:
            index = next((i for i, c in enumerate(first) if c.name.startswith(prefix) and c.hidden == hidden), None)
            assert index is not None, f"{_label(path)}: no {'hidden' if hidden else 'public'} check starts with {prefix!r}"
            if isinstance(first[index], ExpressionCheck) and number >= MISTAKE_EXPRESSION_PAIRS:
                continue
            scored = once.results(wrong[path], path, checks[index], first[index], identity, secret)
            graded += 1
            if scored[0].passed:
                failures.append(f"{set_name} {_label(path)} secret={secret.value!r} identity={identity!r}\n"
                                f"  check {scored[0].name!r} gave full marks to a wrong file:\n  "
                                + scored[0].output.replace("\n", "\n  "))
    assert not failures, _report("wrong files got full marks", failures, graded, 0.0)


def _results(result) -> list[tuple]:
    return [(c.name, c.score, c.max_score, c.output, c.hidden, c.flags, c.mistake) for c in result.checks]


@pytest.mark.parametrize("set_name", SETS)
def test_the_sandbox_and_the_in_process_path_agree(loaded, set_name):
    targets = mistake_targets(set_name)
    files = [ROOT / "exercises" / set_name / "solution.py"] + [targets[0][0]] * bool(targets)
    secret = SECRETS[SETS.index(set_name) % len(SECRETS)]
    chosen = [identity for other, identity in PAIRS if other == secret][-SANDBOX_PAIRS:]
    exercise_set = sets.find_set(str(ROOT / "exercises" / set_name))
    with Grader(exercise_set, Options(secret=secret)) as grader:
        for identity in chosen:
            for path in files:
                sandboxed = grader.grade(path, identity=identity)
                trusted = loaded(set_name, path).grade(identity, secret)
                assert _results(trusted) == _results(sandboxed), (set_name, _label(path), identity)
                assert trusted.output == sandboxed.output
                assert trusted.student_output == sandboxed.student_output
