"""A circuit file's neuron classes and groups, read into spec objects: the sections that synapses refer to."""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from typing import Any

from ..plumbing import Location, did_you_mean
from ..reader import Reader
from ..values import got, is_count, is_number
from .errors import CircuitError
from .source import line_of
from .spec import ACTIVATIONS, ROLES, SIDES, SIGNS, SOURCES, Circuit, Group, NeuronClass, Source

_NEURON_KEYS = ("role", "per", "activation", "bias", "tau", "rest", "source", "signal", "period", "phase", "module", "side",
                "label", "doc", "cells")
_CELL = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.'-]*$")
_GROUP_KEYS = ("sign", "init", "init_range", "doc", "rule")


class CircuitFields(Reader[CircuitError]):
    """The reader of a circuit file: located errors are CircuitErrors; values the sections share (counts, cells)."""

    def __init__(self, file: str | None):
        super().__init__(file, CircuitError)

    def count(self, data: Mapping[str, Any], key: str, path: str, constants: dict[str, int]) -> int | str:
        """A positive integer, or the name of a constant that gives one."""
        value = data[key]
        if isinstance(value, str):
            return self.ref(data, key, path, constants, "constant")
        if not is_count(value) or value < 1:
            raise self.field_error(data, key, path, f"expected a positive integer or a constant's name, got {got(value)}")
        return value

    def cell_name(self, container: Any, key: Any, path: str, value: Any = None) -> str:
        """A cell's name (`container[key]`, or the key itself): as connectome data spells them, AVAL, DB1, VD13."""
        cell = key if value is None else value
        if not isinstance(cell, str) or not _CELL.match(cell):
            raise self.error(container, key, path, f"'{cell}' is not a valid cell name", "use letters, digits and _ . ' -")
        return cell


class NeuronSections(CircuitFields):
    """The `neurons:` and `groups:` sections."""

    def neurons(
        self, data: Any, top: Any, modules: list[str], constants: dict[str, int], base: Circuit, groups: Mapping[str, Group]
    ) -> dict[str, NeuronClass]:
        """The file's neuron classes (an extending file's may be none)."""
        if not isinstance(data, Mapping) or not (data or base.neurons):
            raise self.error(top, "neurons", "neurons", "expected a non-empty mapping of neuron class name: fields")
        out: dict[str, NeuronClass] = {}
        for key, body in data.items():
            path = f"neurons.{key}"
            self.name(data, key, path)
            body = self.fields(body, path, _NEURON_KEYS, ("role",), at=(data, key))
            out[key] = self.neuron(key, body, path, modules, constants, groups, line_of(data, key))
        return out

    def neuron(self, key: str, body: Mapping[str, Any], path: str, modules: list[str], constants: dict[str, int],
               groups: Mapping[str, Group], line: int | None) -> NeuronClass:
        """The neuron class `key` from its YAML `body`."""
        role = self.choice(body, "role", path, ROLES)
        per_joint = self.choice(body, "per", path, ("joint", "single"), default="single") == "joint"
        source = self.role_fields(body, path, role, constants, per_joint)
        default_activation = {"input": "identity", "hidden": "graded", "output": "identity"}[role]
        activation = self.choice(body, "activation", path, ACTIVATIONS, default=default_activation)
        bias = self.number(body, "bias", path, finite=True, default=0.0)
        tau, rest = self.time_constant(body, path, groups)
        return NeuronClass(
            name=key,
            role=role,
            per_joint=per_joint,
            activation=activation,
            bias=bias,
            source=source,
            module=self.ref(body, "module", path, modules, "module") if "module" in body else None,
            side=self.choice(body, "side", path, SIDES, default=None),
            label=self.text(body, "label", path) or None,
            doc=self.text(body, "doc", path),
            tau=tau,
            rest=rest,
            cells=self.cells(body, path, per_joint, role) if "cells" in body else (),
            at=Location(self.file, line, path),
        )

    def role_fields(self, body: Mapping[str, Any], path: str, role: str, constants: dict[str, int],
                    per_joint: bool) -> Source | None:
        """An input's source (and none of a computing neuron's fields); a computing neuron has no source fields."""
        if role != "input":
            for forbidden in ("source", "signal", "period", "phase"):
                if forbidden in body:
                    raise self.field_error(body, forbidden, path, f"only inputs take '{forbidden}'", "set role: input")
            return None
        for forbidden in ("activation", "bias", "tau", "rest"):
            if forbidden in body:
                raise self.field_error(body, forbidden, path, f"an input neuron takes no '{forbidden}'",
                                       "its value is its source")
        if "source" not in body:
            raise self.error(body, None, path, "missing required field 'source' for an input", did_you_mean("", SOURCES))
        return self.source(body, path, constants, per_joint)

    def cells(self, body: Mapping[str, Any], path: str, per_joint: bool, role: str) -> tuple[tuple[str, float | None], ...]:
        """A class's cells from data: a mapping of cell: body position in [0, 1] (per joint), else a list of cells."""
        key = f"{path}.cells"
        raw = body["cells"]
        if role == "input":
            raise self.error(body, "cells", key, "an input neuron has no cells", "its value is its source")
        if per_joint:
            if not isinstance(raw, Mapping) or not raw:
                raise self.error(body, "cells", key, f"expected a mapping of cell name: body position in [0, 1], got {got(raw)}",
                                 "a per-joint class bins its cells to joints by position, head (0) to tail (1)")
            for cell in raw:
                self.cell_name(raw, cell, key)
                self.number(raw, cell, key, at_least=0, at_most=1, finite=True, expected="a body position in [0, 1]")
            return tuple((cell, float(position)) for cell, position in raw.items())
        if not isinstance(raw, list) or not raw:
            raise self.error(body, "cells", key, f"expected a non-empty list of cell names, got {got(raw)}",
                             "a single class has one unit per cell; give positions ({cell: position}) only with per: joint")
        seen: set[str] = set()
        for k, cell in enumerate(raw):
            self.cell_name(raw, k, key, cell)
            if cell in seen:
                raise self.error(raw, k, f"{key}[{k}]", f"cell '{cell}' is listed twice")
            seen.add(cell)
        return tuple((cell, None) for cell in raw)

    def check_cells(self, neurons: Mapping[str, NeuronClass], data: Any) -> None:
        """A cell is one unit, so it belongs to one class."""
        owner: dict[str, str] = {}
        for cls in neurons.values():
            for cell, _ in cls.cells:
                if cell in owner:
                    raise self.error(data, cls.name, f"neurons.{cls.name}.cells",
                                     f"cell '{cell}' is in class '{owner[cell]}' and '{cls.name}'", "a cell belongs to one class")
                owner[cell] = cls.name

    def time_constant(self, body: Mapping[str, Any], path: str, groups: Mapping[str, Group]) -> tuple[float | str | None, float]:
        """A stateful neuron's tau (seconds, or a positive group) and resting level; (None, 0) for a memoryless one."""
        if "tau" not in body:
            if "rest" in body:
                raise self.field_error(body, "rest", path, "only a stateful neuron takes 'rest'", "give it a time constant tau")
            return None, 0.0
        if "bias" in body:
            raise self.field_error(body, "bias", path, "a stateful neuron takes no 'bias'", "its resting level is 'rest'")
        raw = body["tau"]
        if isinstance(raw, str):
            tau: float | str = self.ref(body, "tau", path, groups, "group")
            if groups[raw].sign != "positive":
                raise self.field_error(body, "tau", path, f"group '{raw}' is {groups[raw].sign}; a time constant's group "
                                       "must be positive", "declare it with sign: positive")
        else:
            tau = self.number(body, "tau", path, above=0, finite=True,
                              expected="a positive time constant in seconds or a positive group's name")
        return tau, self.number(body, "rest", path, finite=True, default=0.0)

    def source(self, body: Mapping[str, Any], path: str, constants: dict[str, int], per_joint: bool) -> Source:
        """An input neuron's source: a joint angle, an oscillator (period, phase) or a control signal."""
        kind = self.choice(body, "source", path, SOURCES)
        allowed = {"joint_angle": (), "oscillator": ("period", "phase"), "control": ("signal",)}[kind]
        for key in ("signal", "period", "phase"):
            if key in body and key not in allowed:
                raise self.field_error(body, key, path, f"a '{kind}' source takes no '{key}'")
        if kind == "joint_angle":
            if not per_joint:
                raise self.field_error(body, "source", path, "a joint_angle input must be per joint", "add per: joint")
            return Source(kind)
        if per_joint:
            raise self.field_error(body, "per", path, f"a '{kind}' input is a single neuron", "remove per: joint")
        if kind == "oscillator":
            for key in ("period", "phase"):
                if key not in body:
                    raise self.error(body, None, path, f"missing required field '{key}' for an oscillator")
            period = self.count(body, "period", path, constants)
            if isinstance(period, int) and period < 2:
                raise self.field_error(body, "period", path, "an oscillator period must be at least 2 steps")
            return Source(kind, period=period, phase=self.choice(body, "phase", path, SIDES))
        signal = self.text(body, "signal", path) or path.rsplit(".", 1)[-1]
        return Source(kind, signal=signal)

    def groups(self, data: Any, top: Any) -> dict[str, Group]:
        """The `groups` section: each group's sign and initial value or range."""
        if not isinstance(data, Mapping):
            raise self.error(top, "groups", "groups", "expected a mapping of group name: {sign, init, init_range}")
        out: dict[str, Group] = {}
        for key, body in data.items():
            path = f"groups.{key}"
            self.name(data, key, path)
            body = self.fields(body, path, _GROUP_KEYS, ("sign",), at=(data, key))
            sign = self.choice(body, "sign", path, SIGNS)
            init = self.number(body, "init", path, finite=True, default=None)
            if init is not None and not sign_allows(sign, init):
                raise self.field_error(body, "init", path, f"init {init:g} contradicts sign '{sign}'")
            init_range = None
            if "init_range" in body:
                pair = self.value(body, "init_range", path, _is_range, "finite [low, high] with low <= high")
                init_range = (float(pair[0]), float(pair[1]))
                if not (sign_allows(sign, init_range[0]) and sign_allows(sign, init_range[1])):
                    raise self.field_error(body, "init_range", path, f"range {list(init_range)} contradicts sign '{sign}'")
            out[key] = Group(key, sign, init, init_range, self.text(body, "doc", path), self.text(body, "rule", path),
                             at=Location(self.file, line_of(data, key), path))
        return out


def sign_allows(sign: str, value: float) -> bool:
    """Whether a value of this sign may be `value` (a weight, an init)."""
    return sign == "unsigned" or (sign in ("excitatory", "positive") and value >= 0) or (sign == "inhibitory" and value <= 0)


def _is_range(value: Any) -> bool:
    """A [low, high] of finite numbers, low <= high: an init range a uniform draw can take."""
    return (isinstance(value, list) and len(value) == 2 and all(is_number(x) and math.isfinite(x) for x in value)
            and value[0] <= value[1])
