"""The generated C unit: a long right-hand side split in parts computes the same values."""

import numpy as np
import pytest

from dynsym.numeric import codegen
from dynsym.numeric.compiled import have_compiler
from dynsym.numeric.rhs import make_rhs

pytestmark = pytest.mark.skipif(not have_compiler(), reason="no C compiler on the path")


@pytest.mark.parametrize("name", ["double", "top", "circle"])
def test_a_right_hand_side_in_parts_gives_the_same_bits(models, name, monkeypatch):
    whole = make_rhs(models[name])
    assert "DYNSYM_PART" not in codegen.rhs_source(whole.system)
    monkeypatch.setattr(codegen, "PART_STATEMENTS", 3)
    parts = make_rhs(models[name])
    source = codegen.rhs_source(parts.system)
    assert source.count("DYNSYM_PART dynsym_rhs_") > 1
    assert "const double x0 " not in source and "x[0] = " in source
    rng = np.random.default_rng(3)
    for _ in range(5):
        y = rng.uniform(-2, 2, len(whole.state_names))
        p = rng.uniform(0.5, 2, len(whole.parameter_names))
        assert np.array_equal(parts(0.3, y, p), whole(0.3, y, p))


def test_names_are_renamed_as_whole_identifiers():
    cse = ([("x1", "a"), ("x12", "b")], ["c"], lambda value: "x1 + x12*x1_ + sin(x12)")
    assert codegen._printed(cse, ["dy[0]"], scratch="x") == [
        "x[0] = x[0] + x[1]*x1_ + sin(x[1]);",
        "x[1] = x[0] + x[1]*x1_ + sin(x[1]);",
        "dy[0] = x[0] + x[1]*x1_ + sin(x[1]);"]
