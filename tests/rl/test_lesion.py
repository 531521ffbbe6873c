"""ncap-lesion: each parameter set to zero in turn, scored on the same episodes; an MLP run is refused."""

import csv

import pytest

from conftest import SWIMMER
from ncap_graph.plumbing import run_cli
from rl.lesion import lesion_main, lesion_rows
from rl.trainer import RunConfig, train

TINY = {"links": 4, "time_limit": 1.5}


@pytest.fixture(scope="module")
def circuit_run(tmp_path_factory):
    config = RunConfig(algo="cmaes", circuit=str(SWIMMER), env=TINY, steps=50, epoch_steps=50, test_episodes=1,
                       algo_config={"population": 4, "episodes": 1, "workers": 0})
    return train(config, tmp_path_factory.mktemp("runs") / "circuit", progress=False).path


def test_each_parameter_is_lesioned_alone_and_the_intact_score_is_restored(circuit_run):
    rows = lesion_rows(circuit_run, episodes=1)
    names = [r["parameter"] for r in rows]
    assert names[0] == "(intact)" and names[1:] == ["bneuron_prop", "bneuron_osc", "muscle_ipsi", "muscle_contra"]
    by_name = {r["parameter"]: r for r in rows}
    # without the oscillator the body never starts: the whole score is lost; the parameters come back after each
    assert by_name["bneuron_osc"]["score"] < 0.1 * rows[0]["score"] and by_name["bneuron_osc"]["drop"] > 10
    assert all(r["drop"] == pytest.approx(rows[0]["score"] - r["score"]) for r in rows)
    assert lesion_rows(circuit_run, episodes=1)[0]["score"] == rows[0]["score"]


def test_the_cli_writes_the_table_and_figure(circuit_run, tmp_path, capsys):
    assert run_cli(lesion_main, [str(circuit_run), "--episodes", "1", "--out", str(tmp_path)]) == 0
    assert capsys.readouterr().out.startswith("intact ")
    with (tmp_path / "lesions.csv").open() as f:
        assert len(list(csv.DictReader(f))) == 5
    assert (tmp_path / "lesions.png").read_bytes()[:4] == b"\x89PNG"


def test_bad_input_exits_2(tmp_path, capsys):
    assert run_cli(lesion_main, [str(tmp_path), "--out", str(tmp_path)]) == 2
    assert "not a run directory" in capsys.readouterr().err
