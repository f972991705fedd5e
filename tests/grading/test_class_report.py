"""The class report: a class of 40 of known composition, graded once through `quatlearn grade`,
then `quatlearn report`; its counts must equal the composition exactly, in report.md, the
gradebook and the HTML page, which a headless Chromium must render with every figure.

The class (set 02): correct files (the solution and the corpus's correct alternatives), and
wrong ones made of the solution with one corpus mistake file appended (its definitions replace
the solution's), so that each student makes exactly the mistakes that file states; plus an
inconclusive answer, a time-out and a use of quatlearn's reference code.
"""

from __future__ import annotations

import copy
import csv
import html.parser
import json
import os
import re
import shutil
import subprocess
import time
from pathlib import Path
from urllib.parse import unquote

import jsonschema
import pytest

from quatlearn.cli import main
from quatlearn.grading import feedback, report

HERE = Path(__file__).parent
SET = HERE.parents[1] / "exercises" / "02-product-matrix-inverse"
MISTAKES = HERE / "mistakes" / SET.name
CORRECT = HERE / "correct" / SET.name
CHROMIUM = "/usr/bin/chromium"

# the checks of set 02, public then hidden (prefixes of their names)
LEFT, PMAT, CONJ, NORM, INV, INVS = ("LEFT_MATRIX", "product_matrix — slide", "conjugate", "norm — unit",
                                     "inverse — unit", "INVERSE")
H_PMAT, H_INV, H_NORM = "product_matrix — random", "inverse — random", "norm — random"
CHECKS = (LEFT, PMAT, CONJ, NORM, INV, INVS, H_PMAT, H_INV, H_NORM)
POINTS = {LEFT: 2, PMAT: 1, CONJ: 1, NORM: 1, INV: 2, INVS: 2, H_PMAT: 1, H_INV: 2, H_NORM: 1}

# kind -> (how many, the source of one file, its scores where they are not full, its mistakes)
SOLUTION = (SET / "solution.py").read_text()
REFERENCE = "\n\ndef inverse(q):\n    from quatlearn import scalar\n\n    return scalar.inverse(q)\n"
LOOPS = "\n\ndef norm(q):\n    while True:\n        pass\n"
TWENTY_DIGITS = '\n\nINVERSE = tuple(c + sp.Float("1e-20", 30) * x for c in INVERSE)\n'


def _overlay(name: str) -> str:
    return SOLUTION + "\n\n" + (MISTAKES / f"{name}.py").read_text()


INVERSE_WRONG = {INV: 0.5714, INVS: 0, H_INV: 0}
CLASS = {
    "solution": (6, SOLUTION, {}, {}),
    "normalise_first": (3, (CORRECT / "normalise_first.py").read_text(), {}, {}),
    "numpy_forms": (3, (CORRECT / "numpy_forms.py").read_text(), {}, {}),
    "solve_for_inverse": (2, (CORRECT / "solve_for_inverse.py").read_text(), {}, {}),
    "norm_not_squared": (8, _overlay("norm_not_squared"), INVERSE_WRONG,
                         dict.fromkeys((INV, INVS, H_INV), "norm-not-squared")),
    "conjugate_as_inverse": (5, _overlay("conjugate_as_inverse"), INVERSE_WRONG,
                             dict.fromkeys((INV, INVS, H_INV), "conjugate-as-inverse")),
    "swapped_product": (4, _overlay("swapped_product"), {LEFT: 0, PMAT: 0.1667, H_PMAT: 0},
                        dict.fromkeys((LEFT, PMAT, H_PMAT), "swapped-product")),
    "norm_squared": (3, _overlay("norm_squared"), {NORM: 0.4, H_NORM: 0},
                     dict.fromkeys((NORM, H_NORM), "norm-squared")),
    "transposed_matrix": (2, _overlay("transposed_matrix"), {PMAT: 0.1667, H_PMAT: 0},
                          dict.fromkeys((PMAT, H_PMAT), "transposed-product-matrix")),
    "inverse_not_conjugated": (1, _overlay("inverse_not_conjugated"), INVERSE_WRONG, {}),
    "twenty_digits": (1, SOLUTION + TWENTY_DIGITS, {INVS: 0}, {}),
    "loops": (1, SOLUTION + LOOPS, {NORM: 0, H_NORM: 0}, {}),
    "reference": (1, SOLUTION + REFERENCE, {INV: 0, H_INV: 0}, {}),
}
STUDENTS = sum(count for count, *_ in CLASS.values())
#: one student's name is a spreadsheet formula: the gradebook must not run it; another's is
#: markup (the one listed for reference code): the pages must show it, not run it
FORMULA, MARKUP = "=2+5", "<b>ref*_1"


def _names() -> dict[str, str]:
    """student name -> kind"""
    names = {f"{kind}-{i}": kind for kind, (count, *_) in CLASS.items() for i in range(1, count + 1)}
    names[FORMULA] = names.pop("solution-1")
    names[MARKUP] = names.pop("reference-1")
    return names


def _expected_scores(kind: str) -> dict[str, float]:
    return {check: CLASS[kind][2].get(check, POINTS[check]) for check in CHECKS}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """(submissions, grades, report folder, seconds the report took): graded and reported once."""
    root = tmp_path_factory.mktemp("class")
    submissions = root / "submissions"
    submissions.mkdir()
    for name, kind in _names().items():
        (submissions / f"{name}.py").write_text(CLASS[kind][1])
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("QUATLEARN_GRADING_SEED", "class-report")
        assert main(["grade", str(SET), str(submissions), "--out", str(root / "grades"), "--jobs", "2"]) == 0
    started = time.monotonic()
    assert main(["report", str(root / "grades"), "--out", str(root / "report")]) == 0
    seconds = time.monotonic() - started
    print(f"quatlearn report of {STUDENTS} submissions: {seconds:.2f} s")
    return submissions, root / "grades", root / "report", seconds


def _check(name: str) -> str:
    """The prefix in CHECKS that ``name`` starts with (hidden ones are named apart)."""
    found = [prefix for prefix in CHECKS if name.startswith(prefix)]
    assert len(found) == 1, name
    return found[0]


def _records(grades: Path) -> dict[str, dict]:
    return {r["submission"]: r for r in
            (json.loads(p.read_text())["extra_data"]["record"] for p in grades.glob("*.json"))}


def test_the_composition_is_what_grading_gave(graded):
    """The known composition holds record by record (so the counts below are exact)."""
    records = _records(graded[1])
    assert len(records) == STUDENTS == 40
    for name, kind in _names().items():
        record = records[name]
        checks = {_check(c["name"]): c for c in record["checks"]}
        assert {k: round(c["score"], 4) for k, c in checks.items()} == _expected_scores(kind), name
        assert {k: c["mistake"] for k, c in checks.items() if c["mistake"]} == CLASS[kind][3], name
        assert [k for k, c in checks.items() if c["inconclusive"]] == ([INVS] if kind == "twenty_digits" else [])
        assert [k for k, c in checks.items() if c["timed_out"]] == ([NORM, H_NORM] if kind == "loops" else [])
        assert [k for k, c in checks.items() if c["reference_code"]] == ([INV, H_INV] if kind == "reference" else [])
        assert record["path"] == str(graded[0] / f"{name}.py")


def test_every_record_validates_against_the_schema_file(graded):
    schema = report.record_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)  # the schema checked once, above
    for path in graded[1].glob("*.json"):
        data = json.loads(path.read_text())
        report.validate_gradescope(data)  # still a valid results.json
        validator.validate(data["extra_data"]["record"])
    broken = copy.deepcopy(data["extra_data"]["record"])
    broken["checks"][0]["timed_out"] = "no"
    with pytest.raises(jsonschema.ValidationError):
        report.validate_record(broken)


# -- what the report says ---------------------------------------------------------------------


def _expected_totals() -> dict[str, float]:
    return {name: round(sum(_expected_scores(kind).values()), 4) for name, kind in _names().items()}


def _expected_histogram() -> list[int]:
    counts = [0] * 10
    for total in _expected_totals().values():
        counts[min(int(100 * total / 13 // 10), 9)] += 1
    return counts


def _expected_passed() -> dict[str, int]:
    return {check: sum(_expected_scores(kind)[check] == POINTS[check] for kind in _names().values())
            for check in CHECKS}


def _expected_mistakes() -> dict[str, dict[str, int]]:
    counts: dict[str, dict[str, int]] = {}
    for kind in _names().values():
        for check, mistake in CLASS[kind][3].items():
            counts.setdefault(check, {}).setdefault(mistake, 0)
            counts[check][mistake] += 1
    return counts


def _sections(markdown: str) -> dict[str, str]:
    parts = re.split(r"^## (.+)$", markdown, flags=re.MULTILINE)
    return dict(zip(parts[1::2], parts[2::2]))


def _md_rows(section: str) -> list[list[str]]:
    rows = [line.strip("|").split(" | ") for line in section.splitlines() if line.startswith("| ")]
    return [[cell.strip() for cell in row] for row in rows[1:]]  # without the header


def _unescape(text: str) -> str:
    return re.sub(r"\\(.)", r"\1", text)


def test_report_md_counts_equal_the_composition(graded):
    text = (graded[2] / "report.md").read_text()
    sections = _sections(text)
    assert f"40 submissions of set {SET.name}" in text
    full = sum(t == 13 for t in _expected_totals().values())
    assert f"{full} of 40 with full marks" in text and full == 14
    # the histogram
    assert _md_rows(sections["Score distribution"]) == [["submissions", *map(str, _expected_histogram())]]
    # pass rates, in the graded order
    rows = _md_rows(sections["Checks"])
    assert [_check(_unescape(name)) for name, *_ in rows] == list(CHECKS)
    passed = _expected_passed()
    assert [r[1].split(" (")[0] for r in rows] == [f"{passed[c]} of 40" for c in CHECKS]
    assert passed[INV] == 25 and passed[CONJ] == 40
    # the mistakes, check by check, in words
    per_check = dict(zip(*[iter(re.split(r"^### (.+)$", sections["Mistakes, check by check"],
                                         flags=re.MULTILINE)[1:])] * 2))
    found = {}
    for heading, body in per_check.items():
        check = _check(_unescape(heading))
        counts = {m: int(n) for n, m in re.findall(r"^- \*\*(\d+) of 40.*`([a-z-]+)`$", body, re.MULTILINE)}
        if counts:
            found[check] = counts
    assert found == _expected_mistakes()
    # the catalogue's words: "8 of 40 divided by ‖q‖" under the inverse check
    inverse = next(body for heading, body in per_check.items() if heading.startswith("inverse — unit"))
    assert "- **8 of 40 divided by ‖q‖**; the inverse is q\\*/‖q‖²" in inverse
    assert "- **5 of 40 used the conjugate q\\* as the inverse**" in inverse
    assert "- 1 of 40 lost points with no mistake recognised." in inverse  # inverse_not_conjugated


def test_report_md_lists_the_answers_to_review_with_links_to_the_submissions(graded):
    submissions, _, out, _ = graded
    sections = _sections((out / "report.md").read_text())

    def listed(title):
        rows = _md_rows(sections[title])
        links = [re.fullmatch(r"\[(.+)\]\((.+)\)", row[0]).groups() for row in rows]
        for name, link in links:  # each link leads to the submission from the report's folder
            assert (out / unquote(link)).resolve() == (submissions / f"{_unescape(name)}.py").resolve()
        return {_unescape(name): _unescape(row[1]) for (name, _), row in zip(links, rows)}

    review = listed("Inconclusive answers to review")
    assert list(review) == ["twenty_digits-1"] and review["twenty_digits-1"].startswith("INVERSE")
    timeouts = listed("Time-outs")
    assert list(timeouts) == ["loops-1"]
    assert [_check(name) for name in timeouts["loops-1"].split("; ")] == [NORM, H_NORM]
    reference = listed("Reference code (no credit)")
    assert list(reference) == [MARKUP]
    assert [_check(name) for name in reference[MARKUP].split("; ")] == [INV, H_INV]
    assert "| [\\<b\\>ref\\*\\_1](../submissions/%3Cb%3Eref%2A_1.py) |" in sections["Reference code (no credit)"]
    slowest = _md_rows(sections["The 10 slowest submissions"])
    records = _records(graded[1])
    assert [float(row[1]) for row in slowest] == sorted((round(r["seconds"], 2) for r in records.values()),
                                                     reverse=True)[:10]
    assert "Grader errors" not in sections


def test_gradebook_csv_has_student_id_total_and_a_column_per_check(graded):
    with (graded[2] / "gradebook.csv").open(newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    assert rows[0][:2] == ["Student ID", "Total"] and [_check(n) for n in rows[0][2:]] == list(CHECKS)
    body = {row[0]: row for row in rows[1:]}
    expected = _expected_totals()
    assert "'" + FORMULA in body and FORMULA not in body  # escaped, so no spreadsheet runs it
    expected["'" + FORMULA] = expected.pop(FORMULA)
    assert {name: float(row[1]) for name, row in body.items()} == pytest.approx(expected, abs=1e-4)
    for name, row in body.items():
        kind = _names()[name.lstrip("'")]
        assert [float(cell) for cell in row[2:]] == pytest.approx([_expected_scores(kind)[c] for c in CHECKS])
    assert list(body) == sorted(body, key=lambda n: n.lstrip("'"))


class _Page(html.parser.HTMLParser):
    """The text of an HTML page, its links and its images."""

    def __init__(self):
        super().__init__()
        self.text, self.links, self.images, self.tags = [], [], [], set()

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.tags.add(tag)
        if tag == "a":
            self.links.append(attrs["href"])
        elif tag == "img":
            self.images.append(attrs)

    def handle_data(self, data):
        self.text.append(data)


def test_the_html_page_says_the_same_and_embeds_its_figures(graded):
    import base64

    out = graded[2]
    page = _Page()
    page.feed((out / "index.html").read_text())
    text = "".join(page.text)
    assert "8 of 40 divided by ‖q‖; the inverse is q*/‖q‖²" in text
    assert all(f"{_expected_passed()[c]} of 40 (" in text for c in CHECKS)
    assert "script" not in page.tags and "b" not in page.tags  # the markup name is text
    assert MARKUP in text
    # self-contained: the figures are data URIs holding the same PNGs as the files
    assert [i["data-figure"] for i in page.images] == ["scores.png", "checks.png", "mistakes.png"]
    for image in page.images:
        assert base64.b64decode(image["src"].split(",", 1)[1]) == (out / image["data-figure"]).read_bytes()
    assert all((out / p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in ("scores.png", "checks.png"))
    assert {(out / unquote(link)).resolve() for link in page.links} >= {
        (graded[0] / f"{n}.py").resolve() for n in ("twenty_digits-1", "loops-1", MARKUP)}


# -- a real browser ---------------------------------------------------------------------------

#: for each image: its figure, its naturalWidth and the share of its pixels that are drawn (not
#: white, not transparent), read back through a canvas
_PROBE = """<script>
window.addEventListener("load", () => {
  const probe = image => {
    if (!image.naturalWidth) return [image.dataset.figure, 0, 0];
    const canvas = document.createElement("canvas");
    canvas.width = image.naturalWidth;
    canvas.height = image.naturalHeight;
    const context = canvas.getContext("2d");
    context.drawImage(image, 0, 0);
    const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
    let inked = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      if (pixels[i + 3] > 0 && Math.min(pixels[i], pixels[i + 1], pixels[i + 2]) < 200) inked++;
    }
    return [image.dataset.figure, image.naturalWidth, inked / (pixels.length / 4)];
  };
  const out = document.createElement("pre");
  out.id = "probe";
  out.textContent = JSON.stringify([...document.images].map(probe));
  document.body.append(out);
});
</script>"""


def _chromium(tmp_path: Path, page: Path, *extra: str) -> subprocess.CompletedProcess:
    profile = tmp_path / f"profile-{len(list(tmp_path.glob('profile-*')))}"
    command = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               f"--user-data-dir={profile}", "--window-size=1200,2000", *extra, page.as_uri()]
    return subprocess.run(command, capture_output=True, text=True, timeout=120, cwd=tmp_path)


def _probe(tmp_path: Path, page: Path) -> list:
    """[figure, naturalWidth, complete] for every image, as Chromium loaded ``page`` (a copy
    with a probe script, next to the original so that relative links stay the same)."""
    probed = page.with_name(f"probe-{page.name}")
    probed.write_text(page.read_text().replace("</body>", _PROBE + "\n</body>"))
    try:
        done = _chromium(tmp_path, probed, "--dump-dom", "--virtual-time-budget=5000")
    finally:
        probed.unlink()
    found = re.search(r'<pre id="probe">(.*?)</pre>', done.stdout, re.DOTALL)
    assert found, done.stderr[-2000:]
    return json.loads(html.unescape(found.group(1)))


@pytest.mark.skipif(not os.access(CHROMIUM, os.X_OK),
                    reason=f"needs Chromium at {CHROMIUM} (Debian/Ubuntu: apt-get install -y chromium)")
def test_chromium_renders_the_page_with_every_figure(graded, tmp_path):
    from matplotlib import image

    out = graded[2]
    probed = _probe(tmp_path, out / "index.html")
    assert [(figure, width) for figure, width, _ in probed] == [
        ("scores.png", 750), ("checks.png", 750), ("mistakes.png", 750)]
    assert all(inked > 0.02 for *_, inked in probed), probed
    # the probe tells a broken figure: the same page with one PNG cut short, and with one not a PNG
    text = (out / "index.html").read_text()
    data = re.search(r'src="data:image/png;base64,([^"]+)"[^>]*data-figure="checks.png"', text)
    for number, payload in enumerate((data.group(1)[:400], "bm90IGEgcG5n")):
        broken = tmp_path / f"broken-{number}" / "index.html"
        broken.parent.mkdir()
        broken.write_text(text[:data.start(1)] + payload + text[data.end(1):])
        checks = _probe(tmp_path, broken)[1]
        assert checks[2] < 0.001, checks
    # the screenshot shows the figures' colours: the histogram's blue bars, the pass rates' green
    shot = tmp_path / "page.png"
    done = _chromium(tmp_path, out / "index.html", f"--screenshot={shot}")
    assert shot.is_file(), done.stderr[-2000:]
    pixels = (image.imread(shot)[..., :3] * 255).round()
    for colour in ((0x3B, 0x6E, 0xA8), (0x3A, 0x9A, 0x5B)):
        share = (abs(pixels - colour).max(axis=-1) <= 2).mean()
        assert share > 0.01, (colour, share)


# -- bad input ------------------------------------------------------------------------------------


def _fails(capsys, argv: list[str], *fragments: str) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    for fragment in fragments:
        assert fragment in " ".join(err.split()), err


@pytest.fixture
def two(graded, tmp_path):
    """A grades folder of two of the class's results, to break."""
    folder = tmp_path / "grades"
    folder.mkdir()
    for name in ("solution-2.json", "loops-1.json"):
        shutil.copy(graded[1] / name, folder / name)
    return folder


def test_a_missing_or_empty_grades_folder_exits_2(capsys, tmp_path):
    _fails(capsys, ["report", str(tmp_path / "nowhere"), "--out", str(tmp_path / "r")],
           f"GRADES_DIR {tmp_path / 'nowhere'}: no such folder")
    (tmp_path / "empty").mkdir()
    _fails(capsys, ["report", str(tmp_path / "empty"), "--out", str(tmp_path / "r")],
           "no results (*.json) in it", "quatlearn grade SET SUBMISSIONS --out")
    assert not (tmp_path / "r").exists()  # nothing made for a report that could not be written


@pytest.mark.parametrize(("change", "field", "problem"), [
    (lambda r: r["checks"][3].update(score="x"), "extra_data.record.checks[3].score", "expected number, got \"x\""),
    (lambda r: r["checks"][0].pop("hidden"), "extra_data.record.checks[0]", "missing field 'hidden'"),
    (lambda r: r.update(version=7), "extra_data.record.version", "expected 1, got 7"),
    (lambda r: r["checks"][1].update(mistake="Not An Id"), "extra_data.record.checks[1].mistake",
     "expected a mistake id"),
    (lambda r: r.update(seconds=-1), "extra_data.record.seconds", "expected at least 0, got -1"),
])
def test_a_malformed_record_names_the_file_and_the_field(capsys, two, tmp_path, change, field, problem):
    path = two / "loops-1.json"
    data = json.loads(path.read_text())
    change(data["extra_data"]["record"])
    path.write_text(json.dumps(data))
    _fails(capsys, ["report", str(two), "--out", str(tmp_path / "r")], f"{path}: {field}: {problem}")


def test_a_results_file_without_a_record_or_not_json_exits_2(capsys, two, tmp_path):
    path = two / "loops-1.json"
    data = json.loads(path.read_text())
    del data["extra_data"]["record"]
    path.write_text(json.dumps(data))
    _fails(capsys, ["report", str(two), "--out", str(tmp_path / "r")],
           f"{path}: extra_data.record: missing", "re-grade the folder")
    path.write_text('{"score": 1,')
    _fails(capsys, ["report", str(two), "--out", str(tmp_path / "r")], f"{path}: not valid JSON")


def test_records_of_two_sets_exit_2(capsys, two, tmp_path):
    path = two / "solution-2.json"
    data = json.loads(path.read_text())
    data["extra_data"]["record"]["set"] = "03-rotation"
    path.write_text(json.dumps(data))
    _fails(capsys, ["report", str(two), "--out", str(tmp_path / "r")],
           "extra_data.record.set is '03-rotation'", "report on one set at a time")


def test_a_folder_that_is_not_empty_needs_force_and_keeps_other_files(capsys, two, tmp_path):
    out = tmp_path / "r"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    (out / "mistakes.png").write_bytes(b"stale")
    _fails(capsys, ["report", str(two), "--out", str(out)], "the folder is not empty", "--force")
    assert sorted(p.name for p in out.iterdir()) == ["mistakes.png", "notes.txt"]
    assert main(["report", str(two), "--out", str(out), "--force"]) == 0
    # two students, no mistake recognised: no mistakes figure, and the stale one is gone
    assert sorted(p.name for p in out.iterdir()) == ["checks.png", "gradebook.csv", "index.html", "notes.txt",
                                                     "report.md", "scores.png"]
    assert (out / "notes.txt").read_text() == "mine"
    assert "No catalogued mistake was recognised." in (out / "report.md").read_text()
    assert "2 submissions" in capsys.readouterr().out


def test_the_grades_folder_itself_is_refused_even_with_force(capsys, two):
    _fails(capsys, ["report", str(two), "--out", str(two), "--force"], "is GRADES_DIR itself")
    assert sorted(p.name for p in two.iterdir()) == ["loops-1.json", "solution-2.json"]


def test_an_out_path_that_is_a_file_exits_2(capsys, two, tmp_path):
    (tmp_path / "file").write_text("x")
    _fails(capsys, ["report", str(two), "--out", str(tmp_path / "file")],
           "cannot write the report there: it exists and is not a folder")


def test_without_matplotlib_the_report_names_the_extra_to_install(capsys, two, tmp_path, monkeypatch):
    from importlib.util import find_spec

    monkeypatch.setattr("quatlearn.cli.report.find_spec", lambda name: None if name == "matplotlib" else find_spec(name))
    _fails(capsys, ["report", str(two), "--out", str(tmp_path / "r")],
           "quatlearn report needs matplotlib", "pip install quatlearn[notebooks] or quatlearn[test]")
    assert not (tmp_path / "r").exists()


def test_a_mistake_not_in_the_catalogue_is_named_as_such():
    from quatlearn.grading import classreport

    assert classreport.headline("norm-not-squared", 12, 40)[0] == "12 of 40 divided by ‖q‖"
    assert classreport.headline("swapped-product", 3, 40)[0] == "3 of 40: terms right, order q2·q1"
    words, rest = classreport.headline("made-up", 1, 40)
    assert (words, rest) == ("1 of 40: made-up", " (not in this quatlearn's mistake catalogue)")
    assert "made-up" not in feedback.MESSAGES


def test_a_grader_error_is_listed_not_scored_and_timed_checks_are_shown(capsys, two, tmp_path):
    path = two / "loops-1.json"
    data = json.loads(path.read_text())
    data["extra_data"]["record"].update(checks=[], score=0, grader_error="RuntimeError: the grader broke")
    path.write_text(json.dumps(data))
    path = two / "solution-2.json"
    data = json.loads(path.read_text())
    for seconds, check in enumerate(data["extra_data"]["record"]["checks"]):
        check["seconds"] = seconds / 10
    path.write_text(json.dumps(data))
    out = tmp_path / "r"
    assert main(["report", str(two), "--out", str(out)]) == 0
    text = (out / "report.md").read_text()
    sections = _sections(text)
    assert "2 submissions of set 02-product-matrix-inverse (1 not graded: see Grader errors); mean 100.0%" in text
    assert _md_rows(sections["Grader errors"])[0][1] == "RuntimeError: the grader broke"
    assert _md_rows(sections["Score distribution"]) == [["submissions", *"000000000"] + ["1"]]
    slowest = {_unescape(row[0].split("]")[0][1:]): row for row in _md_rows(sections["The 2 slowest submissions"])}
    assert _check(_unescape(slowest["solution-2"][2])) == H_NORM and slowest["solution-2"][2].endswith("(0.80 s)")
    assert slowest["loops-1"][2] == "not timed"
    rows = {row[0]: row for row in csv.reader((out / "gradebook.csv").open(newline=""))}
    assert rows["loops-1"][1:] == [""] * 10 and rows["solution-2"][1] == "13"
    # a folder the report made, and its files, are the instructor's only
    assert os.stat(out).st_mode & 0o777 == 0o700
    assert {os.stat(p).st_mode & 0o777 for p in out.iterdir()} == {0o600}
