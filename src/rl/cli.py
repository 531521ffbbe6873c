"""`ncap-train`: a thin shell over `rl.trainer.train`."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from typing import Any

from ncap_graph.cli import parse_constants
from ncap_graph.language.source import load_plain
from ncap_graph.plumbing import run_cli

from .envs.spec import ENVS, REWARDS, TARGETS
from .episodes import TrainingError
from .trainer import ALGORITHMS, RunConfig, train

__all__ = ["train_main"]


def _number(text: str) -> int:
    """Step counts as people write them: 20000, 2e4, 1_000_000."""
    try:
        value = float(text.replace("_", ""))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if value != int(value) or value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive whole number, got {text!r}")
    return int(value)


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="ncap-train",
                                description="Train a circuit (or an MLP) on a swimmer task into a run directory.")
    p.add_argument("--config", help="a run YAML (the keys of a run's config.yaml); flags below override it")
    p.add_argument("--resume", metavar="RUN_DIR",
                   help="continue a run from its last checkpoint (with --steps N: on to N steps in all)")
    p.add_argument("--out", help="run directory to create (required unless --resume)")
    p.add_argument("--circuit", help="connectome YAML, a shipped circuit's name (e.g. swimmer_fast) or a .ncap artifact "
                                     "(default connectomes/swimmer.yaml)")
    p.add_argument("--algo", choices=sorted(ALGORITHMS), help="learning algorithm (default cmaes)")
    p.add_argument("--model", choices=("circuit", "mlp"), help="the actor: the circuit (default) or an MLP")
    p.add_argument("--hidden", help="MLP actor sizes (default 64,64; PPO's critic too)")
    p.add_argument("--activation", choices=("tanh", "relu"), help="MLP actor activation (default: tanh for PPO, relu otherwise)")
    p.add_argument("--env", choices=ENVS, help="swim (the seed's task) or navigate (reach targets)")
    p.add_argument("--targets", choices=TARGETS, help="navigate: one target per episode, or a new one each time one is reached")
    p.add_argument("--reward", choices=REWARDS, help="navigate: target (dm_control's nearness) or progress (distance gained)")
    p.add_argument("--links", type=int, help="swimmer bodies, >= 3 (default 6; joints = links - 1)")
    p.add_argument("--viscosity", type=float, help="fluid viscosity (default: the stock model's 0)")
    p.add_argument("--density", type=float, help="fluid density (default: the stock model's 3000)")
    p.add_argument("--time-limit", type=float, help="episode length in seconds (default 30: 1000 steps)")
    p.add_argument("--randomize", action="append", default=[], metavar="NAME=LOW:HIGH",
                   help="per-episode range, e.g. viscosity=0:0.2")
    p.add_argument("--steps", type=_number, help="environment steps to train, e.g. 1e5 (default 1e6)")
    p.add_argument("--seed", type=int, help="seed of the run and of the circuit's random init (default 0)")
    p.add_argument("--epoch-steps", type=_number, help="steps between tests and checkpoints (default 2e4)")
    p.add_argument("--test-episodes", type=int, help="held-out episodes per test (default 5)")
    p.add_argument("--threads", type=int, help="torch threads (default 1)")
    p.add_argument("--device", help="where the networks learn: cpu (default), cuda or cuda:N")
    p.add_argument("--modules", help="circuit modules to switch on, comma-separated (-name switches one off)")
    p.add_argument("--no-weight-sharing", action="store_true", help="one parameter per synapse instance")
    p.add_argument("--unsigned", action="store_true", help="drop sign constraints (every group unsigned)")
    p.add_argument("--init", choices=("constant", "uniform"), help="the circuit's initial weights (default constant)")
    p.add_argument("--constant", action="append", default=[], metavar="NAME=INT",
                   help="override a circuit constant, e.g. oscillator_period=40")
    p.add_argument("--saturated-slope", type=float,
                   help="circuit, PPO/DDPG/D4PG: gradient share through clamped graded units (default 0, exact; try 0.1)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="algorithm setting, e.g. population=16")
    p.add_argument("--tensorboard", action="store_true", help="also write a TensorBoard log (pip install .[tensorboard])")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


def _overrides(args: argparse.Namespace) -> dict[str, Any]:
    data: dict[str, Any] = {}
    for key in ("circuit", "algo", "model", "activation", "steps", "seed", "epoch_steps", "test_episodes", "threads", "device",
                "saturated_slope"):
        if getattr(args, key) is not None:
            data[key] = getattr(args, key)
    if args.tensorboard:
        data["tensorboard"] = True
    if args.hidden:
        data["hidden"] = [int(h) for h in args.hidden.split(",")]
    env = {k: getattr(args, k) for k in ("env", "targets", "reward", "links", "viscosity", "density", "time_limit")
           if getattr(args, k) is not None}
    for item in args.randomize:
        name, _, bounds = item.partition("=")
        low, _, high = bounds.partition(":")
        try:
            env.setdefault("randomize", {})[name] = [float(low), float(high)]
        except ValueError:
            raise ValueError(f"--randomize expects NAME=LOW:HIGH, got {item!r}") from None
    compile_options: dict[str, Any] = {}
    if args.modules:
        compile_options["modules"] = [m.strip() for m in args.modules.split(",") if m.strip()]
    if args.no_weight_sharing:
        compile_options["weight_sharing"] = False
    if args.unsigned:
        compile_options["sign_constraints"] = False
    if args.init:
        compile_options["init"] = args.init
    if args.constant:
        compile_options["constants"] = parse_constants(args.constant, "--constant")
    algo_config = {}
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep:
            raise ValueError(f"--set expects KEY=VALUE, got {item!r}")
        algo_config[key.strip()] = load_plain(value)
    return {"data": data, "env": env, "compile": compile_options, "algo_config": algo_config}


def train_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-train`: train a run, or resume one; exit status.

    Flags override `--config`'s settings, which override `RunConfig`'s defaults; the run's line (its directory, steps
    and last test score) goes to stderr. `ncap_train` is the command: it prints an error as one line and exits.

    Args:
        argv: The command's arguments (`ncap-train --help` lists them); None: `sys.argv[1:]`.

    Returns:
        0 (failures raise).

    Raises:
        ValueError: Flags that contradict each other (`--resume` with a setting, no `--out`), or a bad `--set`.
        ConfigError: A bad setting or file, or a run already in `--out` (see `train`).
        TrainingError: The run diverged.

    Examples:
        One tiny generation of CMA-ES, then the run extended by resuming it:

        >>> import tempfile
        >>> from rl.cli import train_main
        >>> from rl.run import Run
        >>> out = tempfile.TemporaryDirectory()
        >>> train_main(["--circuit", "swimmer", "--out", out.name, "--links", "4", "--time-limit", "0.3",
        ...             "--steps", "40", "--epoch-steps", "40", "--test-episodes", "1",
        ...             "--set", "population=4", "--set", "episodes=1", "--set", "workers=0", "--no-progress"])
        0
        >>> train_main(["--resume", out.name, "--steps", "80", "--no-progress"])
        0
        >>> Run(out.name).checkpoint_steps()
        [40, 80]
        >>> out.cleanup()
    """
    args = _parser().parse_args(argv)
    if args.resume:
        given = [f"--{k.replace('_', '-')}" for k, v in vars(args).items()
                 if k not in ("resume", "steps", "no_progress") and v not in (None, False, [])]
        if given:
            raise ValueError(f"--resume continues a run as it was configured: {', '.join(given)} cannot change it "
                             "(--steps extends it)")
        run = train(RunConfig(), args.resume, resume=True, progress=not args.no_progress, steps=args.steps)
    else:
        if not args.out:
            raise ValueError("--out RUN_DIR is required (or --resume RUN_DIR)")
        base = RunConfig.load(args.config).to_dict() if args.config else {}
        if args.algo and base.get("algo", args.algo) != args.algo:
            base.pop("algo_config")  # another algorithm than the file's: start from its own defaults
        parts = _overrides(args)
        base.update(parts["data"])
        for key in ("env", "compile", "algo_config"):
            base[key] = {**base.get(key, {}), **parts[key]}
        run = train(RunConfig.from_dict(base, where=args.config), args.out, progress=not args.no_progress)
    last = run.read_log()[-1]
    print(f"{run.path}: {last['train/steps']} steps, test score {float(last['test/episode_score/mean']):.1f}", file=sys.stderr)
    return 0


def ncap_train() -> None:
    """The `ncap-train` command (a diverged run exits 1)."""
    sys.exit(run_cli(train_main, failures=(TrainingError,)))


if __name__ == "__main__":
    ncap_train()

