"""ncap-eval: a transfer matrix over bodies × media, one row per cell; what cannot transfer says why; bad input exits 2."""

import csv
import math
import shutil

import matplotlib.image
import pytest

from conftest import SWIMMER
from ncap_graph.plumbing import run_cli
from rl.run import CheckpointWarning, Run
from rl.trainer import RunConfig, train
from rl.transfer import COLUMNS, eval_main, heatmap_figure, transfer_rows

BODIES, VISCOSITIES, EPISODES = [4, 6], [0.0, 0.1], 2
TINY = {"links": 4, "time_limit": 0.3}
CMAES = {"population": 4, "episodes": 1, "workers": 0}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """A shared circuit (trained in a randomized viscosity), an MLP and an unshared circuit, all on 4 links."""
    root = tmp_path_factory.mktemp("runs")
    shared = RunConfig(algo="cmaes", circuit=str(SWIMMER), env={**TINY, "randomize": {"viscosity": [0.0, 0.2]}},
                       steps=40, epoch_steps=40, test_episodes=1, algo_config=CMAES)
    unshared = RunConfig(algo="cmaes", circuit=str(SWIMMER), env=TINY, compile={"weight_sharing": False},
                         steps=40, epoch_steps=40, test_episodes=1, algo_config=CMAES)
    mlp = RunConfig(algo="ppo", model="mlp", env=TINY, steps=20, epoch_steps=20, test_episodes=1,
                    algo_config={"segment": 20, "n_envs": 2, "workers": 0, "actor_epochs": 1, "critic_epochs": 1})
    return {name: str(train(config, root / name, progress=False).path)
            for name, config in (("circuit", shared), ("mlp", mlp), ("unshared", unshared))}


@pytest.fixture(scope="module")
def evaluated(runs, tmp_path_factory):
    """`ncap-eval` on the three runs, in-process; the rows as read back from transfer.csv."""
    out = tmp_path_factory.mktemp("eval")
    argv = [*runs.values(), "--links", ",".join(map(str, BODIES)), "--viscosity", ",".join(map(str, VISCOSITIES)),
            "--episodes", str(EPISODES), "--workers", "0", "--out", str(out)]
    assert run_cli(eval_main, argv) == 0
    with (out / "transfer.csv").open() as f:
        return out, list(csv.DictReader(f))


def _rows_of(rows, run):
    return [row for row in rows if row["run"] == run]


def test_the_csv_has_one_row_per_run_body_and_medium(runs, evaluated):
    rows = evaluated[1]
    assert tuple(rows[0]) == COLUMNS
    cells = [(row["run"], int(row["links"]), float(row["viscosity"])) for row in rows]
    assert cells == [(run, body, viscosity) for run in runs.values() for body in BODIES for viscosity in VISCOSITIES]
    assert {row["label"] for row in rows} == set(runs)
    assert all(row["episodes"] == str(EPISODES) for row in rows)


def test_a_shared_circuit_scores_at_every_body_and_feels_the_medium(runs, evaluated):
    rows = _rows_of(evaluated[1], runs["circuit"])
    assert all(row["transferable"] == "True" and row["reason"] == "" for row in rows)
    for row in rows:
        low, mean, high = float(row["score_min"]), float(row["score_mean"]), float(row["score_max"])
        assert all(map(math.isfinite, (low, mean, high))) and low <= mean <= high
    at_four = {float(row["viscosity"]): float(row["score_mean"]) for row in rows if row["links"] == "4"}
    assert at_four[0.0] != at_four[0.1]  # the viscosity the run had randomized is fixed per cell


@pytest.mark.parametrize(("name", "why"), [("mlp", "cannot read a 6-link body"), ("unshared", "unshared circuit")])
def test_an_mlp_and_an_unshared_circuit_transfer_only_at_their_training_body(runs, evaluated, name, why):
    for row in _rows_of(evaluated[1], runs[name]):
        at_home = row["links"] == "4"
        assert row["transferable"] == str(at_home)
        assert (row["reason"] == "") == at_home and (at_home or why in row["reason"])
        assert (row["score_mean"] != "") == at_home


def test_the_heatmap_has_one_panel_per_run_and_marks_what_does_not_transfer(runs, evaluated):
    image = matplotlib.image.imread(evaluated[0] / "transfer.png")
    height, width = image.shape[:2]
    assert 300 < width < 2000 and 200 < height < 1200 and image.std() > 0.05
    rows = transfer_rows([runs["circuit"], runs["unshared"]], [4, 6], [0.0], episodes=1, workers=0)
    figure = heatmap_figure(rows)
    panels = [ax for ax in figure.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == ["circuit", "unshared"]
    assert [sum(t.get_text() == "n/t" for t in ax.texts) for ax in panels] == [0, 1]


def test_parallel_equals_serial_and_the_seed_decides_the_scores(runs, evaluated):
    pair = [runs["circuit"], runs["unshared"]]  # a transferable and a not-transferable run, scored in two processes
    parallel = transfer_rows(pair, BODIES, VISCOSITIES, episodes=EPISODES, workers=2)
    serial = [row for row in evaluated[1] if row["run"] in pair]
    assert [row["score_mean"] for row in serial] == ["" if math.isnan(r["score_mean"]) else repr(r["score_mean"])
                                                     for r in parallel]
    again = transfer_rows(pair[:1], [6], [0.1], episodes=EPISODES, workers=0)
    assert again[0]["score_mean"] == next(r["score_mean"] for r in parallel if r["links"] == 6 and r["viscosity"] == 0.1)
    other = transfer_rows(pair[:1], [6], [0.1], episodes=EPISODES, seed=7, workers=0)
    assert other[0]["score_mean"] != again[0]["score_mean"]


def test_densities_are_a_medium_axis(runs):
    rows = transfer_rows([runs["circuit"]], [4], [0.0], episodes=1, workers=0, densities=[1000.0, 3000.0])
    assert [row["density"] for row in rows] == [1000.0, 3000.0]
    assert rows[0]["score_mean"] != rows[1]["score_mean"]


@pytest.mark.parametrize(("args", "message"), [
    (["--links", "4", "--viscosity", "0", "--checkpoint", "99"], "no checkpoint '99'"),
    (["--links", "", "--viscosity", "0"], "no links values given"),
    (["--links", "2,4", "--viscosity", "0"], "links must be an integer >= 3"),
    (["--links", "4,x", "--viscosity", "0"], "--links expects comma-separated int values"),
    (["--links", "4,4", "--viscosity", "0"], "links values repeat"),
    (["--links", "4", "--viscosity", "0,-0.1"], "viscosity must be a non-negative number"),
    (["--links", "4", "--viscosity", "0", "--episodes", "0"], "episodes must be a positive integer"),
])
def test_bad_input_exits_2_and_writes_nothing(runs, tmp_path, capsys, args, message):
    out = tmp_path / "out"
    assert run_cli(eval_main, [runs["circuit"], *args, "--out", str(out)]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_a_missing_run_exits_2_and_writes_nothing(runs, tmp_path, capsys):
    out = tmp_path / "out"
    assert run_cli(eval_main, [runs["circuit"], str(tmp_path / "missing"), "--links", "4", "--viscosity", "0",
                               "--out", str(out)]) == 2
    assert "not a run directory" in capsys.readouterr().err
    assert not out.exists()


def test_last_falls_back_to_the_newest_readable_checkpoint_once_for_all_cells(runs, tmp_path):
    run = Run(shutil.copytree(runs["circuit"], tmp_path / "run"))
    run.checkpoint(80).write_bytes(b"")
    with pytest.warns(CheckpointWarning, match="step_80.pt: cannot read the checkpoint") as warned:
        rows = transfer_rows([run.path], BODIES, [0.0], episodes=1, workers=0)
    assert len(warned) == 1  # said by the main process, not by every body's (or worker's) policy load
    assert rows == transfer_rows([run.path], BODIES, [0.0], episodes=1, workers=0, checkpoint="40")
