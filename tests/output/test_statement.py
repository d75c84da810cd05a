"""Student-facing documents leave out the instructor's comments; the title is a sentence."""

from pathlib import Path

import pytest

import dynsym
from dynsym.output.document import document
from dynsym.output.latex import escape_text
from dynsym.output.statement import statement, student_source

ROOT = Path(__file__).resolve().parents[2]

SOURCE = """# Example 9.1 -- A bead on a wire that turns about the vertical
# (seed lines 100-200), at the constant rate w. Asked: its velocity.
#
## The notes misprint (b); the verified answer is v = w*r*A.y.
constants w, r
frame N
frame A = rotate(N, z, w*t)   ## w in rad/s, as the notes do not say
point O
point P = O + r*A.x
find vel(P, N) in A
"""


@pytest.mark.parametrize("fmt", ["latex", "markdown"])
def test_documents_leave_out_the_instructor_comments(fmt):
    model = dynsym.parse(SOURCE)
    text = document(model, dynsym.derive(model, explain=True), SOURCE, fmt)
    for internal in ("seed lines", "misprint", "verified", "rad/s"):
        assert internal not in text
    written = "frame A = rotate(N, z, w*t)"                   # the model, as written
    shown = ([escape_text(written).replace(" ", space) for space in ("~", "\\ ")]
             if fmt == "latex" else [written + "\n"])     # spaces kept, or breakable
    assert any(line in text for line in shown)
    title = "Example 9.1 -- A bead on a wire that turns about the vertical, at the " \
            "constant rate w"
    assert (f"\\title{{{title}}}" if fmt == "latex" else f"# {title}\n") in text
    assert "Asked: its velocity." in text


def test_the_title_is_the_first_sentence():
    assert statement("# A rod\n# turning. About z.\n#\n# More.\nframe N\n") == (
        "A rod turning", ["About z.", "More."])
    assert statement("frame N\n") == ("Worked solution", [])


@pytest.mark.parametrize("path", sorted((ROOT / "problems").rglob("*.dyn")),
                         ids=lambda p: p.stem)
def test_problem_files_state_no_internal_remarks(path):
    source = path.read_text()
    shown = student_source(source)
    assert "seed lines" not in shown and "misprint" not in shown
    assert not any(line.lstrip().startswith("##") for line in shown.splitlines())
    dynsym.parse(shown, str(path))                  # the listing is still the model
    title, paragraphs = statement(source)
    lead = shown.split("\n#\n")[0].replace("#", " ").split()
    assert " ".join(lead).startswith(title) and len(title) < 160
