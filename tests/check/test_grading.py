"""``dynsym grade``: a class of generated submissions, some malformed, some hostile."""

from __future__ import annotations

import csv
import io
import json
import random

import pytest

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


def test_grading_on_a_dask_cluster_gives_the_same_gradebook(graded):
    distributed = pytest.importorskip("dask.distributed")
    book, expected, _, folder = graded
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        on_dask = grade(folder / "pendulum.dyn", folder / "submissions",
                        pattern="s00*.toml", scheduler=cluster.scheduler_address)
    assert len(on_dask.rows) == 10          # right, wrong, malformed and hostile ones
    assert on_dask.rows == book.rows[:10]


def test_an_unreachable_scheduler_is_an_error(tmp_path, monkeypatch):
    pytest.importorskip("dask.distributed")
    from dynsym.check import grading
    monkeypatch.setattr(grading, "CONNECT_SECONDS", 1)
    from dynsym.errors import DynsymError
    problem = tmp_path / "p.dyn"
    problem.write_text("frame N\nfind angvel(N, N) in N\n")
    with pytest.raises(DynsymError, match="cannot reach the Dask scheduler"):
        grade(problem, tmp_path, scheduler="tcp://127.0.0.1:9")
