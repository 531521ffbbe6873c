"""A sweep file, read, validated and expanded into its runs before anything runs.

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

import dataclasses
import functools
import hashlib
import itertools
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ncap_graph.language.source import LocatedDict, line_of, load_located, read_source
from ncap_graph.plumbing import LocatedError, Location, did_you_mean
from ncap_graph.reader import TAKES, Reader
from ncap_graph.values import is_count, is_int, is_number

from ..envs import EnvSpec
from ..errors import ConfigError
from ..policies import CircuitActor, load_circuit_model
from ..trainer import COMPILE_OPTIONS, RunConfig

TOP_KEYS = ("name", "description", "base", "grid", "cases", "seeds", "skip_invalid", "summary", "evaluate")
RUN_KEYS = tuple(f.name for f in dataclasses.fields(RunConfig) if f.name != "seed")
NESTED = ("compile", "env", "algo_config")  # settings that hold settings: compile.init, env.links, algo_config.sigma
EVALUATE_KEYS = ("links", "viscosity", "density", "episodes")

__all__ = ["PlannedRun", "Sweep", "config_hash", "load_sweep"]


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
    """One run of the sweep: its config, the case it belongs to, its axis values and its group's label.

    Attributes:
        config: The run's complete config, seed included.
        case: The case's name; '' without cases.
        values: Column -> value, for every axis column of the sweep ('' where the run has none).
        label: The group its seeds form: the case and the settings that vary within cases.

    Examples:
        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep.file import load_sweep
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "demo.yaml"
        >>> _ = path.write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 1000},
        ...                                     "grid": {"compile.init": ["constant", "uniform"]}, "seeds": 2}))
        >>> sweep = load_sweep(path)
        >>> run = sweep.runs[1]
        >>> run.label, run.values, run.config.seed, run.config.compile
        ('uniform', {'compile.init': 'uniform'}, 0, {'init': 'uniform', 'seed': 0})
        >>> run.key == config_hash(run.config)  # its directory's name
        True
        >>> folder.cleanup()
    """

    config: RunConfig
    case: str
    values: dict[str, str]  # column -> value, for every axis column of the sweep ('' where the run has none)
    label: str = ""  # case and the settings that vary within cases: the group its seeds form

    @functools.cached_property
    def key(self) -> str:
        """The run's directory name: the hash of its complete config."""
        return config_hash(self.config)


@dataclass(frozen=True)
class Sweep:
    """A sweep file, expanded: every run it plans, and what summary.csv reports.

    Attributes:
        name: The study's name.
        file: The sweep file.
        description: Free text from the file.
        runs: The planned runs, seeds included.
        columns: summary.csv's axis columns: 'case' (when there are cases), then each axis key.
        budgets: The steps at which summary.csv reports the test score.
        threshold: summary.csv reports the steps to reach this test score.
        evaluate: A transfer evaluation after training (links, viscosity, density, episodes), or None.
        skipped: The invalid combinations left out (only with skip_invalid: true).

    Examples:
        >>> import pathlib, tempfile, yaml
        >>> from rl.sweep.file import load_sweep
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "demo.yaml"
        >>> _ = path.write_text(yaml.safe_dump({"name": "demo", "base": {"circuit": "swimmer", "steps": 1000},
        ...                                     "grid": {"compile.init": ["constant", "uniform"]}, "seeds": 2}))
        >>> sweep = load_sweep(path)
        >>> sweep.name, sweep.columns, sweep.budgets, sweep.threshold, sweep.evaluate
        ('demo', ('compile.init',), (100, 500), 850.0, None)
        >>> [(run.label, run.config.seed) for run in sweep.runs]  # seed-major: the first results cover every group
        [('constant', 0), ('uniform', 0), ('constant', 1), ('uniform', 1)]
        >>> folder.cleanup()
    """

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
    """A stable name for a run: the hash of its complete config (every default written out).

    Args:
        config: The run's config.

    Returns:
        12 hex digits of the SHA-256 of its config as sorted JSON.

    Examples:
        >>> from rl.trainer import RunConfig
        >>> from rl.sweep.file import config_hash
        >>> config = RunConfig(circuit="swimmer", steps=1000)
        >>> len(config_hash(config)), config_hash(config) == config_hash(RunConfig.from_dict(config.to_dict()))
        (12, True)
        >>> config_hash(config) == config_hash(RunConfig(circuit="swimmer", steps=1000, seed=1))
        False
    """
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


class _Reader(Reader[ConfigError]):
    """Reads a sweep file into a Sweep, every mistake a located error, before anything runs."""

    def __init__(self, file: str):
        super().__init__(file, ConfigError, TAKES)

    @staticmethod
    def check_key(key: str, where: Location) -> None:
        """A dotted key that names a run setting: algo, compile.weight_sharing, env.links, algo_config.sigma."""
        head, _, rest = key.partition(".")
        name = rest.split(".")[0]
        if head == "seed":
            raise ConfigError(where, "seeds are set by 'seeds:'", "e.g. seeds: 3, or seeds: [0, 1, 2]")
        if head not in RUN_KEYS:
            raise ConfigError(where, f"unknown run setting '{head}'", did_you_mean(head, RUN_KEYS))
        if rest and head not in NESTED:
            raise ConfigError(where, f"'{head}' is a single setting; it has no '{rest}'")
        fields = [f.name for f in dataclasses.fields(EnvSpec)]
        if head == "env" and name and name not in fields:
            raise ConfigError(where, f"unknown environment setting '{name}'", did_you_mean(name, fields))
        if head == "compile" and name and name not in COMPILE_OPTIONS:
            raise ConfigError(where, f"unknown compile option '{name}'", did_you_mean(name, COMPILE_OPTIONS))

    def check_setting(self, setting: Setting) -> None:
        """A known key, with a value of the right shape where the sweep can tell (the run's own checks do the rest)."""
        self.check_key(setting.key, setting.where)
        head, _, rest = setting.key.partition(".")
        if head in NESTED and not rest and not isinstance(setting.value, Mapping):
            raise ConfigError(setting.where, f"{head} takes a mapping of settings, got {setting.value!r}",
                               f"e.g. {head}.NAME: VALUE")

    def settings(self, value: Any, key: str, path: str, container: Any, name: Any) -> tuple[Setting, ...]:
        settings = tuple(_leaves(value, key, path, self.file, container, name))
        for setting in settings:
            self.check_setting(setting)
        return settings

    def grid(self, container: Any, key: str, path: str) -> dict[str, Axis]:
        """The axes at `container[key]`, the field `key` of the entry at `path`."""
        axes, at = {}, f"{path}.{key}" if path else key
        value = self.mapping(container, key, path)
        for name, values in value.items():
            where = f"{at}.{name}"
            self.check_key(name, Location(self.file, line_of(value, name), where))
            if not isinstance(values, list) or not values:
                raise self.error(value, name, where, "an axis takes a non-empty list of values", f"e.g. {name}: [a, b]")
            axes[name] = Axis(name, tuple(self.settings(v, name, f"{where}[{i}]", values, i) for i, v in enumerate(values)))
        return axes

    def cases(self, top: Mapping[str, Any]) -> list[Case]:
        value = top.get("cases")
        if value is None:
            return [Case("", (), {}, Location(self.file, line_of(top, "grid") or line_of(top), "grid"))]
        if not isinstance(value, list) or not value:
            raise self.error(top, "cases", "cases", "cases takes a non-empty list of partial run configs")
        cases, names = [], {}
        for i in range(len(value)):
            path = f"cases[{i}]"
            data = self.mapping(value, i, "cases")
            fixed = tuple(s for key, v in data.items() if key not in ("name", "grid")
                          for s in self.settings(v, key, f"{path}.{key}", data, key))
            name = str(data.get("name") or ", ".join(f"{s.key}={s.value}" for s in fixed) or f"case{i}")
            if name in names:
                raise self.error(data, "name", f"{path}.name", f"case name '{name}' is used twice",
                                 f"first used by cases[{names[name]}]")
            names[name] = i
            cases.append(Case(name, fixed, self.grid(data, "grid", path), Location(self.file, line_of(value, i), path)))
        return cases

    def seeds(self, top: Mapping[str, Any]) -> list[int]:
        if top.get("seeds") is None:
            return [0]
        value = self.value(top, "seeds", "", lambda v: (is_count(v) and v > 0) or (
            isinstance(v, list) and v and all(is_count(s) for s in v) and len(set(v)) == len(v)),
            "a count or a list of distinct seeds", "e.g. seeds: 3, or seeds: [0, 1, 2]")
        return list(value) if isinstance(value, list) else list(range(value))

    def summary(self, top: Mapping[str, Any], base: RunConfig) -> tuple[tuple[int, ...], float]:
        data = self.mapping(top, "summary", "")
        self.unknown(data, "summary", ("budgets", "threshold"), "unknown summary option '{key}'")
        budgets = self.value(data, "budgets", "summary", lambda v: isinstance(v, list) and all(
            is_number(b) and b > 0 for b in v), "a list of step counts", default=[base.steps // 10, base.steps // 2])
        threshold = self.number(data, "threshold", "summary", expected="a score",
                                default=0.85 * base.env_spec.max_steps)  # the reward is at most 1 per step
        return tuple(sorted({int(b) for b in budgets})), float(threshold)

    def evaluate(self, top: Mapping[str, Any]) -> dict[str, Any] | None:
        if top.get("evaluate") is None:
            return None
        data = self.mapping(top, "evaluate", "")
        self.unknown(data, "evaluate", EVALUATE_KEYS, "unknown evaluate option '{key}'")
        for key in ("links", "viscosity"):
            if not isinstance(data.get(key), list) or not data[key]:
                raise self.error(data, key if key in data else None, f"evaluate.{key}", f"evaluate needs a list of {key} values")
        episodes = data.get("episodes", 5)
        if not is_int(episodes) or episodes < 1:
            raise self.field_error(data, "episodes", "evaluate", f"episodes must be a positive integer, got {episodes!r}")
        try:
            import rl.transfer  # noqa: F401
        except ImportError as exc:
            raise self.error(top, "evaluate", "evaluate", f"the transfer evaluation needs rl.transfer ({exc})") from None
        return {"links": list(data["links"]), "viscosity": list(data["viscosity"]), "density": _plain(data.get("density")),
                "episodes": episodes}


def load_sweep(path: str | Path) -> Sweep:
    r"""Read, expand and validate a sweep file: every run's config, checked as a run would check it.

    Args:
        path: A sweep YAML file (`base:`, `grid:` and/or `cases:`, `seeds:`; see sweeps/).

    Returns:
        The sweep, every planned run's config complete.

    Raises:
        ConfigError: The file is unreadable or invalid, or a run it plans would be (located at its key).

    Examples:
        >>> import tempfile, pathlib
        >>> from rl.sweep.file import load_sweep
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "demo.yaml"
        >>> _ = path.write_text("name: demo\nbase: {circuit: swimmer, steps: 1000}\ngrid: {algo: [es, cmaes]}\nseeds: [0, 1]\n")
        >>> sweep = load_sweep(path)
        >>> sweep.columns, [run.config.algo for run in sweep.runs]
        (('algo',), ['es', 'cmaes', 'es', 'cmaes'])
        >>> _ = path.write_text("name: demo\nbase: {circuit: swimmer, stepz: 1000}\n")
        >>> load_sweep(path)
        Traceback (most recent call last):
        rl.errors.ConfigError: .../demo.yaml:2: base.stepz: unknown run setting 'stepz' (did you mean 'steps'?)
        >>> folder.cleanup()
    """
    path = Path(path)
    text = read_source(path, "sweep file")
    file = str(path)
    reader = _Reader(file)
    top = load_located(text, file)
    if not isinstance(top, LocatedDict):
        raise ConfigError(Location(file, 1), "a sweep file is a mapping", "with base:, grid: and/or cases:, seeds:")
    for key in top:
        if key not in TOP_KEYS and key in RUN_KEYS:
            raise reader.error(top, key, key, f"unknown sweep field '{key}'", f"run settings go under base: (base.{key})")
    reader.unknown(top, "", TOP_KEYS, "unknown sweep field '{key}'")
    base = reader.settings(reader.mapping(top, "base", ""), "", "base", top, "base")
    grid = reader.grid(top, "grid", "")
    cases = reader.cases(top)
    seeds = reader.seeds(top)
    skip_invalid = reader.boolean(top, "skip_invalid", "", default=False)
    runs, skipped = _expand(base, grid, cases, seeds, skip_invalid)
    if not runs:
        raise ConfigError(Location(file, line_of(top)), "every combination of this sweep is invalid", "; ".join(skipped[:3]))
    budgets, threshold = reader.summary(top, runs[0].config)
    columns = (["case"] if top.get("cases") is not None else []) + list(dict.fromkeys(
        [*grid, *(key for case in cases for key in [*case.grid, *(s.key for s in case.fixed)])]))
    planned = _with_labels([dataclasses.replace(r, values={c: _column(r, c) for c in columns}) for r in runs], columns)
    description = top.get("description") or ""
    return Sweep(str(top.get("name") or path.stem), file, str(description).strip(), tuple(planned), tuple(columns),
                 budgets, threshold, reader.evaluate(top), tuple(skipped))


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
                except LocatedError as error:
                    if not skip_invalid:
                        raise
                    skipped.append(str(error))
                    continue
                run = PlannedRun(config, case.name, point_values)
                if run.key in seen:
                    other = seen[run.key]
                    raise ConfigError(case.where, f"this gives the same run as case '{other.case}' "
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
    except LocatedError as error:
        message = f"{error.message} (in the run {context})" if context else error.message
        raise ConfigError(_source(settings, error.location.key, case), message, error.hint) from None
    except (TypeError, ValueError) as error:
        raise ConfigError(case.where, f"{error} (in the run {context})" if context else str(error)) from None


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
    except LocatedError as error:
        option = error.location.key
        where = _source(settings, f"compile.{option}" if option in COMPILE_OPTIONS else "circuit", case)
        context = _context(case, point)
        message = f"the circuit does not compile: {error}" + (f" (in the run {context})" if context else "")
        raise ConfigError(where, message) from None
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
