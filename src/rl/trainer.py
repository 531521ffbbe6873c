"""The trainer: one run = one directory (config.yaml, log.csv, checkpoints/, the final artifact).

A run's `config.yaml` is complete and declarative: `train(RunConfig.load(path))` reproduces it.
Everything downstream (play, eval, plot, sweep) reads run directories and nothing else.
"""

from __future__ import annotations

import dataclasses
import math
import re
import sys
import time
import typing
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch
import yaml
from torch import nn
from tqdm import tqdm

from ncap_graph import compile_circuit, save_artifact
from ncap_graph.language.source import load_plain, read_source
from ncap_graph.plumbing import LocatedError, Location, atomic_torch_save, atomic_write_bytes
from ncap_graph.reader import MUST_BE, Reader

from .algos.base import Algorithm
from .algos.ddpg import D4PG, DDPG, D4PGConfig, DDPGConfig
from .algos.evolution import CMAES, ES, CMAESConfig, ESConfig
from .algos.ppo import PPO, PPOConfig
from .algos.settings import SettingError
from .envs import EnvSpec
from .envs.navigate import summarize
from .episodes import TEST_SEED_OFFSET, TrainingError, run_episodes
from .errors import ConfigError
from .networks import Critic, GaussianActor, MeanMLP, ObservationNormalizer
from .policies import CircuitActor, load_circuit_model
from .run import CheckpointWarning, Run

ALGORITHMS: dict[str, tuple[type, type]] = {
    "cmaes": (CMAES, CMAESConfig),
    "es": (ES, ESConfig),
    "ppo": (PPO, PPOConfig),
    "ddpg": (DDPG, DDPGConfig),
    "d4pg": (D4PG, D4PGConfig),
}
SEARCH = ("cmaes", "es")  # search the circuit's weights directly; the others learn through gradients
OFF_POLICY = ("ddpg", "d4pg")  # deterministic actor, critic built by the algorithm
MODELS = ("circuit", "mlp")
# compile_circuit's options a run may set: the body gives the joints, and training always runs dense
COMPILE_OPTIONS = [name for name in typing.get_type_hints(compile_circuit)
                   if name not in ("circuit", "joints", "execution", "return")]

__all__ = [
    "ALGORITHMS",
    "MODELS",
    "RunConfig",
    "StepsWarning",
    "build",
    "build_policy",
    "planned_steps",
    "train",
]


class StepsWarning(UserWarning):
    """The steps a run takes are not the ones asked for: an algorithm takes whole rounds of steps.

    `train` warns before it trains; `planned_steps` says what a run will take.

    Examples:
        A study that wants exact step counts can make the warning an error (nothing is trained or written):

        >>> import warnings
        >>> from rl.trainer import RunConfig, StepsWarning, train
        >>> config = RunConfig(circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=50, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> with warnings.catch_warnings():
        ...     warnings.simplefilter("error", StepsWarning)
        ...     train(config, "never-written", progress=False)
        Traceback (most recent call last):
        rl.trainer.StepsWarning: cmaes trains in whole rounds of 40 environment steps (...): 50 steps with epochs of 40 train
        80 steps in 2 epochs
    """




@dataclass
class RunConfig:
    """Everything a training run is: algorithm, model, circuit, environment and budget, as config.yaml holds it.

    Checked on construction (a located `ConfigError` names the bad setting); unset choices are resolved by algorithm and model.

    Attributes:
        algo: 'cmaes', 'es', 'ppo', 'ddpg' or 'd4pg'.
        model: 'circuit' (a compiled circuit as the actor) or 'mlp'.
        circuit: The circuit file, shipped circuit name or `.ncap` artifact of a circuit run.
        compile: `compile_circuit` options (modules, init, weight_sharing, ...).
        env: `EnvSpec` fields.
        algo_config: Overrides of the algorithm's settings (`CMAESConfig`, `ESConfig`, `PPOConfig`, `DDPGConfig`).
        hidden: The MLP actor's (and PPO critic's) hidden sizes.
        activation: The MLP actor's activation; unset: tanh for PPO, relu for DDPG and D4PG.
        action_std: PPO's Gaussian noise; unset: 0.1 fixed for the circuit (the seed's), 1.0 for an MLP.
        learnable_std: Whether that noise is learnt; unset: for an MLP (tonic's policy head).
        saturated_slope: For a circuit and a gradient learner, the gradient share through clamped units (0: exact).
        steps: Environment steps in all.
        seed: Seeds the networks, the environments and the search.
        epoch_steps: Environment steps between a test, a log row and a checkpoint.
        test_episodes: Deterministic test episodes per epoch.
        threads: Torch threads of the learner.
        tensorboard: Also log every column to RUN/tensorboard.
        device: Where the networks learn: 'cpu', 'cuda' or 'cuda:N' (the environments always step on the CPU).
        env_spec: The `EnvSpec` that `env` gives (set on construction; `env` is written out in full).
        algo_settings: The algorithm's settings (`CMAESConfig`, ...) with `algo_config` applied (set on construction).

    Examples:
        >>> from rl.trainer import RunConfig
        >>> config = RunConfig(algo="ppo", model="mlp", steps=100_000)
        >>> config.activation, config.action_std, config.algo_settings.n_envs
        ('tanh', 1.0, 16)
        >>> RunConfig.from_dict(config.to_dict()).to_dict() == config.to_dict()
        True
    """

    algo: str = "cmaes"
    model: str = "circuit"
    circuit: str = "connectomes/swimmer.yaml"
    compile: dict[str, Any] = field(default_factory=dict)  # compile_circuit options (modules, init, ...)
    env: dict[str, Any] = field(default_factory=dict)  # EnvSpec fields
    algo_config: dict[str, Any] = field(default_factory=dict)  # overrides of the algorithm's config
    hidden: list[int] = field(default_factory=lambda: [64, 64])  # MLP actor (and PPO critic) sizes
    activation: str | None = None  # MLP actor activation: tanh for PPO, relu for DDPG/D4PG when unset
    action_std: float | None = None  # PPO's Gaussian noise: 0.1 fixed for the circuit (the seed's),
    learnable_std: bool | None = None  # 1.0 learnable for an MLP (tonic's policy head) when unset
    saturated_slope: float = 0.0  # circuit, gradient learners: gradient share through clamped units (0: exact)
    steps: int = 1_000_000
    seed: int = 0
    epoch_steps: int = 20_000
    test_episodes: int = 5
    threads: int = 1
    tensorboard: bool = False  # also log every column to RUN/tensorboard (pip install .[tensorboard])
    device: str = "cpu"  # where the networks learn: cpu, cuda or cuda:N (the environments always step on the CPU)

    def __post_init__(self) -> None:
        reader, values = Reader(None, ConfigError, MUST_BE), vars(self)
        reader.settings(self, at_least={"steps": 1, "epoch_steps": 1, "test_episodes": 1, "threads": 1, "seed": 0,
                                        "hidden": 1, "saturated_slope": 0}, above={"action_std": 0},
                        at_most={"saturated_slope": 1})
        reader.unknown(self.compile, "compile", COMPILE_OPTIONS, "unknown compile option '{key}'")
        options = typing.get_type_hints(compile_circuit)
        for key in self.compile:
            reader.typed(self.compile, key, "compile", options[key])
        reader.choice(values, "algo", "", ALGORITHMS, "algorithm")
        reader.choice(values, "model", "", MODELS, "model")
        if self.model == "mlp" and self.algo in SEARCH:
            raise reader.field_error(values, "model", "", f"{self.algo} searches a circuit's weights",
                                     "use --model circuit, or --algo ppo")
        if self.action_std is None:
            self.action_std = 0.1 if self.model == "circuit" else 1.0
        if self.learnable_std is None:
            self.learnable_std = self.model == "mlp"
        if not re.fullmatch(r"cpu|cuda(:\d+)?", str(self.device)):
            raise reader.field_error(values, "device", "", f"unknown device '{self.device}'", "expected cpu, cuda or cuda:N")
        if self.device != "cpu" and not torch.cuda.is_available():
            raise reader.field_error(values, "device", "", "CUDA was requested but no CUDA device is available",
                                     "use --device cpu")
        if self.activation is None:
            self.activation = "relu" if self.algo in OFF_POLICY else "tanh"
        reader.choice(values, "activation", "", ("tanh", "relu"), "activation")
        if not self.hidden:
            raise reader.field_error(values, "hidden", "", "hidden must be a list of positive sizes, got []")
        self.env_spec = EnvSpec.from_dict(self.env)
        self.env = self.env_spec.to_dict()
        config_cls = ALGORITHMS[self.algo][1]
        reader.unknown(self.algo_config, "algo_config", [f.name for f in dataclasses.fields(config_cls)],
                       f"unknown {self.algo} setting '{{key}}'")
        try:
            self.algo_settings = config_cls(**self.algo_config)
        except SettingError as error:
            raise ConfigError(Location(key=f"algo_config.{error.name}"), f"{self.algo} {error.name} {error.message}") from None

    def to_dict(self) -> dict[str, Any]:
        """Plain data for config.yaml, the algorithm's settings written out in full.

        Returns:
            Every field by name, `algo_config` complete (defaults included).
        """
        data = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        data["algo_config"] = dataclasses.asdict(self.algo_settings)  # complete: defaults written out
        return data

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str | None = None) -> RunConfig:
        """The config in `data`; unknown or bad settings are a `ConfigError` located in `where`.

        Args:
            data: Run settings by name, as config.yaml holds them.
            where: The file `data` came from, for the error's location.

        Returns:
            The checked config.

        Raises:
            ConfigError: An unknown setting, or a bad value (located at its key).
        """
        Reader(where, ConfigError).unknown(data, "", [f.name for f in dataclasses.fields(cls)], "unknown run setting '{key}'")
        try:
            return cls(**data)
        except LocatedError as error:
            raise ConfigError(Location(where, None, error.location.key), error.message, error.hint) from None

    @classmethod
    def load(cls, path: str | Path, **overrides: Any) -> RunConfig:
        """A run YAML, with `overrides` applied before validation (e.g. device='cpu' to replay a GPU run).

        Args:
            path: A run YAML: a run's config.yaml, or a file of its keys.
            **overrides: Settings that replace the file's.

        Returns:
            The checked config.

        Raises:
            ConfigError: The file is unreadable, or a setting unknown or bad (located in the file).
        """
        data = load_plain(read_source(path, "run config"))
        return cls.from_dict({**(data or {}), **overrides}, where=str(path))


def build_policy(config: RunConfig) -> tuple[nn.Module, ObservationNormalizer | None]:
    """The policy a run trains, acting on raw observations: the circuit actor, or the MLP actor and its normaliser.

    Args:
        config: The run's config (its model, circuit, compile options, body and device).

    Returns:
        The policy module, and the MLP's observation normaliser (None for a circuit).

    Examples:
        >>> from rl.trainer import RunConfig, build_policy
        >>> policy, normalizer = build_policy(RunConfig(circuit="swimmer", env={"links": 4}))
        >>> type(policy).__name__, normalizer, policy.compiled.n_parameters
        ('CircuitActor', None, 4)
        >>> policy, normalizer = build_policy(RunConfig(algo="ppo", model="mlp", env={"links": 4}, hidden=[8]))
        >>> type(policy).__name__, type(normalizer).__name__
        ('MeanMLP', 'ObservationNormalizer')
    """
    spec, device = config.env_spec, torch.device(config.device)
    if config.model == "circuit":
        execution = "dense" if config.algo in SEARCH else "auto"  # a population needs dense layers; gradients, sparse ones
        actor = CircuitActor(load_circuit_model(config.circuit, spec, config.compile, execution), spec)
        actor.circuit.saturated_slope = config.saturated_slope
        return actor.to(device), None
    normalizer = ObservationNormalizer(spec.obs_size)
    return MeanMLP(spec.obs_size, spec.action_size, config.hidden, config.activation, normalizer).to(device), normalizer


def build(config: RunConfig) -> tuple[Algorithm, nn.Module]:
    """The algorithm and the policy module it trains (the circuit actor, or the MLP actor).

    Sets torch's threads and seed from the config, as a run starts.

    Args:
        config: The run's config.

    Returns:
        The algorithm (close it when done: it may hold environment workers) and the policy it trains.

    Raises:
        ConfigError: An off-policy algorithm (DDPG, D4PG) for a stateful circuit.

    Examples:
        >>> from rl.trainer import RunConfig, build
        >>> config = RunConfig(circuit="swimmer", env={"links": 4, "time_limit": 0.3},
        ...                    algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> algo, policy = build(config)
        >>> type(algo).__name__, algo.steps_per_round, type(policy).__name__
        ('CMAES', 40, 'CircuitActor')
        >>> algo.close()
    """
    torch.set_num_threads(config.threads)
    torch.manual_seed(config.seed)
    spec, device = config.env_spec, torch.device(config.device)
    algo_cls = ALGORITHMS[config.algo][0]
    policy, normalizer = build_policy(config)
    if config.algo in OFF_POLICY and getattr(policy, "stateful", False):
        raise ConfigError(Location(config.circuit, None, "algo"),
                           f"{config.algo} learns from single transitions in a replay buffer, which hold no circuit state, "
                           "but this circuit is stateful (leaky neurons or delayed synapses)", "train it with ppo, es or cmaes")
    if config.algo in SEARCH or config.algo in OFF_POLICY:
        return algo_cls(policy, spec, config.algo_settings, config.seed, device=device), policy
    if normalizer is None:  # the critic's own; an MLP actor shares its normaliser with the critic
        normalizer = ObservationNormalizer(spec.obs_size)
    actor = GaussianActor(policy, spec.action_size, std=config.action_std, learnable_std=config.learnable_std)
    critic = Critic(spec.obs_size, config.hidden, "tanh", normalizer)
    return PPO(actor, critic, normalizer, spec, config.algo_settings, config.seed, device=device), policy




def train(config: RunConfig, out: str | Path, resume: bool = False, progress: bool = True,
          steps: int | None = None) -> Run:
    """Train `config` into the run directory `out` and return its `Run` (more in the training guide).

    `out` gets config.yaml, log.csv (one row per epoch: its steps and time, the test episodes' scores, the algorithm's
    metrics), checkpoints/ (one per epoch) and the final model: model.ncap for a circuit, model.pt for an MLP. Each
    epoch ends with `config.test_episodes` deterministic test episodes, seeded `seed + TEST_SEED_OFFSET`.

    Args:
        config: The run. Ignored with `resume`: the run's own config.yaml is continued.
        out: The run directory; it must hold no run yet, unless resuming.
        resume: Continue the run in `out` from its newest readable checkpoint (damaged newer ones are set aside with a
            `CheckpointWarning`).
        progress: Show a progress bar.
        steps: With `resume`: train to this many steps in all; a finished run is extended, its config.yaml saying so.

    Returns:
        The run directory.

    Raises:
        ConfigError: A run exists in `out` already; there is none to resume; `steps` is fewer than it has trained; the
            config cannot be built.
        TrainingError: A loss or an action became NaN or infinite (the checkpoints so far are kept).

    Examples:
        One generation of CMA-ES (4 candidates, one 10-step episode each) on the 4-parameter swimmer circuit:

        >>> import tempfile
        >>> from rl.trainer import RunConfig, train
        >>> config = RunConfig(circuit="swimmer", env={"links": 4, "time_limit": 0.3}, steps=40, epoch_steps=40,
        ...                    test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
        >>> out = tempfile.TemporaryDirectory()
        >>> run = train(config, out.name, progress=False)
        >>> sorted(p.name for p in run.path.iterdir()), run.checkpoint_steps()
        (['checkpoints', 'config.yaml', 'log.csv', 'model.ncap'], [40])
        >>> row = run.read_log()[-1]
        >>> row["train/steps"], round(float(row["test/episode_score/mean"]), 2)
        ('40', 2.41)

        Resumed with more steps, the run goes on from its last checkpoint:

        >>> run = train(config, out.name, resume=True, progress=False, steps=80)
        >>> run.checkpoint_steps(), RunConfig.load(run.config_path).steps
        ([40, 80], 80)
        >>> out.cleanup()
    """
    run = Run(out)
    if resume:
        config = _resumed_config(run, steps)
    elif run.config_path.exists():
        hint = "use --resume to continue it or choose another --out"
        raise ConfigError(Location(str(run.path)), "a run already exists here", hint)
    algo, policy = build(config)
    _say_rounding(config, algo)
    if getattr(algo, "announcement", None):  # a choice made for the circuit's size (CMA-ES's covariance)
        print(f"{config.algo}: {algo.announcement}", file=sys.stderr)
    try:
        rows: list[dict[str, Any]] = []
        seconds = 0.0
        if resume and run.checkpoint_steps():
            step, state, damaged = run.newest_readable_checkpoint()
            algo.load_state_dict(state["algo"])
            rows = [dict(r) for r in run.read_log()[: state["log_rows"]]]
            seconds = float(rows[-1]["train/seconds"]) if rows else 0.0
            _set_aside(damaged, step)
        else:
            run.checkpoints.mkdir(parents=True, exist_ok=True)
            run.config_path.write_text(yaml.safe_dump(config.to_dict(), sort_keys=False))
        board = _tensorboard(run) if config.tensorboard else None
        with tqdm(total=config.steps, initial=algo.env_steps, unit="step", disable=not progress, dynamic_ncols=True) as bar:
            while algo.env_steps < config.steps:
                before, start = algo.env_steps, time.perf_counter()
                metrics = algo.train(min(config.epoch_steps, config.steps - algo.env_steps))
                elapsed = time.perf_counter() - start
                seconds += elapsed
                # losses and learner statistics; an episode statistic may be NaN (no target reached yet)
                bad = [k for k, v in metrics.items() if not k.startswith("train/") and not math.isfinite(v)]
                if bad:
                    raise TrainingError(f"{', '.join(bad)} became NaN or infinite at step {algo.env_steps}")
                rows.append(_epoch_row(algo, config, before, seconds, elapsed, metrics))
                run.write_log(rows)
                if board is not None:
                    for key, value in rows[-1].items():
                        board.add_scalar(key, float(value), algo.env_steps)
                    board.flush()
                checkpoint = {"algo": algo.state_dict(), "policy": policy.state_dict(), "log_rows": len(rows)}  # policy: to act
                atomic_torch_save(checkpoint, run.checkpoint(algo.env_steps))
                bar.update(algo.env_steps - before)
                row = rows[-1]
                bar.set_postfix(score=f"{row['test/episode_score/mean']:.0f}", steps_per_s=row["train/steps_per_second"])
        if isinstance(policy, CircuitActor):
            save_artifact(policy.compiled, run.path / "model.ncap")
        else:
            atomic_torch_save({k: v.cpu() for k, v in policy.state_dict().items()}, run.path / "model.pt")
    finally:
        algo.close()
    return run


def _resumed_config(run: Run, steps: int | None) -> RunConfig:
    if not run.config_path.exists():
        raise ConfigError(Location(str(run.path)), "no run to resume here (config.yaml is missing)")
    config = RunConfig.load(run.config_path)
    if steps is None or steps == config.steps:
        return config
    done = max(run.checkpoint_steps(), default=0)
    if steps < done:
        raise ConfigError(Location(str(run.config_path), None, "steps"),
                          f"the run has trained {done} steps already; it cannot be shortened to {steps}",
                          f"give --steps {done} or more to extend it")
    config = dataclasses.replace(config, steps=steps)
    atomic_write_bytes(run.config_path, yaml.safe_dump(config.to_dict(), sort_keys=False).encode())
    return config


def planned_steps(start: int, steps: int, epoch_steps: int, per_round: int) -> tuple[int, int]:
    """(the steps a run ends at, its epochs) from `start`.

    Each epoch asks for `epoch_steps` (the rest, last) and takes whole rounds of `per_round` steps, as the trainer's loop does.

    Args:
        start: The steps trained already.
        steps: The steps asked for in all.
        epoch_steps: The steps asked for per epoch.
        per_round: The algorithm's round (`Algorithm.steps_per_round`: a generation, a segment).

    Returns:
        The steps the run will have trained, and the epochs it takes from `start`.

    Examples:
        >>> from rl.trainer import planned_steps
        >>> planned_steps(0, steps=100, epoch_steps=40, per_round=16)  # 48 + 48 + 16
        (112, 3)
        >>> planned_steps(0, steps=80, epoch_steps=40, per_round=40)
        (80, 2)
    """
    done, epochs = start, 0
    while done < steps:
        done += -(-min(epoch_steps, steps - done) // per_round) * per_round
        epochs += 1
    return done, epochs


def _say_rounding(config: RunConfig, algo: Algorithm) -> None:
    """Warn where whole rounds make the run longer than `steps` or its epochs longer than `epoch_steps`."""
    per_round = algo.steps_per_round
    total, epochs = planned_steps(algo.env_steps, config.steps, config.epoch_steps, per_round)
    if total != config.steps or (config.epoch_steps % per_round and epochs > 1):
        warnings.warn(StepsWarning(
            f"{config.algo} trains in whole rounds of {per_round} environment steps (a generation for CMA-ES and ES, a "
            f"segment for PPO, one step of every environment for DDPG and D4PG): {config.steps} steps with epochs of "
            f"{config.epoch_steps} train {total} steps in {epochs} epoch{'s' if epochs > 1 else ''}"), stacklevel=3)


def _epoch_row(algo: Algorithm, config: RunConfig, before: int, seconds: float, elapsed: float,
               metrics: dict[str, float]) -> dict[str, Any]:
    """An epoch's log row: its steps and time, the test episodes' scores, then the algorithm's metrics."""
    tests = run_episodes(algo.act, config.env_spec, config.test_episodes, seed=config.seed + TEST_SEED_OFFSET)
    scores = tests.scores
    return {
        "train/steps": algo.env_steps,
        "train/seconds": round(seconds, 3),
        "train/steps_per_second": round((algo.env_steps - before) / elapsed, 1),
        "test/episode_score/mean": float(scores.mean()),
        "test/episode_score/std": float(scores.std()),
        "test/episode_score/min": float(scores.min()),
        "test/episode_score/max": float(scores.max()),
        "test/episode_length/mean": config.env_spec.max_steps,
        **summarize(tests.metrics, "test"),
        **metrics,
    }


def _set_aside(damaged: list[ConfigError], step: int) -> None:
    """Rename each damaged checkpoint newer than the resumed `step` to STEP.pt.damaged, saying so.

    No reader picks it up again until training writes that step afresh, and its bytes stay for a look (nothing that might be good
    is lost).
    """
    for error in damaged:
        path = Path(str(error.location.file))
        kept = path.replace(path.with_name(f"{path.name}.damaged"))
        warnings.warn(f"{error}; resuming from step {step}, the newest readable one (the file is kept as {kept.name})",
                      CheckpointWarning, stacklevel=3)


def _tensorboard(run: Run):
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        raise ConfigError(Location(key="tensorboard"), "TensorBoard logging needs the tensorboard package",
                           "pip install .[tensorboard]") from None
    return SummaryWriter(str(run.path / "tensorboard"))
