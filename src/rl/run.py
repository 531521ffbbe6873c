"""A run directory: config.yaml, log.csv and checkpoints/, the unit everything downstream reads.

`rl.trainer.train` makes one; play, eval, plot, lesions and sweeps read it through `Run`.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import torch

from ncap_graph import CircuitWarning
from ncap_graph.plumbing import LocatedError, Location

from .errors import ConfigError

CHECKPOINT_KEYS = ("algo", "policy", "log_rows")  # what resuming and acting read from a checkpoint

__all__ = ["CHECKPOINT_KEYS", "CheckpointWarning", "Run"]


class CheckpointWarning(CircuitWarning):
    """A damaged checkpoint was passed over for the newest readable one.

    Loading the 'last' policy (`rl.checkpoints.load_policy`) warns and uses that one; resuming (`train(..., resume=True)`)
    also sets the damaged file aside, as `step_N.pt.damaged`.

    Examples:
        >>> import tempfile, warnings
        >>> from rl.checkpoints import load_policy
        >>> from rl.trainer import RunConfig, train
        >>> config = RunConfig(circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> out = tempfile.TemporaryDirectory()
        >>> run = train(config, out.name, progress=False)
        >>> _ = run.checkpoint(80).write_bytes(b"cut short")  # a save that never finished
        >>> with warnings.catch_warnings(record=True) as caught:
        ...     warnings.simplefilter("always")
        ...     policy = load_policy(run.path)
        >>> policy.step, caught[0].category.__name__
        (40, 'CheckpointWarning')
        >>> print(str(caught[0].message).replace(out.name, "RUN"))
        RUN/checkpoints/step_80.pt: cannot read the checkpoint (UnpicklingError); using step 40, the newest readable one
        >>> out.cleanup()
    """


class Run:
    """A run directory: its config, log and checkpoints.

    Nothing is read or made on construction: a `Run` names the files (`train` makes them).

    Args:
        path: The run directory.

    Attributes:
        path: The run directory.
        config_path: RUN/config.yaml, the run's complete config.
        log_path: RUN/log.csv, one row per epoch.
        checkpoints: RUN/checkpoints, one `step_N.pt` per epoch.

    Examples:
        >>> import tempfile
        >>> from rl.run import Run
        >>> out = tempfile.TemporaryDirectory()
        >>> run = Run(out.name)
        >>> run.config_path.name, run.checkpoint(40).name, run.checkpoint_steps(), run.read_log()
        ('config.yaml', 'step_40.pt', [], [])
        >>> run.write_log([{"train/steps": 40, "test/episode_score/mean": 2.5}])
        >>> run.read_log()
        [{'train/steps': '40', 'test/episode_score/mean': '2.5'}]
        >>> run.newest_readable_checkpoint()
        Traceback (most recent call last):
        rl.errors.ConfigError: .../checkpoints: the run has no checkpoint yet
        >>> run.checkpoints.mkdir()
        >>> _ = run.checkpoint(40).write_bytes(b"garbage")
        >>> run.load_checkpoint(40)
        Traceback (most recent call last):
        rl.errors.ConfigError: .../checkpoints/step_40.pt: cannot read the checkpoint (UnpicklingError)
        >>> out.cleanup()
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.config_path = self.path / "config.yaml"
        self.log_path = self.path / "log.csv"
        self.checkpoints = self.path / "checkpoints"

    def checkpoint_steps(self) -> list[int]:
        """The steps that have a checkpoint, oldest first.

        Returns:
            The steps of the files `checkpoints/step_N.pt`, sorted.
        """
        return sorted(int(p.stem.removeprefix("step_")) for p in self.checkpoints.glob("step_*.pt"))

    def checkpoint(self, step: int) -> Path:
        """The checkpoint file of `step`.

        Args:
            step: The environment steps trained when it was saved.

        Returns:
            Its path, `checkpoints/step_N.pt` (whether or not it exists).
        """
        return self.checkpoints / f"step_{step}.pt"

    def load_checkpoint(self, step: int) -> dict[str, Any]:
        """A checkpoint's plain data (no code runs on load), mapped to the CPU.

        So a GPU run's checkpoints load on any machine (`load_state_dict` moves them to the algorithm's device); a damaged file
        (truncated, empty, garbage, or a torch file that is no checkpoint) is a located error.

        Args:
            step: The checkpoint's step.

        Returns:
            Its data: 'algo' (the algorithm's state), 'policy' (the policy's state dict), 'log_rows' (log rows at the time).

        Raises:
            ConfigError: The file is missing, unreadable or no checkpoint.
        """
        path = self.checkpoint(step)
        try:
            state = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as exc:  # torch raises many types for a damaged or foreign file
            raise ConfigError(Location(str(path)), f"cannot read the checkpoint ({type(exc).__name__})") from None
        missing = [key for key in CHECKPOINT_KEYS if not isinstance(state, dict) or key not in state]
        if missing:
            raise ConfigError(Location(str(path)), f"not a checkpoint (no {', '.join(map(repr, missing))})")
        return state

    def newest_readable_checkpoint(self) -> tuple[int, dict[str, Any], list[ConfigError]]:
        """The newest checkpoint that can be read, its data, and why each newer one cannot.

        A save cut short costs an epoch, not the run. A located error when there is none, or none can be read.

        Returns:
            The step, its data (as `load_checkpoint`'s), and the errors of the newer damaged ones, newest first.

        Raises:
            ConfigError: The run has no checkpoint, or none can be read.
        """
        damaged: list[ConfigError] = []
        for step in reversed(self.checkpoint_steps()):
            try:
                return step, self.load_checkpoint(step), damaged
            except LocatedError as error:
                damaged.append(error)
        if not damaged:
            raise ConfigError(Location(str(self.checkpoints)), "the run has no checkpoint yet")
        reasons = "; ".join(f"{Path(str(error.location.file)).name}: {error.message}" for error in reversed(damaged))
        raise ConfigError(Location(str(self.checkpoints)), "no checkpoint of the run can be read", reasons)

    def read_log(self) -> list[dict[str, str]]:
        """log.csv's rows (none before the first epoch).

        Returns:
            One mapping per epoch, column -> the text log.csv holds.
        """
        if not self.log_path.exists():
            return []
        with self.log_path.open() as f:
            return list(csv.DictReader(f))

    def write_log(self, rows: list[dict[str, Any]]) -> None:
        """Rewrite the whole log atomically (it is small: one row per epoch).

        Args:
            rows: One mapping per epoch; the columns are every key in order of appearance.
        """
        columns = list(dict.fromkeys(key for row in rows for key in row))
        tmp = self.log_path.with_suffix(".csv.tmp")
        with tmp.open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=columns)
            writer.writeheader()
            writer.writerows(rows)
        tmp.replace(self.log_path)
