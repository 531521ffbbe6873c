"""Watch a trained policy: score episodes of a run's policy and write a video, rendered headless.

`ncap-play RUN_DIR [--checkpoint last|first|STEP|none] [--episodes N] [--video out.mp4] ...`:
`none` plays the untrained policy ("can it swim at birth?").
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from ncap_graph.cli import run_cli

from .checkpoints import load_policy
from .envs import EnvSpec, flatten_observation, make_env

FRAME_SIZE = (240, 320)  # height, width


def play(act: Callable[[np.ndarray], np.ndarray], spec: EnvSpec, episodes: int, seed: int,
         video: str | Path | None = None) -> list[float]:
    """Scores of `episodes` episodes; with `video`, the first episode is rendered to that file."""
    env = make_env(spec, seed)
    frames: list[np.ndarray] = []
    scores = []
    try:
        for episode in range(episodes):
            time_step, step, score = env.reset(), 0, 0.0
            while not time_step.last():
                if video and episode == 0:
                    frames.append(env.physics.render(*FRAME_SIZE, camera_id=0))
                observation = flatten_observation(time_step, step, spec.max_steps)
                time_step = env.step(act(observation[None])[0])
                score, step = score + time_step.reward, step + 1
            scores.append(score)
        if video:
            _write_video(Path(video), frames, fps=round(1 / env.control_timestep()))
    finally:
        env.physics.free()
    return scores


def _write_video(path: Path, frames: list[np.ndarray], fps: int) -> None:
    import imageio.v2 as imageio

    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{path.suffix}")
    try:
        if path.suffix == ".gif":
            imageio.mimwrite(tmp, frames, duration=1000 / fps)
        else:
            imageio.mimwrite(tmp, frames, fps=fps, macro_block_size=None)
        tmp.replace(path)
    finally:
        tmp.unlink(missing_ok=True)


def play_main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="ncap-play", description="Score a run's policy on episodes and write a video.")
    parser.add_argument("run", help="run directory (made by ncap-train)")
    parser.add_argument("--checkpoint", default="last", help="last, first, a step, or none (untrained)")
    parser.add_argument("--episodes", type=int, default=1)
    parser.add_argument("--video", help="write the first episode as .mp4 or .gif")
    parser.add_argument("--seed", type=int, default=12345, help="seed of the episodes' initial states")
    parser.add_argument("--links", type=int, help="another body length (a shared circuit is recompiled for it)")
    parser.add_argument("--viscosity", type=float)
    parser.add_argument("--density", type=float)
    parser.add_argument("--time-limit", type=float)
    args = parser.parse_args(argv)
    if args.episodes < 1:
        raise ValueError("--episodes must be at least 1")
    overrides = {k: getattr(args, k) for k in ("links", "viscosity", "density", "time_limit") if getattr(args, k) is not None}
    policy = load_policy(args.run, args.checkpoint, overrides)
    scores = play(policy.act, policy.spec, args.episodes, args.seed, args.video)
    for k, score in enumerate(scores):
        print(f"episode {k}: {score:.1f}")
    print(f"mean: {np.mean(scores):.1f}")
    if args.video:
        print(f"wrote {args.video}", file=sys.stderr)
    return 0


def ncap_play() -> None:
    sys.exit(run_cli(play_main))
