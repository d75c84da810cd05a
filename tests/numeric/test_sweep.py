"""``dynsym sweep``: the table of a study (grid and random rows) agrees with the closed
form, a failed run spoils only its row, forked processes and a Dask LocalCluster give the
same table as one process, and the command writes Parquet and CSV."""

import csv
import math

import numpy as np
import pytest

from dynsym.cli import main
from dynsym.errors import DynsymError
from dynsym.numeric.compiled import compiler
from dynsym.numeric.sweep import Range, Spec, run_study

from ..models import oscillator

pytestmark = pytest.mark.skipif(compiler() is None,
                                reason="no C compiler: dynsym sweep is NOT tested")

#: x'' = -(k x + c x')/m from x = 1 at rest.
OSCILLATOR = oscillator("m = 1, k = 1, c = 0", "initial x = 1, x' = 0\n").encode()


def _exact(m, k, c, t):
    """x(t) of the underdamped oscillator."""
    w0, zeta = math.sqrt(k / m), c / (2 * math.sqrt(k * m))
    wd = w0 * math.sqrt(1 - zeta ** 2)
    return math.exp(-zeta * w0 * t) * (math.cos(wd * t) + zeta * w0 / wd * math.sin(wd * t))


SPEC = Spec((Range.parse("k=1:9:5"), Range.parse("c=0:0.5:3"), Range.parse("m=2")),
            t_end=3.0, records=("x", "x'"), record_when=("x",),
            settings=Spec().settings.__class__(rtol=1e-10, atol=1e-12))


def test_each_row_records_what_the_closed_form_gives():
    table = run_study(OSCILLATOR, "osc.dyn", SPEC)
    assert len(table["k"]) == 15 and set(table["m"]) == {2.0}
    assert table["status"] == ["ok"] * 15
    for k, c, final, first in zip(table["k"], table["c"], table["x final"], table["x first"]):
        assert final == pytest.approx(_exact(2, k, c, 3.0), abs=1e-8)
        if c == 0:       # the first zero crossing of cos(w t): t = pi/(2 w)
            assert first == pytest.approx(math.pi / 2 / math.sqrt(k / 2), abs=1e-8)
    assert max(table["x max"]) == pytest.approx(1.0) and min(table["x min"]) < -0.5


def test_random_rows_are_reproducible_and_in_their_ranges():
    spec = Spec((Range.parse("k=1:9:5"),), random=7, seed=3, t_end=0.5, records=("x",))
    first, again = (run_study(OSCILLATOR, "osc.dyn", spec) for _ in range(2))
    assert first == again and len(first["k"]) == 7
    assert all(1 <= k <= 9 for k in first["k"])


def test_a_failed_run_spoils_only_its_own_row():
    spec = Spec((Range.parse("m=0:1:2"),), t_end=1.0, records=("x",))
    table = run_study(OSCILLATOR, "osc.dyn", spec)       # m = 0: no finite motion
    assert table["status"][0] != "ok" and math.isnan(table["x final"][0])
    assert table["status"][1] == "ok"
    assert table["x final"][1] == pytest.approx(math.cos(1.0), abs=1e-6)


def test_forked_processes_give_the_same_table():
    assert run_study(OSCILLATOR, "osc.dyn", SPEC, jobs=2) == run_study(OSCILLATOR, "osc.dyn",
                                                                       SPEC)


def test_a_dask_local_cluster_gives_the_same_table():
    distributed = pytest.importorskip("dask.distributed", reason="pip install "
                                      "'.[dask]': the sweep on a Dask cluster is NOT tested")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        on_dask = run_study(OSCILLATOR, "osc.dyn", SPEC, scheduler=cluster.scheduler_address)
    assert on_dask == run_study(OSCILLATOR, "osc.dyn", SPEC)


def test_bad_studies_are_refused_before_running():
    with pytest.raises(DynsymError, match="not a constant"):
        run_study(OSCILLATOR, "osc.dyn", Spec((Range.parse("kk=1:2:2"),)))
    with pytest.raises(ValueError, match="NAME=START:STOP:COUNT"):
        Range.parse("k=1:2")
    # a range through values against the declared sign (k > 0) ran every row
    signed = oscillator("m = 1, k > 0, c = 0", "initial x = 1, x' = 0\n").encode()
    with pytest.raises(DynsymError, match="--set k: k is declared > 0 but the range "
                                          "reaches -1"):
        run_study(signed, "osc.dyn", Spec((Range.parse("k=-1:1:3"),)))


def test_the_command_writes_parquet_and_csv(tmp_path, capsys):
    model = tmp_path / "osc.dyn"
    model.write_bytes(OSCILLATOR)
    common = ["sweep", str(model), "--set", "k=1:4:4", "--set", "c=0.1", "--t-end", "2",
              "--record", "x", "--record-when", "x", "--jobs", "1"]
    assert main(common + ["-o", str(tmp_path / "out.csv")]) == 0
    assert "4 simulations, 0 failed" in capsys.readouterr().out
    rows = list(csv.DictReader(open(tmp_path / "out.csv")))
    assert [float(r["k"]) for r in rows] == [1, 2, 3, 4]
    assert float(rows[0]["x final"]) == pytest.approx(_exact(1, 1, 0.1, 2.0), abs=1e-6)
    pq = pytest.importorskip("pyarrow.parquet", reason="no pyarrow: Parquet NOT tested")
    assert main(common + ["-o", str(tmp_path / "out.parquet")]) == 0
    table = pq.read_table(tmp_path / "out.parquet").to_pydict()
    assert np.allclose(table["x final"], [float(r["x final"]) for r in rows])
    with pytest.raises(SystemExit) as stopped:       # argparse's usage error
        main(["sweep", str(model), "--set", "k=1:2", "-o", "x.csv"])
    assert stopped.value.code == 2 and "NAME=START:STOP:COUNT" in capsys.readouterr().err


def test_an_initial_state_in_a_ranged_constant_is_solved_per_row():
    text = OSCILLATOR.replace(b"constants m = 1, k = 1, c = 0", b"constants m = 1, k = 1, "
                              b"c = 0, x0 = 1").replace(b"initial x = 1", b"initial x = x0")
    table = run_study(text, "osc.dyn", Spec((Range.parse("x0=1:3:3"),), t_end=1.0,
                                            records=("x",)))
    assert table["x final"] == pytest.approx([x0 * math.cos(1.0) for x0 in (1, 2, 3)],
                                             abs=1e-6)


def test_a_robot_is_swept_from_its_urdf():
    from ..robots import example_urdf

    data = example_urdf("double_pendulum")
    spec = Spec((Range.parse("d_joint1=0:0.2:2"),), inits=("joint1=0.5", "joint2=0",
                                                          "joint1'=0", "joint2'=0"),
                t_end=1.0, records=("joint1",))
    table = run_study(data, "double_pendulum.urdf", spec)
    assert table["status"] == ["ok", "ok"]
    assert table["joint1 final"][0] != table["joint1 final"][1]     # the damping counts


def test_counts_times_and_jobs_out_of_range_are_refused():
    with pytest.raises(DynsymError) as caught:
        Spec(random=-5, t_end=-1, samples=1)
    assert len(caught.value.diagnostics) == 3
    with pytest.raises(DynsymError, match="--jobs -1"):
        run_study(OSCILLATOR, "osc.dyn", Spec(t_end=0.1), jobs=-1)
