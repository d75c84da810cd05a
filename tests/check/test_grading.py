"""``dynsym grade``: a class of generated submissions, some malformed, some hostile."""

from __future__ import annotations

import csv
import io
import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from dynsym.check import grading
from dynsym.check.grading import grade, grade_file, write
from dynsym.check.settings import Settings

from .models import PENDULUM

#: Answers, each written in a few ways (students write alike; the memo checks each once)
RIGHT = {"x": ["a + l*sin(theta)", "l*sin(theta) + a", r"a + l \sin{\theta}"],
         "omega": ["[theta', w*sin(theta), w*cos(theta)]", "theta'*B.x + w*N.z"],
         "eom_1": ["theta'' + g/l*sin(theta) = w^2*(a + l*sin(theta))*cos(theta)/l",
                   "m*l^2*theta'' + m*g*l*sin(theta) - m*l*w^2*(a + l*sin(theta))*cos(theta)"]}
WRONG = {"x": ["a - l*sin(theta)", "a + l*cos(theta)"],
         "omega": ["[theta', w*cos(theta), w*sin(theta)]", "theta'*B.x"],
         "eom_1": ["theta'' + g/l*theta = 0", "theta'' + g/l*sin(theta) = 0"]}
HOSTILE = [
    "[answers]\nx = '''__import__('os').system('touch {mark}')'''\n",
    "[answers]\nx = '9^9^9^9'\n",
    "[answers]\nx = '" + "(" * 3000 + "'\n",
    "[answers]\nx = '''().__class__.__bases__[0].__subclasses__()'''\n",
    "[answers]\nx = '(a + l + w + theta)^1000'\n",           # runs out of time
]
MALFORMED = ["[answers\n", "not toml at all = = =\n", "[answers]\nx = 3\n", "",
             "\xff\xfe garbage", "[answers]\n" + "x = [" * 2000 + "\n", "[answers]\nzz = '1'\n"]


def _class(folder, mark, count=200, seed=7):
    """``count`` submissions: right and wrong answers mixed, every 10th malformed or
    hostile; returns the expected score of each well-formed one."""
    rng = random.Random(seed)
    expected = {}
    for i in range(count):
        name = f"s{i:03d}"
        path = folder / f"{name}.toml"
        if i % 10 == 3:
            path.write_bytes(MALFORMED[(i // 10) % len(MALFORMED)].encode("latin-1"))
        elif i % 10 == 7:
            path.write_text(HOSTILE[(i // 10) % len(HOSTILE)].replace("{mark}", str(mark)))
        else:
            picks = {n: rng.random() < 0.7 for n in RIGHT}
            lines = [f"{n} = '''{rng.choice((RIGHT if ok else WRONG)[n])}'''"
                     for n, ok in picks.items()]
            path.write_text("[answers]\n" + "\n".join(lines) + "\n")
            expected[name] = sum(picks.values()) / len(picks)
    return expected


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    folder = tmp_path_factory.mktemp("class")
    problem = folder / "pendulum.dyn"
    problem.write_text(PENDULUM)
    (folder / "pendulum.check.toml").write_text("[check]\nseconds = 2\nrequired = "
                                                "['x', 'omega', 'eom_1']\n")
    submissions = folder / "submissions"
    submissions.mkdir()
    mark = folder / "pwned"
    expected = _class(submissions, mark)
    book = grade(problem, submissions, jobs=2)
    return book, expected, mark, folder


def test_every_well_formed_submission_is_graded_right(graded):
    book, expected, _, _ = graded
    scores = {row.student: row.score for row in book.rows}
    assert len(book.rows) == 200
    assert all(abs(scores[s] - e) < 1e-6 for s, e in expected.items())


def test_broken_and_hostile_submissions_only_affect_their_row(graded):
    book, expected, mark, _ = graded
    others = [row for row in book.rows if row.student not in expected]
    assert len(others) == 40 and all(row.score == 0 for row in others)
    errors = [row for row in others if row.error]
    assert len(errors) >= 12            # the malformed files that are not even TOML answers
    assert not mark.exists()


def test_gradebook_csv_and_json(graded, tmp_path):
    book, expected, _, _ = graded
    table, report = write(book, tmp_path / "out")
    rows = list(csv.DictReader(io.StringIO(table.read_text())))
    assert list(rows[0]) == ["student", "score", "x", "omega", "eom_1", "unanswered",
                             "error"]
    assert len(rows) == 200
    nothing = next(r for r in rows if r["student"] == "s063")    # [answers] zz = '1'
    assert nothing["unanswered"] == "x omega eom_1" and nothing["x"] == "0.0"
    data = json.loads(report.read_text())
    assert data["summary"]["students"] == 200
    assert data["summary"]["unusable"] == sum(1 for r in book.rows if r.error)
    first = next(s for s in data["students"] if s["student"] in expected)
    assert list(first["results"][0]) == ["name", "correct", "score", "feedback"]
    assert next(s for s in data["students"] if s["student"] == "s063")["unanswered"] == [
        "x", "omega", "eom_1"]


def test_a_missing_folder_is_an_error(tmp_path):
    with pytest.raises(NotADirectoryError):
        grade(tmp_path / "p.dyn", tmp_path / "nowhere")


def test_an_unreadable_file_is_its_own_row(tmp_path):
    from .models import pendulum
    row = grade_file(tmp_path / "gone.toml", pendulum(), Settings())
    assert row.error and row.score == 0


def test_an_entry_that_is_no_submission_is_not_in_the_mean(tmp_path, capsys):
    """A notes file beside two students (one right, one unusable): the summary said
    "graded 3 submissions" and averaged in the notes' 0; it is one entry not graded, and
    the mean is the two students' (an unusable answers file is a student's 0)."""
    from dynsym.cli import main
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(PENDULUM)
    folder = tmp_path / "class"
    folder.mkdir()
    right = "[answers]\n" + "\n".join(f"{n} = '''{v[0]}'''" for n, v in RIGHT.items())
    (folder / "ada.toml").write_text(right + "\n")
    (folder / "bob.toml").write_text("[answers\n")                  # unusable: scored 0
    (folder / "notes.txt").write_text(right + "\n")                # no submission
    book = grade(problem, folder)
    summary = book.to_dict()["summary"]
    ada = next(row.score for row in book.rows if row.student == "ada")
    assert ada > 0 and (summary["students"], summary["unusable"], summary["not_graded"]) == (
        2, 1, 1)
    assert summary["mean"] == pytest.approx(ada / 2)
    assert main(["grade", str(problem), str(folder), "-o", str(tmp_path / "out")]) == 0
    assert capsys.readouterr().out.startswith(
        f"graded 2 submissions (mean score {ada / 2:g}, 1 unusable; 1 entry not graded): ")


def test_an_unusable_answer_is_placed_in_the_students_file(tmp_path):
    """The row's feedback names the file as the folder holds it (``eve.toml:2:...``, as
    ``dynsym check`` names its answers file); it said ``eve:2:...``."""
    from .models import pendulum
    (tmp_path / "eve.toml").write_text("[answers]\nx = 'a + l*sin(theta)*'\n")
    row = grade_file(tmp_path / "eve.toml", pendulum(), Settings())
    (verdict,) = [v for v in row.report.results if v.name == "x"]
    assert row.student == "eve"
    assert verdict.feedback.startswith("unusable answer: eve.toml:2:"), verdict.feedback

def _distinct_class(folder, count):
    """A problem and ``count`` students whose right answers all differ in their text (so
    the memo checks every one); the problem's path."""
    problem = folder / "pendulum.dyn"
    problem.write_text(PENDULUM)
    (folder / "class").mkdir()
    for k in range(2, count + 2):
        (folder / "class" / f"s{k}.toml").write_text(
            f"[answers]\nx = '''a + l*sin(theta)*{k}/{k}'''\n"
            f"omega = '''theta'*B.x + {k}*w*N.z/{k}'''\n")
    return problem


def test_each_student_is_checked_in_one_child(tmp_path, monkeypatch):
    from dynsym.check import sandbox
    forks = tmp_path / "forks"
    real = sandbox._start

    def counted(*args):                       # in the parent and in every child
        with open(forks, "a") as log:
            log.write(f"{os.getpid()}\n")
        return real(*args)

    monkeypatch.setattr(sandbox, "_start", counted)
    book = grade(_distinct_class(tmp_path, 3), tmp_path / "class", jobs=1)
    assert [[v.correct for v in row.report.results[:2]] for row in book.rows] == \
        [[True, True]] * 3
    assert forks.read_text().split() == [str(os.getpid())] * 3      # no fork in a child


def test_a_student_whose_child_dies_is_graded_answer_by_answer(tmp_path, monkeypatch):
    monkeypatch.setattr(grading, "check_timed",
                        lambda *args, **kwargs: os.kill(os.getpid(), signal.SIGKILL))
    book = grade(_distinct_class(tmp_path, 2), tmp_path / "class", jobs=2)
    assert [(row.error, [v.correct for v in row.report.results[:2]]) for row in book.rows] \
        == [(None, [True, True])] * 2


def test_reading_a_file_outside_a_students_child_is_limited_too(monkeypatch):
    """Where no student's child holds it (a Dask worker), the answers file is read in a
    limited child of its own: a reading that never ends costs its row, not the worker."""
    from .models import pendulum

    def endless(*args):                      # (in this process it would end the test)
        time.sleep(30)
        raise AssertionError("the file was read without a limit")

    monkeypatch.setattr(grading, "_sheet", endless)
    monkeypatch.setattr(grading, "SHEET_SECONDS", 0.5)
    row = grading.grade_submission("s1", b"[answers]\n", pendulum(), Settings())
    assert row.error.startswith("unreadable submission: ")


def test_grading_on_a_dask_cluster_gives_the_same_gradebook(graded):
    distributed = pytest.importorskip("dask.distributed")
    book, expected, _, folder = graded
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        on_dask = grade(folder / "pendulum.dyn", folder / "submissions",
                        pattern="s00*.toml", scheduler=cluster.scheduler_address)
    graded = on_dask.rows[:10]              # right, wrong, malformed and hostile ones
    assert graded == book.rows[:10]
    assert all(r.error == "not graded: the name does not match s00*.toml"
               for r in on_dask.rows[10:])      # every other file still has its row


def test_an_unreachable_scheduler_is_an_error(tmp_path, monkeypatch):
    pytest.importorskip("dask.distributed")
    from dynsym.check import grading
    monkeypatch.setattr(grading, "CONNECT_SECONDS", 1)
    from dynsym.errors import DynsymError
    problem = tmp_path / "p.dyn"
    problem.write_text("frame N\nfind angvel(N, N) in N\n")
    (tmp_path / "ada.toml").write_text("[answers]\n")       # a folder with a student
    with pytest.raises(DynsymError, match="cannot reach the Dask scheduler"):
        grade(problem, tmp_path, scheduler="tcp://127.0.0.1:9")


def _hostile_folder(folder):
    """A class of hostile files besides two good students; the files' names."""
    right = "[answers]\n" + "\n".join(f"{n} = '''{v[0]}'''" for n, v in RIGHT.items()) + "\n"
    (folder / "ada.toml").write_text(right)
    (folder / "UPPER.TOML").write_text(right)
    (folder / "victim.toml").write_text(right)                  # its child is killed
    (folder / "noext").write_text(right)
    os.mkfifo(folder / "fifo.toml")
    (folder / "passwd.toml").symlink_to("/etc/passwd")
    (folder / '=HYPERLINK("evil").toml').write_text(right)
    keys = "".join(f"{_base36(i)}=''\n" for i in range(116_594))      # 0.9 MB
    (folder / "keys.toml").write_text("[answers]\n" + keys)
    (folder / "nested.toml").write_text("[answers]\nx = " + "[" * 500_000 + "\n")
    (folder / "dir.toml").mkdir()
    (folder / ".hidden.toml").write_text(right)


def _base36(number: int) -> str:
    digits = "0123456789abcdefghijklmnopqrstuvwxyz"
    text = ""
    while True:
        number, digit = divmod(number, 36)
        text = digits[digit] + text
        if not number:
            return text


@pytest.fixture(scope="module")
def hostile(tmp_path_factory):
    folder = tmp_path_factory.mktemp("hostile")
    problem = folder / "pendulum.dyn"
    problem.write_text(PENDULUM)
    (folder / "pendulum.check.toml").write_text(        # the answers RIGHT gives
        "[check]\nseconds = 1\nrequired = " + json.dumps(sorted(RIGHT)) + "\n")
    submissions = folder / "submissions"
    submissions.mkdir()
    _hostile_folder(submissions)
    real = grading.grade_submission

    def killed(student, *args):
        if student == "victim":
            os.kill(os.getpid(), signal.SIGKILL)
        return real(student, *args)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(grading, "grade_submission", killed)
        start = time.monotonic()
        book = grade(problem, submissions, jobs=2)
        seconds = time.monotonic() - start
    return book, seconds, folder


def test_every_hostile_file_gets_its_row(hostile):
    book, seconds, _ = hostile
    rows = {row.student: row for row in book.rows}
    assert sorted(rows) == ['=HYPERLINK("evil")', "UPPER", "ada", "dir",
                            "fifo", "keys", "nested", "noext", "passwd", "victim"]
    assert rows["ada"].score == rows["UPPER"].score == 1.0
    assert rows['=HYPERLINK("evil")'].score == 1.0
    assert rows["fifo"].error == "unreadable submission: not a regular file"
    assert rows["dir"].error == "unreadable submission: Is a directory"
    assert rows["passwd"].error == "not graded: a symbolic link (links are not followed)"
    assert rows["noext"].error == "not graded: the name does not match *.toml"
    assert "died" in rows["victim"].error
    assert "nested more than 100 levels deep" in rows["nested"].error
    assert rows["keys"].error == "computed for longer than the CPU time limit of 12 s"
    assert book.status == "complete" and seconds < 120


def test_no_cell_of_the_gradebook_is_a_formula(hostile, tmp_path):
    book, _, _ = hostile
    table, report = write(book, tmp_path)
    cells = [cell for row in csv.reader(io.StringIO(table.read_text())) for cell in row]
    assert "'=HYPERLINK(\"evil\")" in cells
    assert not [c for c in cells if c.startswith(grading.FORMULA)]
    assert json.loads(report.read_text())["summary"]["status"] == "complete"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["gradebook.csv", "grades.json"]


def _state(pid: str) -> str:
    """A process's state letter (``R``, ``S``, ``T`` stopped, ``Z`` zombie; ``X`` gone)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return "X"


def _stopped_while_grading(run) -> bool:
    """Freeze the grading's process group once it has a child; True when a child is then
    alive, frozen mid-answer (not a zombie whose result the parent may read before it
    sees a signal), else thaw it."""
    listed = Path(f"/proc/{run.pid}/task/{run.pid}/children")
    if not listed.read_text().strip():
        return False
    os.killpg(run.pid, signal.SIGSTOP)
    children = listed.read_text().split()
    while any(_state(c) in "RSD" for c in children + [str(run.pid)]):   # stopping
        time.sleep(0.001)
    if any(_state(c) in "tT" for c in children):
        return True
    os.killpg(run.pid, signal.SIGCONT)
    return False


def test_ctrl_c_leaves_a_gradebook_that_says_so(tmp_path):
    """Deterministic under load: every student's answer is a different slow one (the memo
    cannot shortcut the later ones, as it did when they were all alike and the grading
    could end before the signal), and Ctrl-C is sent while the group is frozen with a
    grading child alive, so the parent handles it before that child can finish."""
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(PENDULUM)
    submissions = tmp_path / "submissions"
    submissions.mkdir()
    for i in range(4):                                      # each runs out of time or memory
        (submissions / f"s{i}.toml").write_text(
            f"[answers]\nx = '(a + l + w + theta + {i})^1000'\n")
    out = tmp_path / "out"
    out.mkdir()
    (out / "gradebook.csv").write_text("student,score\nold,1.0\n")
    run = subprocess.Popen([sys.executable, "-m", "dynsym", "grade", str(problem),
                            str(submissions), "--jobs", "1", "-o", str(out)],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           start_new_session=True)
    deadline = time.monotonic() + 120
    while not _stopped_while_grading(run):                  # grading has begun
        assert time.monotonic() < deadline and run.poll() is None
        time.sleep(0.01)
    os.killpg(run.pid, signal.SIGINT)                       # what Ctrl-C sends
    os.killpg(run.pid, signal.SIGCONT)
    stdout, stderr = run.communicate(timeout=60)
    assert run.returncode == 130 and "Traceback" not in stderr, stderr
    assert "grading interrupted" in stderr
    rows = list(csv.DictReader(io.StringIO((out / "gradebook.csv").read_text())))
    assert [r["student"] for r in rows] == ["s0", "s1", "s2", "s3"]
    assert rows[-1]["error"] == "not graded: the run was interrupted"
    assert json.loads((out / "grades.json").read_text())["summary"]["status"] == "interrupted"
