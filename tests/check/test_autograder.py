"""The Gradescope autograder bundle, run out of Gradescope on a submission folder."""

from __future__ import annotations

import json
import os
import subprocess
import sys

from dynsym.check.autograder import write_bundle

SLOTTED = "problems/ch1/ex1_06_slotted_guide.dyn"


def test_the_bundle_grades_a_submission_with_its_own_copy_of_dynsym(tmp_path):
    bundle = write_bundle(SLOTTED, tmp_path / "bundle")
    assert os.access(bundle / "setup.sh", os.X_OK) and os.access(bundle / "run_autograder",
                                                                  os.X_OK)
    assert "pip install --quiet /autograder/source/dynsym-src" in (bundle / "setup.sh").read_text()
    assert (bundle / "dynsym-src" / "dynsym" / "check" / "latex.lark").is_file()
    assert not list((bundle / "dynsym-src").rglob("__pycache__"))
    root = tmp_path / "autograder"
    (root / "submission").mkdir(parents=True)
    (root / "submission" / "answers.toml").write_text(
        "[answers]\nv = '[-3, 3*sqrt(3), 0]'\na = '36*N.y'\n")
    env = {**os.environ, "AUTOGRADER_ROOT": str(root), "DYNSYM": f"{sys.executable} -m dynsym",
           "PYTHONPATH": str(bundle / "dynsym-src")}
    run = subprocess.run(["bash", str(bundle / "run_autograder")], env=env, cwd=tmp_path,
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    results = json.loads((root / "results" / "results.json").read_text())
    assert results["score"] == 1.0
    assert [(t["name"], t["status"]) for t in results["tests"]] == [
        ("v", "passed"), ("a", "failed"), ("sdot", "failed"), ("a_n", "failed")]


def test_the_instructors_settings_go_with_the_problem(tmp_path):
    problem = tmp_path / "spin.dyn"
    problem.write_text("frame N\nframe A = rotate(N, z, 3*t)\nfind w = angvel(A, N) in N\n")
    (tmp_path / "spin.check.toml").write_text("[check]\nrtol = 1e-6\n")
    bundle = write_bundle(problem, tmp_path / "bundle")
    assert (bundle / "problem.check.toml").read_text() == "[check]\nrtol = 1e-6\n"
    assert '--settings "$source/problem.check.toml"' in (bundle / "run_autograder").read_text()


def test_the_bundles_copy_of_dynsym_builds_as_setup_sh_installs_it(tmp_path):
    import zipfile
    bundle = write_bundle(SLOTTED, tmp_path / "bundle")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                    "--no-build-isolation", "-w", str(tmp_path / "wheel"),
                    str(bundle / "dynsym-src")], check=True, cwd=tmp_path,
                   capture_output=True)
    wheel, = (tmp_path / "wheel").glob("dynsym-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    assert {"dynsym/cli/__init__.py", "dynsym/check/latex.lark", "dynsym/dsl/grammar.lark",
            "dynsym/serve/templates/problem.html"} <= names
