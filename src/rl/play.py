"""Watch a trained policy: score episodes of a run's policy and write a video, rendered headless.

`ncap-play RUN_DIR [--checkpoint last|first|STEP|none] [--episodes N] [--video out.mp4 [--overlay]]
[--record activity.npz] ...`: `none` plays the untrained policy ("can it swim at birth?"); `--overlay`
writes step, time, reward and score into each frame's corner; `--record` saves the first episode's
neural activity (see `rl.activity`).
"""

from __future__ import annotations

import argparse
import functools
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from ncap_graph.plumbing import Location, atomic_write_bytes, run_cli

from .activity import ActivityRecorder
from .checkpoints import load_policy
from .envs import EnvSpec, flatten_observation, make_env
from .run import Run

FRAME_SIZE = (240, 320)  # height, width
OVERLAY_BOX = (40, 184)  # height, width of the top-left corner the overlay draws in; nothing outside changes

__all__ = ["FRAME_SIZE", "OVERLAY_BOX", "draw_overlay", "play"]


def play(act: Callable[[np.ndarray], np.ndarray], spec: EnvSpec, episodes: int, seed: int,
         video: str | Path | None = None, overlay: bool = False, recorder: ActivityRecorder | None = None) -> list[float]:
    """Scores of `episodes` episodes.

    With `video`, the first episode is rendered to that file, a frame per state from the start to the end (with `overlay`,
    step, time, last reward and score so far in each frame's corner: the last frame's score is the episode's); `recorder`
    sees every step of the first episode.

    Episodes are played one after another in one dm_control environment seeded `seed` (rendering uses dm_control).

    Args:
        act: Actions (n, action_size) for observations (n, obs_size); called with one observation at a time.
        spec: The environment.
        episodes: Episodes to play.
        seed: The environment's seed: the episodes' initial states.
        video: An .mp4 or .gif file for the first episode (`FRAME_SIZE` frames, rendered headless); None: no video.
        overlay: Draw step, time, reward and score into each frame (`draw_overlay`).
        recorder: Sees the first episode's every step (`rl.activity.ActivityRecorder`).

    Returns:
        Each episode's score.

    Examples:
        The untrained swimmer circuit, two 1.5 s episodes:

        >>> import torch
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.play import play
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4, time_limit=1.5)
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> def act(observations):
        ...     with torch.no_grad():
        ...         return actor(torch.as_tensor(observations, dtype=torch.float32)).numpy()
        >>> [round(score, 1) for score in play(act, spec, episodes=2, seed=12345)]
        [17.7, 23.3]
    """
    env = make_env(spec, seed)
    dt = env.control_timestep()
    frames: list[np.ndarray] = []
    scores = []
    try:
        for episode in range(episodes):
            time_step, step, score, reward = env.reset(), 0, 0.0, 0.0
            while True:
                if video and episode == 0:
                    frame = env.physics.render(*FRAME_SIZE, camera_id=0)
                    text = f"step {step}   t {step * dt:.2f} s\nreward {reward:.2f}   score {score:.1f}"
                    frames.append(draw_overlay(frame, text) if overlay else frame)
                if time_step.last():
                    break
                observation = flatten_observation(time_step, step, spec.max_steps)
                action = act(observation[None])[0]
                time_step = env.step(action)
                reward = time_step.reward
                if recorder is not None and episode == 0:
                    recorder.step(observation, action, reward)
                score, step = score + reward, step + 1
            scores.append(score)
        if video:
            _write_video(Path(video), frames, fps=round(1 / dt))
    finally:
        env.physics.free()
    return scores


def draw_overlay(frame: np.ndarray, text: str) -> np.ndarray:
    r"""A copy of `frame` with `text` in white on its darkened top-left corner (`OVERLAY_BOX`).

    Drawn with PIL on that corner alone so the rest of the frame stays untouched.

    Args:
        frame: An RGB frame (height, width, 3) of uint8, at least `OVERLAY_BOX` in size.
        text: The text; lines split at newlines.

    Returns:
        The new frame; `frame` is unchanged.

    Examples:
        >>> import numpy as np
        >>> from rl.play import draw_overlay
        >>> frame = np.full((240, 320, 3), 200, dtype=np.uint8)
        >>> drawn = draw_overlay(frame, "step 0   t 0.00 s\nreward 0.00   score 0.0")
        >>> corner = drawn[:40, :184]
        >>> int(corner.min()), int(corner.max()), bool((drawn[40:] == frame[40:]).all())  # darkened, white text
        (70, 255, True)
    """
    from PIL import Image, ImageDraw

    height, width = OVERLAY_BOX
    corner = Image.fromarray((frame[:height, :width] * 0.35).astype(np.uint8))
    ImageDraw.Draw(corner).multiline_text((6, 4), text, fill=(255, 255, 255), font=_overlay_font(), spacing=4)
    out = frame.copy()
    out[:height, :width] = np.asarray(corner)
    return out


@functools.cache
def _overlay_font():
    from PIL import ImageFont

    return ImageFont.load_default(size=13)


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
    """`ncap-play`: score a run's policy on episodes, and write a video or a recording; exit status."""
    parser = argparse.ArgumentParser(prog="ncap-play", description="Score a run's policy on episodes and write a video.")
    parser.add_argument("run", help="run directory (made by ncap-train)")
    parser.add_argument("--checkpoint", default="last", help="last (default), first, a step, or none (untrained)")
    parser.add_argument("--episodes", type=int, default=1, help="episodes to score (default 1)")
    parser.add_argument("--video", help="write the first episode as .mp4 or .gif")
    parser.add_argument("--overlay", action="store_true", help="write step, time, reward and score into the video's frames")
    parser.add_argument("--record", help="save the first episode's neural activity to this .npz (circuit runs)")
    parser.add_argument("--seed", type=int, default=12345, help="seed of the episodes' initial states (default 12345)")
    parser.add_argument("--links", type=int, help="another body length (a shared circuit is recompiled for it)")
    parser.add_argument("--viscosity", type=float, help="another fluid viscosity")
    parser.add_argument("--density", type=float, help="another fluid density")
    parser.add_argument("--time-limit", type=float, help="another episode length, in seconds")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        raise ValueError("--episodes must be at least 1")
    if args.overlay and not args.video:
        raise ValueError("--overlay draws on video frames: give --video too")
    if args.record and not args.record.endswith(".npz"):
        raise ValueError(f"cannot write '{args.record}': --record writes .npz")
    overrides = {k: getattr(args, k) for k in ("links", "viscosity", "density", "time_limit") if getattr(args, k) is not None}
    policy = load_policy(args.run, args.checkpoint, overrides)
    recorder = None
    if args.record:
        recorder = ActivityRecorder(policy.module, policy.spec, Location(str(Run(args.run).config_path), None, "model"))
    scores = play(policy.act, policy.spec, args.episodes, args.seed, args.video, args.overlay, recorder)
    for k, score in enumerate(scores):
        print(f"episode {k}: {score:.1f}")
    print(f"mean: {np.mean(scores):.1f}")
    if recorder is not None:
        recording = recorder.recording(str(args.run), "none" if policy.step is None else str(policy.step), args.seed)
        atomic_write_bytes(Path(args.record), recording.to_npz())
    for path in (args.video, args.record):
        if path:
            print(f"wrote {path}", file=sys.stderr)
    return 0


def ncap_play() -> None:
    """The `ncap-play` command."""
    sys.exit(run_cli(play_main))
