"""The problems of a folder: their names, statements and inputs, each derived once."""

from __future__ import annotations

import pytest

from dynsym.errors import DynsymError
from dynsym.serve.catalogue import Catalogue, UnknownProblem


def test_names_are_paths_without_dyn_and_hidden_files_are_left_out(problems):
    assert Catalogue(problems).names == ("ch9/broken", "slotted", "spin")


def test_a_problem_is_derived_once_and_shows_its_statement(problems):
    catalogue = Catalogue(problems)
    problem = catalogue.get("slotted")
    assert catalogue.get("slotted") is problem
    assert problem.title == "Example 1.6 -- Slotted guide"
    assert "seed lines" not in " ".join(problem.paragraphs)          # the instructor's
    assert [(f.name, f.query) for f in problem.finds][:2] == [
        ("v", r"\operatorname{vel}\left(P, N\right)"),
        ("a", r"\operatorname{acc}\left(P, N\right)")]


def test_an_unknown_or_broken_problem_is_an_error_with_its_place(problems, tmp_path):
    catalogue = Catalogue(problems)
    with pytest.raises(UnknownProblem, match="no problem named '../slotted'"):
        catalogue.get("../slotted")
    with pytest.raises(DynsymError, match=r"broken.dyn:2:"):
        catalogue.get("ch9/broken")
    with pytest.raises(NotADirectoryError):
        Catalogue(tmp_path / "missing")


def test_only_required_results_get_an_input(tmp_path):
    (tmp_path / "spin.dyn").write_text("frame N\nframe A = rotate(N, z, 3*t)\n"
                                       "find w = angvel(A, N) in N\nfind x = 2\n")
    (tmp_path / "spin.check.toml").write_text("[check]\nrequired = ['x']\n")
    assert [f.name for f in Catalogue(tmp_path).get("spin").finds] == ["x"]


def test_each_equation_of_motion_says_what_it_is_the_equation_of(tmp_path):
    """As ``dynsym derive`` labels the rows (``eom_1 (x)``, ``eom_3 (constraint 1)``): the
    page said only "equation of motion 1", and a student could not tell which to write."""
    (tmp_path / "wheel.dyn").write_text(
        "constants M > 0, R > 0\ncoordinates x, phi\nframe N\nframe D = rotate(N, z, phi)\n"
        "point O\npoint G = O + x*N.x + R*N.y\npoint C = G - R*N.y\n"
        "body wheel: frame D, center G, mass M, inertia disc(R)\nrolls wheel on N at C\n"
        "eom kane\n")
    finds = Catalogue(tmp_path).get("wheel").finds
    assert [(f.name, f.query) for f in finds] == [
        ("eom_1", r"\text{equation of motion 1 (x)}"),
        ("eom_2", r"\text{equation of motion 2 (constraint 1)}")]


def test_titles_are_read_without_deriving_and_an_unreadable_file_keeps_its_name(tmp_path):
    (tmp_path / "ok.dyn").write_text("# Spin. A disc.\nframe N\n")
    (tmp_path / "latin.dyn").write_bytes(b"# Caf\xe9\nframe N\n")
    catalogue = Catalogue(tmp_path)
    assert (catalogue.title("ok"), catalogue.title("latin")) == ("Spin", "latin")
    with pytest.raises(DynsymError, match="latin.dyn:1:"):
        catalogue.get("latin")
