"""ncap-play: scores a run's policy and writes a headless video; bad input exits 2."""

import imageio.v3 as iio
import pytest

from conftest import SWIMMER
from ncap_graph.cli import run_cli
from rl.play import play_main
from rl.trainer import RunConfig, train


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    config = RunConfig(algo="cmaes", circuit=str(SWIMMER), env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
                       test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
    return train(config, tmp_path_factory.mktemp("runs") / "tiny", progress=False)


def test_play_prints_scores_and_writes_a_video_with_one_frame_per_step(tiny_run, tmp_path, capsys):
    video = tmp_path / "swim.mp4"
    assert run_cli(play_main, [str(tiny_run.path), "--episodes", "2", "--video", str(video)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("episode 0: ") and out[1].startswith("episode 1: ") and out[2].startswith("mean: ")
    frames = iio.imread(video)
    assert frames.shape == (10, 240, 320, 3)  # 0.3 s at 0.03 s per step
    assert frames.std() > 5  # a rendered scene, not a blank frame


def test_untrained_and_named_checkpoints_play(tiny_run, capsys):
    assert run_cli(play_main, [str(tiny_run.path), "--checkpoint", "none"]) == 0
    assert run_cli(play_main, [str(tiny_run.path), "--checkpoint", "40", "--viscosity", "0.1"]) == 0
    assert capsys.readouterr().out.count("mean: ") == 2


def test_bad_input_exits_2(tiny_run, tmp_path, capsys):
    assert run_cli(play_main, [str(tiny_run.path), "--checkpoint", "99"]) == 2
    assert "no checkpoint '99'" in capsys.readouterr().err
    assert run_cli(play_main, [str(tmp_path / "missing")]) == 2
    assert "not a run directory" in capsys.readouterr().err


def test_a_shared_circuit_plays_on_a_longer_body_and_an_mlp_does_not_transfer(tiny_run, tmp_path, capsys):
    assert run_cli(play_main, [str(tiny_run.path), "--links", "8"]) == 0
    assert "mean: " in capsys.readouterr().out
    ppo = {"segment": 20, "n_envs": 2, "workers": 0, "actor_epochs": 1, "critic_epochs": 1}
    mlp = RunConfig(algo="ppo", model="mlp", env={"links": 4, "time_limit": 0.3}, steps=20, epoch_steps=20,
                    test_episodes=1, algo_config=ppo)
    run = train(mlp, tmp_path / "mlp", progress=False)
    assert run_cli(play_main, [str(run.path), "--links", "8"]) == 2
    assert "cannot read a 8-link body" in capsys.readouterr().err
