"""ncap-play: scores a run's policy and writes a headless video (optionally overlaid); bad input exits 2."""

import re
import shutil
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from conftest import SWIMMER
from ncap_graph.plumbing import run_cli
from rl import play
from rl.activity import Recording
from rl.play import play_main
from rl.run import Run
from rl.trainer import RunConfig, train


def train_tiny_run(path: Path, time_limit: float = 0.3, options: dict | None = None) -> Run:
    """A CMA-ES circuit run on a 4-link body with 10-step episodes (by default): seconds to train and to play."""
    config = RunConfig(algo="cmaes", circuit=str(SWIMMER), env={"links": 4, "time_limit": time_limit}, steps=40,
                       epoch_steps=40, test_episodes=1, compile=options or {},
                       algo_config={"population": 4, "episodes": 1, "workers": 0})
    return train(config, path, progress=False)


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    return train_tiny_run(tmp_path_factory.mktemp("runs") / "tiny")


def test_play_prints_scores_and_writes_a_video_with_one_frame_per_step(tiny_run, tmp_path, capsys):
    video = tmp_path / "swim.mp4"
    assert run_cli(play_main, [str(tiny_run.path), "--episodes", "2", "--video", str(video)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("episode 0: ") and out[1].startswith("episode 1: ") and out[2].startswith("mean: ")
    frames = iio.imread(video)
    assert frames.shape == (11, 240, 320, 3)  # 0.3 s at 0.03 s per step: the start and the state after each step
    assert frames.std() > 5  # a rendered scene, not a blank frame


def _played_frames(run: Run, monkeypatch, *options: str) -> np.ndarray:
    """The frames `ncap-play --video` hands to the video writer (before the codec rounds them)."""
    written: list[np.ndarray] = []
    monkeypatch.setattr(play, "_write_video", lambda _path, frames, **_: written.extend(frames))
    assert run_cli(play.play_main, [str(run.path), "--video", "unused.mp4", *options]) == 0
    return np.stack(written)


def test_overlaid_frames_differ_from_plain_ones_only_in_the_overlay_corner(tiny_run, monkeypatch):
    plain, overlaid = _played_frames(tiny_run, monkeypatch), _played_frames(tiny_run, monkeypatch, "--overlay")
    assert plain.shape == overlaid.shape == (11, 240, 320, 3)
    height, width = play.OVERLAY_BOX
    changed = (plain != overlaid).any(axis=-1)
    assert changed[:, :height, :width].any(axis=(1, 2)).all()  # every frame carries it
    assert not changed[:, height:].any() and not changed[:, :, width:].any()
    corners = overlaid[:, :height, :width].astype(np.int16)
    assert corners.mean() < plain[:, :height, :width].mean()  # a darkened box behind the text


def test_the_overlay_writes_its_text(tiny_run, monkeypatch):
    frame = _played_frames(tiny_run, monkeypatch)[0]
    first, later = play.draw_overlay(frame, "step 0   t 0.00 s"), play.draw_overlay(frame, "step 7   t 0.21 s")
    height, width = play.OVERLAY_BOX
    assert (first != later).any() and (first[height:] == later[height:]).all()
    assert (first[:height, :width] == 255).all(axis=-1).sum() > 20  # white text pixels


def test_untrained_and_named_checkpoints_play(tiny_run, capsys):
    assert run_cli(play_main, [str(tiny_run.path), "--checkpoint", "none"]) == 0
    assert run_cli(play_main, [str(tiny_run.path), "--checkpoint", "40", "--viscosity", "0.1"]) == 0
    assert capsys.readouterr().out.count("mean: ") == 2


def test_bad_input_exits_2(tiny_run, tmp_path, capsys):
    assert run_cli(play_main, [str(tiny_run.path), "--checkpoint", "99"]) == 2
    assert "no checkpoint '99'" in capsys.readouterr().err
    assert run_cli(play_main, [str(tmp_path / "missing")]) == 2
    assert "not a run directory" in capsys.readouterr().err
    assert run_cli(play_main, [str(tiny_run.path), "--overlay"]) == 2
    assert "give --video too" in capsys.readouterr().err


def test_a_shared_circuit_plays_on_a_longer_body_and_an_mlp_does_not_transfer(tiny_run, tmp_path, capsys):
    assert run_cli(play_main, [str(tiny_run.path), "--links", "8"]) == 0
    assert "mean: " in capsys.readouterr().out
    ppo = {"segment": 20, "n_envs": 2, "workers": 0, "actor_epochs": 1, "critic_epochs": 1}
    mlp = RunConfig(algo="ppo", model="mlp", env={"links": 4, "time_limit": 0.3}, steps=20, epoch_steps=20,
                    test_episodes=1, algo_config=ppo)
    run = train(mlp, tmp_path / "mlp", progress=False)
    assert run_cli(play_main, [str(run.path), "--links", "8"]) == 2
    assert "cannot read a 8-link body" in capsys.readouterr().err


def test_play_falls_back_from_a_damaged_last_checkpoint_saying_so_and_exits_2_when_none_can_be_read(tiny_run, tmp_path,
                                                                                                    capsys):
    run = Run(shutil.copytree(tiny_run.path, tmp_path / "run"))
    run.checkpoint(80).write_bytes(b"")
    assert run_cli(play_main, [str(run.path), "--checkpoint", "40"]) == 0
    at_40 = capsys.readouterr().out
    assert run_cli(play_main, [str(run.path)]) == 0
    fallback = capsys.readouterr()
    assert fallback.out == at_40
    assert fallback.err == (f"warning: {run.checkpoint(80)}: cannot read the checkpoint (EOFError); "
                            "using step 40, the newest readable one\n")
    assert run_cli(play_main, [str(run.path), "--checkpoint", "80"]) == 2
    assert "the newest readable one is step 40" in capsys.readouterr().err
    run.checkpoint(40).write_bytes(b"garbage")
    assert run_cli(play_main, [str(run.path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {run.checkpoints}: no checkpoint of the run can be read (step_40.pt: cannot read")
    assert "Traceback" not in err


def test_a_shorter_time_limit_plays_the_start_of_a_longer_one(tmp_path):
    """`--time-limit`: the circuit reads its clock with the played episode's length, not the training one's (a
    4-step oscillator period trained on 5-step episodes: decoded with 5 steps, steps 3 and on would differ)."""
    run = train_tiny_run(tmp_path / "clocked", time_limit=0.15, options={"constants": {"oscillator_period": 4}})
    played = []
    for limit in ("0.3", "0.6"):
        assert run_cli(play_main, [str(run.path), "--time-limit", limit, "--record", str(tmp_path / f"{limit}.npz")]) == 0
        played.append(Recording.load(tmp_path / f"{limit}.npz"))
    short, long = played
    assert (short.steps, long.steps) == (10, 20)
    for key in ("actions", "rewards", "activity"):
        np.testing.assert_array_equal(getattr(short, key), getattr(long, key)[:10])


def test_the_last_overlaid_frame_shows_the_episodes_score(tiny_run, monkeypatch, capsys):
    texts = []
    monkeypatch.setattr(play, "draw_overlay", lambda frame, text: texts.append(text) or frame)
    _played_frames(tiny_run, monkeypatch, "--overlay")
    printed = re.search(r"episode 0: ([-\d.]+)", capsys.readouterr().out)
    assert texts[0].startswith("step 0 ") and texts[-1].startswith("step 10 ")
    assert texts[-1].endswith(f"score {float(printed.group(1)):.1f}")
