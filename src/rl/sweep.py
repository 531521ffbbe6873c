"""`ncap-sweep`: a study declared once (base run × grid × cases × seeds), run here or on a Ray cluster.

Every run of a sweep is an ordinary run directory, `STUDY/runs/HASH`, named by a hash of its complete
config: re-running a sweep skips finished runs and resumes interrupted ones from their checkpoints, and
a changed setting is a new run. Each run records its outcome (`result.json`, and `error.txt` when it
failed) in its directory; `STUDY/summary.csv` (one row per run) is rewritten after every finished run.

A sweep file (see sweeps/ablations.yaml): `base:` run settings, the keys of a run's config.yaml;
`grid:` axes, dotted keys (algo, compile.init, env.links) with a list of values each; `cases:` named
partial configs, each run over the product of the grid's axes and its own `grid:` axes, less the axes
it sets itself (a case's own value fixes that axis for it); without cases, the grid alone. `seeds:`,
a count or a list: a seed sets `seed` and, for a circuit, `compile.seed` (its random init) unless the
file sets one. Settings apply in the order base < grid < case < seed, after `algo_config.workers: 0`
(a sweep runs many runs at once, each stepping its environments in its own process). Every run is
checked as a run checks its config, and its circuit compiled; an invalid one is a located error unless
the file says `skip_invalid: true`, and two cases that give the same run are an error.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import dataclasses
import functools
import hashlib
import inspect
import itertools
import json
import multiprocessing as mp
import os
import signal
import sys
import time
import traceback
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from io import StringIO
from multiprocessing.connection import wait as wait_for
from multiprocessing.process import BaseProcess
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch

from ncap_graph import CircuitError, compile_circuit
from ncap_graph.artifact import atomic_write_bytes
from ncap_graph.cli import run_cli
from ncap_graph.errors import Location, did_you_mean
from ncap_graph.yaml_source import LocatedDict, line_of, load_located

from .checkpoints import load_policy
from .envs import EnvSpec
from .policies import CircuitActor, load_circuit_model
from .trainer import TEST_SEED_OFFSET, Run, RunConfig, evaluate, train

TOP_KEYS = ("name", "description", "base", "grid", "cases", "seeds", "skip_invalid", "summary", "evaluate")
RUN_KEYS = tuple(f.name for f in dataclasses.fields(RunConfig) if f.name != "seed")
NESTED = ("compile", "env", "algo_config")  # settings that hold settings: compile.init, env.links, algo_config.sigma
COMPILE_OPTIONS = {name: p.default for name, p in inspect.signature(compile_circuit).parameters.items()
                   if name not in ("circuit", "joints", "execution")}  # joints come from the body
EVALUATE_KEYS = ("links", "viscosity", "density", "episodes")
TIMING = ("train_seconds", "wall_seconds", "steps_per_second")  # the columns that differ between two identical runs
THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")
RESULT, ERROR = "result.json", "error.txt"


# ---------------------------------------------------------------------------------------------- the sweep file


@dataclass(frozen=True)
class Setting:
    """One value the sweep file sets, at a dotted run key (compile.weight_sharing), and where it says so."""

    key: str
    value: Any
    where: Location


@dataclass(frozen=True)
class Axis:
    """A grid axis: its key and, for each of its values, the settings that value makes."""

    key: str
    values: tuple[tuple[Setting, ...], ...]


@dataclass(frozen=True)
class Case:
    """A named partial config: the settings it fixes and the axes of its own."""

    name: str
    fixed: tuple[Setting, ...]
    grid: dict[str, Axis]
    where: Location


@dataclass(frozen=True)
class PlannedRun:
    """One run of the sweep: its config, the case it belongs to, its axis values and its group's label."""

    config: RunConfig
    case: str
    values: dict[str, str]  # column -> value, for every axis column of the sweep ('' where the run has none)
    label: str = ""  # case and the settings that vary within cases: the group its seeds form

    @functools.cached_property
    def key(self) -> str:
        return config_hash(self.config)


@dataclass(frozen=True)
class Sweep:
    name: str
    file: str
    description: str
    runs: tuple[PlannedRun, ...]
    columns: tuple[str, ...]  # axis columns of summary.csv: 'case' (when there are cases), then each axis key
    budgets: tuple[int, ...]  # steps at which summary.csv reports the test score
    threshold: float  # summary.csv reports the steps to reach this test score
    evaluate: dict[str, Any] | None  # transfer evaluation after training: links, viscosity, density, episodes
    skipped: tuple[str, ...]  # invalid combinations left out (only with skip_invalid: true)


def config_hash(config: RunConfig) -> str:
    """A stable name for a run: the hash of its complete config (every default written out)."""
    text = json.dumps(config.to_dict(), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def _plain(value: Any) -> Any:
    """YAML's located containers as plain dicts and lists (the run's config.yaml is written with safe_dump)."""
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


def _leaves(value: Any, key: str, path: str, file: str | None, container: Any = None, name: Any = None) -> list[Setting]:
    """The settings a (possibly nested) value makes at `key`: a mapping sets each of its leaves."""
    if isinstance(value, Mapping):  # an empty mapping sets nothing
        return [s for k, v in value.items()
                for s in _leaves(v, f"{key}.{k}" if key else str(k), f"{path}.{k}" if path else str(k), file, value, k)]
    return [Setting(key, _plain(value), Location(file, line_of(container, name), path))]


class _Reader:
    """Reads a sweep file into a Sweep, every mistake a located error, before anything runs."""

    def __init__(self, file: str):
        self.file = file

    def error(self, container: Any, key: Any, path: str, message: str, hint: str | None = None) -> CircuitError:
        return CircuitError(Location(self.file, line_of(container, key), path), message, hint)

    def mapping(self, value: Any, container: Any, key: Any, path: str) -> Mapping[str, Any]:
        if value is None:
            return {}
        if not isinstance(value, Mapping):
            raise self.error(container, key, path, f"expected a mapping, got {type(value).__name__}")
        return value

    @staticmethod
    def check_key(key: str, where: Location) -> None:
        """A dotted key that names a run setting: algo, compile.weight_sharing, env.links, algo_config.sigma."""
        head, _, rest = key.partition(".")
        name = rest.split(".")[0]
        if head == "seed":
            raise CircuitError(where, "seeds are set by 'seeds:'", "e.g. seeds: 3, or seeds: [0, 1, 2]")
        if head not in RUN_KEYS:
            raise CircuitError(where, f"unknown run setting '{head}'", did_you_mean(head, RUN_KEYS))
        if rest and head not in NESTED:
            raise CircuitError(where, f"'{head}' is a single setting; it has no '{rest}'")
        fields = [f.name for f in dataclasses.fields(EnvSpec)]
        if head == "env" and name and name not in fields:
            raise CircuitError(where, f"unknown environment setting '{name}'", did_you_mean(name, fields))
        if head == "compile" and name and name not in COMPILE_OPTIONS:
            raise CircuitError(where, f"unknown compile option '{name}'", did_you_mean(name, COMPILE_OPTIONS))

    def check_setting(self, setting: Setting) -> None:
        """A known key, with a value of the right shape where the sweep can tell (the run's own checks do the rest)."""
        self.check_key(setting.key, setting.where)
        head, _, rest = setting.key.partition(".")
        if head in NESTED and not rest and not isinstance(setting.value, Mapping):
            raise CircuitError(setting.where, f"{head} takes a mapping of settings, got {setting.value!r}",
                               f"e.g. {head}.NAME: VALUE")
        if head == "compile" and rest in COMPILE_OPTIONS:
            default, value = COMPILE_OPTIONS[rest], setting.value
            wrong_bool = isinstance(default, bool) and not isinstance(value, bool)
            wrong_int = type(default) is int and (not isinstance(value, int) or isinstance(value, bool))
            if wrong_bool or wrong_int:
                raise CircuitError(setting.where, f"compile.{rest} must be {type(default).__name__}, got {value!r}")

    def settings(self, value: Any, key: str, path: str, container: Any, name: Any) -> tuple[Setting, ...]:
        settings = tuple(_leaves(value, key, path, self.file, container, name))
        for setting in settings:
            self.check_setting(setting)
        return settings

    def grid(self, value: Any, container: Any, key: Any, path: str) -> dict[str, Axis]:
        axes = {}
        for name, values in self.mapping(value, container, key, path).items():
            where = f"{path}.{name}"
            self.check_key(name, Location(self.file, line_of(value, name), where))
            if not isinstance(values, list) or not values:
                raise self.error(value, name, where, "an axis takes a non-empty list of values", f"e.g. {name}: [a, b]")
            axes[name] = Axis(name, tuple(self.settings(v, name, f"{where}[{i}]", values, i) for i, v in enumerate(values)))
        return axes

    def cases(self, value: Any, top: Mapping[str, Any]) -> list[Case]:
        if value is None:
            return [Case("", (), {}, Location(self.file, line_of(top, "grid") or line_of(top), "grid"))]
        if not isinstance(value, list) or not value:
            raise self.error(top, "cases", "cases", "cases takes a non-empty list of partial run configs")
        cases, names = [], {}
        for i, data in enumerate(value):
            path = f"cases[{i}]"
            data = self.mapping(data, value, i, path)
            fixed = tuple(s for key, v in data.items() if key not in ("name", "grid")
                          for s in self.settings(v, key, f"{path}.{key}", data, key))
            name = str(data.get("name") or ", ".join(f"{s.key}={s.value}" for s in fixed) or f"case{i}")
            if name in names:
                raise self.error(data, "name", f"{path}.name", f"case name '{name}' is used twice",
                                 f"first used by cases[{names[name]}]")
            names[name] = i
            grid = self.grid(data.get("grid"), data, "grid", f"{path}.grid")
            cases.append(Case(name, fixed, grid, Location(self.file, line_of(value, i), path)))
        return cases

    def seeds(self, value: Any, top: Mapping[str, Any]) -> list[int]:
        if value is None:
            return [0]
        if _is_seed(value) and value > 0:
            return list(range(value))
        if isinstance(value, list) and value and all(_is_seed(s) for s in value) and len(set(value)) == len(value):
            return list(value)
        raise self.error(top, "seeds", "seeds", f"seeds takes a count or a list of distinct seeds, got {value!r}",
                         "e.g. seeds: 3, or seeds: [0, 1, 2]")

    def summary(self, value: Any, top: Mapping[str, Any], base: RunConfig) -> tuple[tuple[int, ...], float]:
        data = self.mapping(value, top, "summary", "summary")
        for key in data:
            if key not in ("budgets", "threshold"):
                raise self.error(data, key, f"summary.{key}", f"unknown summary option '{key}'",
                                 did_you_mean(key, ("budgets", "threshold")))
        budgets = data.get("budgets", [base.steps // 10, base.steps // 2])
        if not isinstance(budgets, list) or not all(isinstance(b, int | float) and b > 0 for b in budgets):
            raise self.error(data, "budgets", "summary.budgets", f"budgets takes a list of step counts, got {budgets!r}")
        threshold = data.get("threshold", 0.85 * base.env_spec.max_steps)  # the reward is at most 1 per step
        if not isinstance(threshold, int | float) or isinstance(threshold, bool):
            raise self.error(data, "threshold", "summary.threshold", f"threshold takes a score, got {threshold!r}")
        return tuple(sorted({int(b) for b in budgets})), float(threshold)

    def evaluate(self, value: Any, top: Mapping[str, Any]) -> dict[str, Any] | None:
        if value is None:
            return None
        data = self.mapping(value, top, "evaluate", "evaluate")
        for key in data:
            if key not in EVALUATE_KEYS:
                raise self.error(data, key, f"evaluate.{key}", f"unknown evaluate option '{key}'",
                                 did_you_mean(key, EVALUATE_KEYS))
        for key in ("links", "viscosity"):
            if not isinstance(data.get(key), list) or not data[key]:
                raise self.error(data, key if key in data else None, f"evaluate.{key}", f"evaluate needs a list of {key} values")
        episodes = data.get("episodes", 5)
        if not isinstance(episodes, int) or isinstance(episodes, bool) or episodes < 1:
            raise self.error(data, "episodes", "evaluate.episodes", f"episodes must be a positive integer, got {episodes!r}")
        try:
            import rl.transfer  # noqa: F401
        except ImportError as exc:
            raise self.error(top, "evaluate", "evaluate", f"the transfer evaluation needs rl.transfer ({exc})") from None
        return {"links": list(data["links"]), "viscosity": list(data["viscosity"]), "density": _plain(data.get("density")),
                "episodes": episodes}


def _is_seed(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def load_sweep(path: str | Path) -> Sweep:
    """Read, expand and validate a sweep file: every run's config, checked as a run would check it."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise CircuitError(Location(str(path)), f"cannot read the sweep file: {exc.strerror}") from None
    file = str(path)
    reader = _Reader(file)
    top = load_located(text, file)
    if not isinstance(top, LocatedDict):
        raise CircuitError(Location(file, 1), "a sweep file is a mapping", "with base:, grid: and/or cases:, seeds:")
    for key in top:
        if key not in TOP_KEYS:
            hint = f"run settings go under base: (base.{key})" if key in RUN_KEYS else did_you_mean(key, TOP_KEYS)
            raise reader.error(top, key, key, f"unknown sweep field '{key}'", hint)
    base = reader.settings(reader.mapping(top.get("base"), top, "base", "base"), "", "base", top, "base")
    grid = reader.grid(top.get("grid"), top, "grid", "grid")
    cases = reader.cases(top.get("cases"), top)
    seeds = reader.seeds(top.get("seeds"), top)
    skip_invalid = top.get("skip_invalid", False)
    if not isinstance(skip_invalid, bool):
        raise reader.error(top, "skip_invalid", "skip_invalid", f"skip_invalid takes true or false, got {skip_invalid!r}")
    runs, skipped = _expand(base, grid, cases, seeds, skip_invalid)
    if not runs:
        raise CircuitError(Location(file, line_of(top)), "every combination of this sweep is invalid", "; ".join(skipped[:3]))
    budgets, threshold = reader.summary(top.get("summary"), top, runs[0].config)
    columns = (["case"] if top.get("cases") is not None else []) + list(dict.fromkeys(
        [*grid, *(key for case in cases for key in [*case.grid, *(s.key for s in case.fixed)])]))
    planned = _with_labels([dataclasses.replace(r, values={c: _column(r, c) for c in columns}) for r in runs], columns)
    description = top.get("description") or ""
    return Sweep(str(top.get("name") or path.stem), file, str(description).strip(), tuple(planned), tuple(columns),
                 budgets, threshold, reader.evaluate(top.get("evaluate"), top), tuple(skipped))


# Runs of a sweep step their environments in their own process: the sweep's parallelism is across runs.
_SWEEP_DEFAULTS = (Setting("algo_config.workers", 0, Location(key="algo_config.workers")),)


def _expand(base: Sequence[Setting], grid: Mapping[str, Axis], cases: Sequence[Case], seeds: Sequence[int],
            skip_invalid: bool) -> tuple[list[PlannedRun], list[str]]:
    """Seed-major, so that the first results cover every group: (seed, case, grid point) in file order."""
    runs, skipped, seen, checked = [], [], {}, set()
    for seed in seeds:
        for case in cases:
            fixed = {s.key for s in case.fixed}
            axes = [axis for key, axis in {**grid, **case.grid}.items() if key not in fixed]
            for point in itertools.product(*(axis.values for axis in axes)):
                point_values = {axis.key: _describe(settings) for axis, settings in zip(axes, point, strict=True)}
                settings = [*_SWEEP_DEFAULTS, *base, *itertools.chain(*point), *case.fixed]
                try:
                    config = _validated(settings, case, point_values, seed)
                    _check_compiles(config, settings, case, point_values, checked)
                except CircuitError as error:
                    if not skip_invalid:
                        raise
                    skipped.append(str(error))
                    continue
                run = PlannedRun(config, case.name, point_values)
                if run.key in seen:
                    other = seen[run.key]
                    raise CircuitError(case.where, f"this gives the same run as case '{other.case}' "
                                       f"({_describe_point(other.values) or 'its base'}, seed {seed})",
                                       "make the cases and axis values differ")
                seen[run.key] = run
                runs.append(run)
    return runs, list(dict.fromkeys(skipped))


def _describe(settings: Sequence[Setting]) -> str:
    return ", ".join(f"{s.key}={s.value}" for s in settings) if len(settings) != 1 else str(settings[0].value)


def _describe_point(values: Mapping[str, str]) -> str:
    return ", ".join(f"{k}={v}" for k, v in values.items())


def _context(case: Case, point: Mapping[str, str]) -> str:
    """Which run an error is about: its case and grid point."""
    return ", ".join(filter(None, [f"case '{case.name}'" if case.name else "", _describe_point(point)]))


def _assemble(settings: Sequence[Setting]) -> dict[str, Any]:
    data: dict[str, Any] = {}
    for setting in settings:
        *parents, last = setting.key.split(".")
        node = data
        for part in parents:
            node = node.setdefault(part, {})
        node[last] = setting.value
    return data


def _source(settings: Sequence[Setting], key: str | None, case: Case) -> Location:
    """Where the sweep file set the value a run's check rejects: the last setting of that key, else the case."""
    if key:
        for setting in reversed(settings):
            names = setting.key == key or setting.key.endswith(f".{key}") or setting.key.startswith(f"{key}.")
            if names and setting.where.file is not None:
                return setting.where
    return case.where


def _validated(settings: Sequence[Setting], case: Case, point: Mapping[str, str], seed: int = 0) -> RunConfig:
    """The run's RunConfig; a seed also seeds a circuit's random init (compile.seed) unless the file sets it."""
    data = _assemble(settings)
    data["seed"] = seed
    if data.get("model", "circuit") == "circuit" and "seed" not in data.get("compile", {}):
        data.setdefault("compile", {})["seed"] = seed
    context = _context(case, point)
    try:
        return RunConfig.from_dict(data)
    except CircuitError as error:
        message = f"{error.message} (in the run {context})" if context else error.message
        raise CircuitError(_source(settings, error.location.key, case), message, error.hint) from None
    except (TypeError, ValueError) as error:
        raise CircuitError(case.where, f"{error} (in the run {context})" if context else str(error)) from None


def _check_compiles(config: RunConfig, settings: Sequence[Setting], case: Case, point: Mapping[str, str],
                    checked: set[str]) -> None:
    """A circuit must compile for the run's body with the run's options (once per distinct combination)."""
    if config.model != "circuit":
        return
    key = json.dumps([config.circuit, config.env_spec.links, config.compile], sort_keys=True)
    if key in checked:
        return
    try:
        CircuitActor(load_circuit_model(config.circuit, config.env_spec, config.compile), config.env_spec)
    except CircuitError as error:
        option = error.location.key
        where = _source(settings, f"compile.{option}" if option in COMPILE_OPTIONS else "circuit", case)
        context = _context(case, point)
        message = f"the circuit does not compile: {error}" + (f" (in the run {context})" if context else "")
        raise CircuitError(where, message) from None
    checked.add(key)


def _lookup(data: Mapping[str, Any], dotted: str) -> Any:
    node: Any = data
    for part in dotted.split("."):
        if not isinstance(node, Mapping) or part not in node:
            return None
        node = node[part]
    return node


def _column(run: PlannedRun, column: str) -> str:
    value = run.case if column == "case" else _lookup(run.config.to_dict(), column)
    return "" if value is None else str(value)


def _setting_label(column: str, value: Any) -> str:
    """A setting as a group label says it: 'sign constraints' / 'no sign constraints', 'uniform', 'links=8'."""
    name = column.split(".")[-1].replace("_", " ")
    if isinstance(value, bool):
        return name if value else f"no {name}"
    return value if isinstance(value, str) else f"{name}={value}"


def _with_labels(runs: list[PlannedRun], columns: Sequence[str]) -> list[PlannedRun]:
    """Label each group by its case and the settings that vary within a case (a case's constants say nothing)."""
    cases = list(dict.fromkeys(r.case for r in runs))
    varying = [c for c in columns if c != "case"
               and any(len({r.values[c] for r in runs if r.case == case}) > 1 for case in cases)]

    def label(run: PlannedRun) -> str:
        data = run.config.to_dict()
        parts = [run.case] if run.case else []
        parts += [_setting_label(c, value) for c in varying if (value := _lookup(data, c)) is not None]
        return ", ".join(parts) or run.config.algo

    return [dataclasses.replace(r, label=label(r)) for r in runs]


# ------------------------------------------------------------------------------------------- one run, anywhere


def run_directory(study: Path, run: PlannedRun) -> Path:
    return study / "runs" / run.key


def read_result(run_dir: Path) -> dict[str, Any]:
    """The run's outcome as the sweep recorded it; {} for a run that never ended (pending or interrupted)."""
    try:
        return json.loads((run_dir / RESULT).read_text())
    except (OSError, json.JSONDecodeError):
        return {}


def _write_result(run_dir: Path, result: Mapping[str, Any]) -> None:
    atomic_write_bytes(run_dir / RESULT, json.dumps(result, indent=1).encode())


def _trained(run: Run, steps: int) -> bool:
    rows = run.read_log()
    finished = bool(rows) and int(float(rows[-1]["train/steps"])) >= steps
    return finished and any((run.path / name).exists() for name in ("model.ncap", "model.pt"))


@contextlib.contextmanager
def _pinned_environment(threads: int) -> Iterator[None]:
    """OpenMP/MKL/OpenBLAS thread counts for processes started inside (they read them when they load)."""
    saved = {name: os.environ.get(name) for name in THREAD_VARIABLES}
    os.environ.update(dict.fromkeys(THREAD_VARIABLES, str(threads)))
    try:
        yield
    finally:
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value


def execute_run(config_data: Mapping[str, Any], run_dir: str, workdir: str | None = None) -> str:
    """Train one run of a sweep to its end (resuming it), then score its untrained policy on the same test
    episodes (the curve's step 0); the outcome goes to RUN/result.json, a failure's traceback to RUN/error.txt."""
    if workdir and Path(workdir).is_dir():
        os.chdir(workdir)  # a Ray worker starts elsewhere; relative circuit paths are the sweep's
    run, start, cpu_start = Run(run_dir), time.perf_counter(), time.process_time()
    previous = read_result(run.path).get("wall_seconds", 0.0)
    try:
        config = RunConfig.from_dict(config_data)
        os.environ.update(dict.fromkeys(THREAD_VARIABLES, str(config.threads)))  # for any process the run starts
        torch.set_num_threads(config.threads)
        if not _trained(run, config.steps):
            train(config, run.path, resume=run.config_path.exists(), progress=False)
        policy = load_policy(run.path, "none")
        initial = evaluate(policy.act, policy.spec, config.test_episodes, seed=config.seed + TEST_SEED_OFFSET)
        result = {"status": "done", "initial_score": float(initial.mean()),
                  "parameters": sum(p.numel() for p in policy.module.parameters())}
        (run.path / ERROR).unlink(missing_ok=True)
    except Exception as exc:  # any failure of one run is recorded, and the sweep goes on
        run.path.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(run.path / ERROR, traceback.format_exc().encode())
        result = {"status": "failed", "error": f"{type(exc).__name__}: {exc}".splitlines()[0]}
    _write_result(run.path, {**result, "wall_seconds": round(previous + time.perf_counter() - start, 2),
                             "cpu_seconds": round(time.process_time() - cpu_start, 2)})  # this attempt's; < wall: starved
    return result["status"]


def _process_main(config_data: Mapping[str, Any], run_dir: str) -> None:
    """A local run's process: Ctrl-C is the sweep's to handle; SIGTERM (the sweep stopping) unwinds cleanly."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    execute_run(config_data, run_dir)


# ---------------------------------------------------------------------------------------------------- backends


class Backend(Protocol):
    capacity: int  # runs at a time

    def start(self, key: str, config: RunConfig, run_dir: Path) -> None: ...

    def wait(self, timeout: float) -> list[tuple[str, str | None]]:
        """Runs that ended within `timeout` seconds, each with why it crashed (None if it ended by itself)."""
        ...

    def stop(self) -> None: ...

    def close(self) -> None: ...


class LocalBackend:
    """Each run in its own process, forked from a server that has imported the trainer (start-up ~0.1 s),
    `capacity` at a time; a run's crash (even in C) ends only its process."""

    def __init__(self, capacity: int):
        self.capacity = capacity
        method = "forkserver" if "forkserver" in mp.get_all_start_methods() else "spawn"
        self.context = mp.get_context(method)
        if method == "forkserver":
            self.context.set_forkserver_preload([__name__])
        self.processes: dict[str, BaseProcess] = {}

    def start(self, key: str, config: RunConfig, run_dir: Path) -> None:
        process = self.context.Process(target=_process_main, args=(config.to_dict(), str(run_dir.resolve())),
                                       name=f"ncap-sweep-{key}")
        with _pinned_environment(config.threads):  # the server (and spawned runs) load their libraries with these
            process.start()
        self.processes[key] = process

    def wait(self, timeout: float) -> list[tuple[str, str | None]]:
        wait_for([p.sentinel for p in self.processes.values()], timeout)
        ended = []
        for key, process in list(self.processes.items()):
            if process.exitcode is not None:
                process.join()
                del self.processes[key]
                ended.append((key, None if process.exitcode == 0 else f"the run's process exited with code {process.exitcode}"))
        return ended

    def stop(self) -> None:
        for process in self.processes.values():
            process.terminate()
        for process in self.processes.values():
            process.join(10)
            if process.exitcode is None:
                process.kill()
                process.join()
        self.processes.clear()

    def close(self) -> None:
        self.stop()


def _ray():
    try:
        import ray
    except ImportError:
        raise ValueError("the ray backend needs Ray: pip install '.[ray]'") from None
    return ray


class RayBackend:
    """Each run a Ray task declaring its CPUs, on a cluster (`address`) or on a Ray started for the sweep.
    The study directory must be one path on every node (a shared file system)."""

    def __init__(self, address: str | None, capacity: int | None, threads: int):
        self.ray = _ray()
        self.owned = not self.ray.is_initialized()
        if self.owned:
            cpus = None if address else capacity or os.cpu_count()
            try:
                self.ray.init(address=address, num_cpus=cpus, include_dashboard=False, configure_logging=False)
            except ConnectionError as exc:
                raise ValueError(f"cannot reach a Ray cluster at --address {address}: {exc}") from None
        cluster_cpus = int(self.ray.cluster_resources().get("CPU", 1))
        self.capacity = capacity or max(1, cluster_cpus // threads)
        self.task = self.ray.remote(execute_run)
        self.refs: dict[Any, str] = {}

    def start(self, key: str, config: RunConfig, run_dir: Path) -> None:
        env = {"env_vars": dict.fromkeys(THREAD_VARIABLES, str(config.threads))}
        ref = self.task.options(num_cpus=config.threads, max_retries=0, runtime_env=env, name=f"ncap-sweep-{key}") \
            .remote(config.to_dict(), str(run_dir.resolve()), os.getcwd())
        self.refs[ref] = key

    def wait(self, timeout: float) -> list[tuple[str, str | None]]:
        if not self.refs:
            return []
        ready, _ = self.ray.wait(list(self.refs), num_returns=1, timeout=timeout)
        ended = []
        for ref in ready:
            key = self.refs.pop(ref)
            try:
                self.ray.get(ref)
                ended.append((key, None))
            except Exception as exc:  # the worker died: Ray says why
                ended.append((key, f"the run's Ray task failed: {type(exc).__name__}: {exc}".splitlines()[0]))
        return ended

    def stop(self) -> None:
        for ref in self.refs:
            self.ray.cancel(ref, force=True)
        self.refs.clear()

    def close(self) -> None:
        self.stop()
        if self.owned:
            self.ray.shutdown()


# ------------------------------------------------------------------------------------------- running a sweep


def _duration(seconds: float) -> str:
    seconds = round(seconds)
    return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m" if seconds >= 3600 else f"{seconds // 60}m{seconds % 60:02d}s"


class StatusLine:
    """The sweep's one live line: runs done / running / failed / left, and the ETA from the runs finished so far."""

    def __init__(self, name: str, stream: Any = None):
        self.name, self.stream = name, stream or sys.stderr
        self.live = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.last = ""

    @staticmethod
    def text(name: str, done: int, running: int, failed: int, left: int, eta: float | None) -> str:
        when = "?" if eta is None else _duration(eta)
        return f"{name}: {done} done · {running} running · {failed} failed · {left} left · ETA {when}"

    def show(self, line: str, final: bool = False) -> None:
        if self.live:
            self.stream.write(f"\r\033[K{line}" + ("\n" if final else ""))
        elif line.split(" · ETA")[0] != self.last.split(" · ETA")[0] or final:
            self.stream.write(line + "\n")  # in a log: one line per change of the counts
        self.stream.flush()
        self.last = line

    def message(self, text: str) -> None:
        self.stream.write(("\r\033[K" if self.live else "") + text + "\n")
        if self.live and self.last:
            self.stream.write(self.last)
        self.stream.flush()


@dataclass
class Outcome:
    done: int
    failed: int
    left: int
    trained: int  # runs that ran in this invocation (finished or failed)


def run_sweep(sweep: Sweep, study: Path, backend: Backend, status: StatusLine | None = None) -> Outcome:
    """Run every unfinished run of the sweep (failed ones again); the summary is rewritten as runs end.
    Ctrl-C stops the running runs (they resume from their last checkpoint next time) and keeps every result."""
    status = status or StatusLine(sweep.name)
    study.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(study / "sweep.yaml", Path(sweep.file).read_bytes())
    by_key = {run.key: run for run in sweep.runs}
    todo = [r for r in sweep.runs if read_result(run_directory(study, r)).get("status") != "done"]
    done, failed, durations, started = len(sweep.runs) - len(todo), 0, [], {}
    write_summary(sweep, study)

    def show(final: bool = False) -> None:
        mean = sum(durations) / len(durations) if durations else None
        if not todo and not started:
            eta: float | None = 0.0
        elif mean is None:
            eta = None  # no run has ended yet
        else:
            eta = (len(todo) * mean + sum(max(0.0, mean - (time.time() - t)) for t in started.values())) / backend.capacity
        status.show(StatusLine.text(sweep.name, done, len(started), failed, len(todo), eta), final)

    try:
        while todo or started:
            while todo and len(started) < backend.capacity:
                run = todo.pop(0)
                backend.start(run.key, run.config, run_directory(study, run))
                started[run.key] = time.time()
            show()
            for key, crash in backend.wait(1.0):
                durations.append(time.time() - started.pop(key))
                run_dir = run_directory(study, by_key[key])
                if crash and read_result(run_dir).get("status") != "done":
                    _write_result(run_dir, {"status": "failed", "error": crash, "wall_seconds": round(durations[-1], 2)})
                result = read_result(run_dir)
                if result.get("status") == "done":
                    done += 1
                else:
                    failed += 1
                    status.message(f"failed: {by_key[key].label}, seed {by_key[key].config.seed} ({run_dir}): "
                                   f"{result.get('error', 'no result recorded')}")
                write_summary(sweep, study)
        show(final=True)
    except KeyboardInterrupt:
        backend.stop()
        write_summary(sweep, study)
        status.message(f"stopped: {done} done, {failed} failed, {len(started) + len(todo)} left "
                       f"({len(started)} interrupted resume from their checkpoints); {study / 'summary.csv'} is up to date")
        raise
    finally:
        backend.close()
    return Outcome(done, failed, len(todo), len(durations))


# --------------------------------------------------------------------------------------------------- results


def summary_columns(sweep: Sweep) -> list[str]:
    budgets = [f"score_at_{b}" for b in sweep.budgets]
    return ["run", "group", *sweep.columns, "seed", "status", "score_at_0", *budgets, "final_score", "best_score", "auc",
            f"steps_to_{sweep.threshold:g}", "steps", "parameters", *TIMING, "error"]


def run_metrics(run: Run, result: Mapping[str, Any], budgets: Sequence[int], threshold: float) -> dict[str, Any]:
    """A finished run's figures: the test score at step 0 (untrained) and at each budget (the last test within
    it), the final and best scores, the area under the score curve over the steps trained divided by those
    steps (the mean test score during training), and the steps until the test score first reached `threshold`."""
    rows = run.read_log()
    points = [(0, float(result["initial_score"]))] + [(int(float(r["train/steps"])), float(r["test/episode_score/mean"]))
                                                      for r in rows]
    steps, scores = np.array([p[0] for p in points]), np.array([p[1] for p in points])
    reached = [s for s, score in points if score >= threshold]
    train_seconds = float(rows[-1]["train/seconds"])
    figures = {
        "score_at_0": scores[0],
        **{f"score_at_{b}": scores[steps <= b][-1] for b in budgets if b <= steps[-1]},
        "final_score": scores[-1],
        "best_score": scores.max(),
        "auc": np.trapezoid(scores, steps) / steps[-1],
        f"steps_to_{threshold:g}": reached[0] if reached else "",
        "steps": int(steps[-1]),
        "parameters": result["parameters"],
        "train_seconds": train_seconds,
        "steps_per_second": steps[-1] / train_seconds if train_seconds > 0 else "",
    }
    return {k: round(float(v), 2) if isinstance(v, float | np.floating) else v for k, v in figures.items()}


def summary_rows(sweep: Sweep, study: Path) -> list[dict[str, Any]]:
    """One row per run of the sweep, finished or not (status: done, failed, partial or pending)."""
    rows = []
    for planned in sweep.runs:
        run_dir = run_directory(study, planned)
        run, result = Run(run_dir), read_result(run_dir)
        status = result.get("status") or ("partial" if run.checkpoint_steps() else "pending")
        row: dict[str, Any] = {"run": planned.key, "group": planned.label, **planned.values, "seed": planned.config.seed,
                               "status": status, "error": result.get("error", "")}
        if status == "done":
            row.update(run_metrics(run, result, sweep.budgets, sweep.threshold))
        elif run.read_log():
            row["steps"] = int(float(run.read_log()[-1]["train/steps"]))
        if "wall_seconds" in result:
            row["wall_seconds"] = result["wall_seconds"]
        rows.append(row)
    return rows


def write_summary(sweep: Sweep, study: Path) -> Path:
    text = StringIO()
    writer = csv.DictWriter(text, fieldnames=summary_columns(sweep), lineterminator="\n")
    writer.writeheader()
    writer.writerows(summary_rows(sweep, study))
    path = study / "summary.csv"
    atomic_write_bytes(path, text.getvalue().encode())
    return path


def read_summary(study: str | Path) -> list[dict[str, str]]:
    path = Path(study) / "summary.csv"
    if not path.exists():
        raise CircuitError(Location(str(study)), "not a study directory (summary.csv is missing)", "run ncap-sweep first")
    with path.open() as f:
        return list(csv.DictReader(f))


def evaluate_transfer(sweep: Sweep, study: Path, workers: int) -> tuple[Path, Path] | None:
    """Score every finished run across the sweep's bodies and media: STUDY/transfer.csv and transfer.png."""
    from .transfer import transfer_rows, write_transfer

    finished = [r for r in sweep.runs if read_result(run_directory(study, r)).get("status") == "done"]
    if not finished or sweep.evaluate is None:
        return None
    labels = {str(run_directory(study, r)): f"{r.label}, seed {r.config.seed}" for r in finished}
    options = sweep.evaluate
    rows = transfer_rows(list(labels), options["links"], options["viscosity"], episodes=options["episodes"],
                         workers=workers, densities=options["density"])
    return write_transfer([{**row, "label": labels[row["run"]]} for row in rows], study)


# ------------------------------------------------------------------------------------------------------- CLI


def sweep_main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="ncap-sweep", description="Run a sweep of training runs into a study directory.")
    parser.add_argument("sweep", help="sweep YAML (e.g. sweeps/ablations.yaml)")
    parser.add_argument("--out", help="study directory (default studies/NAME)")
    parser.add_argument("--backend", choices=("local", "ray"), default="local")
    parser.add_argument("--address", help="Ray cluster to join: auto or HOST:PORT (default: a local Ray for the sweep)")
    parser.add_argument("--max-parallel", type=int, help="runs at a time (default: the cores, or the cluster's CPUs)")
    parser.add_argument("--dry-run", action="store_true", help="validate and list the runs, run nothing")
    args = parser.parse_args(argv)
    if args.max_parallel is not None and args.max_parallel < 1:
        raise ValueError(f"--max-parallel must be at least 1, got {args.max_parallel}")
    if args.address and args.backend != "ray":
        raise ValueError("--address is for --backend ray")
    sweep = load_sweep(args.sweep)
    study = Path(args.out or Path("studies") / sweep.name)
    for reason in sweep.skipped:
        print(f"skipped (skip_invalid): {reason}", file=sys.stderr)
    if args.dry_run:
        for run in sweep.runs:
            status = read_result(run_directory(study, run)).get("status", "to run")
            print(f"{run_directory(study, run)}  {run.label}, seed {run.config.seed}  [{status}]")
        print(f"{len(sweep.runs)} runs", file=sys.stderr)
        return 0
    threads = max(run.config.threads for run in sweep.runs)
    if args.backend == "ray":
        backend: Backend = RayBackend(args.address, args.max_parallel, threads)
    else:
        backend = LocalBackend(args.max_parallel or max(1, (os.cpu_count() or 1) // threads))
    outcome = run_sweep(sweep, study, backend)
    if sweep.evaluate and (outcome.trained or not (study / "transfer.csv").exists()):
        paths = evaluate_transfer(sweep, study, workers=backend.capacity)
        if paths:
            print(f"wrote {paths[0]} and {paths[1]}", file=sys.stderr)
    print(f"wrote {study / 'summary.csv'} ({outcome.done} done, {outcome.failed} failed); "
          f"ncap-report {study} draws it", file=sys.stderr)
    return 1 if outcome.failed else 0


def ncap_sweep() -> None:
    sys.exit(run_cli(sweep_main))
