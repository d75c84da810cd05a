"""Homework-checking benchmark: the cost of one answer, and of grading a class.

Run as ``python benchmarks/check_grading.py [--quick] [--json out.json]``.

What is measured
----------------
``answer``
    One answer to the turntable pendulum of ``tests/check/models.py`` (a scalar, a vector,
    an equation of motion; right and wrong), checked by ``dynsym.check.checker.judge`` in
    this process, and by ``judge_limited`` in a forked child under the time and memory
    limits (the way every answer is checked): the difference is the price of isolation.
``student``
    One student's three distinct answers, checked with a child process per answer
    (``check``: how ``dynsym grade`` checks them again when a student's child died), with
    one child for the file (``check_in_child``: on a Dask worker) and in this process,
    each under its time limit (``check_timed``: how a student's limited child checks
    them), interleaved under the same load.
``class``
    ``dynsym.check.grading.grade`` on a generated class of N submissions of three answers
    each, with 1 and 2 worker processes: ``alike`` -- the students' answers are drawn from
    a few texts (the memo checks each text once per worker), ``distinct`` -- every answer's
    text differs (``a + l*sin(theta)*k/k`` for the student's k), so every one is checked.
    The reference is derived once per run, before the clock starts. Each submission is
    read, parsed and checked in one forked child (``check_timed``, each answer under its
    own time limit, no further child); "less derive" takes off the time of deriving the
    reference and starting the workers (``grade`` derives it again on every call).
"""

from __future__ import annotations

import argparse
import json
import pathlib
import platform
import statistics
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from dynsym.check.answers import Answer  # noqa: E402
from dynsym.check.answers import parse_answers  # noqa: E402
from dynsym.check.checker import (  # noqa: E402
    check, check_in_child, check_timed, judge, judge_limited)
from dynsym.check.grading import grade  # noqa: E402
from dynsym.check.settings import DEFAULT_RTOL, Settings  # noqa: E402
from tests.check.models import PENDULUM, pendulum  # noqa: E402

ANSWERS = [
    ("x", "a + l*sin(theta)"), ("x", "a - l*sin(theta)"),
    ("omega", "theta'*B.x + w*N.z"), ("omega", "[theta', w*cos(theta), w*sin(theta)]"),
    ("eom_1", "theta'' + g/l*sin(theta) = w^2*(a + l*sin(theta))*cos(theta)/l"),
    ("eom_1", "theta'' + g/l*theta = 0"),
]


def _best(func, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        func()
        times.append(time.perf_counter() - start)
    return min(times)


def answer_rows(repeat: int) -> list[dict]:
    ref = pendulum()
    rows = []
    for name, text in ANSWERS:
        answer = Answer(name, text)
        inline = _best(lambda: judge(ref, answer, Settings(), DEFAULT_RTOL), repeat)
        child = _best(lambda: judge_limited(ref, answer, Settings(), DEFAULT_RTOL), repeat)
        correct = judge(ref, answer, Settings(), DEFAULT_RTOL).correct
        rows.append({"answer": f"{name} = {text}"[:48], "correct": correct,
                     "in_process_s": inline, "in_child_s": child})
    return rows


def _submission(k: int, distinct: bool) -> str:
    """Student ``k``'s answers file: three distinct texts (right answers written with the
    factor k/k), or one of a few texts everyone writes."""
    x = f"a + l*sin(theta)*{k}/{k}" if distinct else ("a + l*sin(theta)", "a")[k % 2]
    omega = f"[theta', w*sin(theta)*{k}/{k}, w*cos(theta)]" if distinct else \
        "theta'*B.x + w*N.z"
    eom = f"{k}*theta'' + {k}*g/l*sin(theta) = {k}*w^2*(a + l*sin(theta))*cos(theta)/l" \
        if distinct else "theta'' + g/l*theta = 0"
    return f"[answers]\nx = '''{x}'''\nomega = '''{omega}'''\neom_1 = '''{eom}'''\n"


def _write_class(folder: pathlib.Path, count: int, distinct: bool) -> None:
    for i in range(count):
        (folder / f"s{i:04d}.toml").write_text(_submission(i + 2, distinct))


def student_rows(count: int) -> list[dict]:
    """One student's three distinct answers checked with a child per answer (``check``),
    with one child for the file (``check_in_child``) and in this process
    (``check_timed``), interleaved so that all see the same load: the median and best
    time per student."""
    ref = pendulum()
    ways = {"child per answer": lambda sheet: check(ref, sheet, strict=False),
            "child per file": lambda sheet: check_in_child(ref, sheet),
            "in this process": lambda sheet: check_timed(ref, sheet)}
    times = {way: [] for way in ways}
    for k in range(2, count + 2):
        sheet = parse_answers(_submission(k, distinct=True))
        for way, run in ways.items():
            start = time.perf_counter()
            assert all(v.correct for v in run(sheet).results if v.method != "missing")
            times[way].append(time.perf_counter() - start)
    return [{"way": way, "students": count, "median_ms": 1000 * statistics.median(ts),
             "best_ms": 1000 * min(ts)} for way, ts in times.items()]


def class_rows(sizes, jobs_list) -> list[dict]:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        base = pathlib.Path(tmp)
        problem = base / "pendulum.dyn"
        problem.write_text(PENDULUM)
        start = time.perf_counter()
        grade(problem, base, jobs=1, pattern="none")          # derive once, warm caches
        derive_s = time.perf_counter() - start
        for size in sizes:
            for distinct in (False, True):
                folder = base / f"{size}-{distinct}"
                folder.mkdir()
                _write_class(folder, size, distinct)
                for jobs in jobs_list:
                    start = time.perf_counter()
                    book = grade(problem, folder, jobs=jobs)
                    total = time.perf_counter() - start
                    rows.append({"submissions": size, "answers": "distinct" if distinct
                                 else "alike", "jobs": jobs, "seconds": total,
                                 "derive_and_grade_overhead_s": derive_s,
                                 "per_submission_ms": 1000 * total / size,
                                 "per_submission_less_derive_ms":
                                     1000 * (total - derive_s) / size,
                                 "mean_score": book.to_dict()["summary"]["mean"]})
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--json", help="write the results here")
    args = parser.parse_args(argv)
    answers = answer_rows(repeat=2 if args.quick else 5)
    sizes = (40,) if args.quick else (50, 200)
    students = student_rows(10 if args.quick else 40)
    klass = class_rows(sizes, (1, 2))
    print(f"{'answer':<50} {'ok':<3} {'in process':>11} {'in child':>9}")
    for row in answers:
        print(f"{row['answer']:<50} {'y' if row['correct'] else 'n':<3} "
              f"{row['in_process_s']:>10.3f}s {row['in_child_s']:>8.3f}s")
    print(f"\n{'one student, 3 answers':<24} {'median':>9} {'best':>9}")
    for row in students:
        print(f"{row['way']:<24} {row['median_ms']:>7.1f}ms {row['best_ms']:>7.1f}ms")
    print(f"\n{'submissions':>11} {'answers':<9} {'jobs':>4} {'seconds':>8} {'ms/sub':>8} "
          f"{'less derive':>11}")
    for row in klass:
        print(f"{row['submissions']:>11} {row['answers']:<9} {row['jobs']:>4} "
              f"{row['seconds']:>8.2f} {row['per_submission_ms']:>8.1f} "
              f"{row['per_submission_less_derive_ms']:>11.1f}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(
            {"machine": platform.platform(), "python": platform.python_version(),
             "answer": answers, "student": students, "class": klass}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
