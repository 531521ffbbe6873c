"""Load and validate circuit files: every mistake is reported with file, line, key and a hint.

A file may `extends: BASE.yaml` (a path relative to it): the base is loaded and validated on its own,
then the file's constants, modules, neurons and groups are added to the base's, an entry with a base
entry's name replacing it (a control input becomes a unit driven by a controller; a module is switched
on by default), and its synapses are appended. The result is one flat circuit.
"""

from __future__ import annotations

import dataclasses
import re
import warnings
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from ..plumbing import Location, did_you_mean
from .errors import CircuitError, CircuitWarning
from .source import line_of, load_located, read_source
from .spec import (
    ACTIVATIONS,
    MAPS,
    METHODS,
    ROLES,
    SIDES,
    SIGNS,
    SOURCES,
    SYNAPSE_KINDS,
    SYNAPSE_SIGNS,
    Circuit,
    Group,
    IndexMap,
    Integration,
    Module,
    NeuronClass,
    Source,
    Synapse,
)

_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_TOP_KEYS = ("name", "extends", "description", "reference", "constants", "integration", "modules", "neurons", "groups",
             "synapses")
_NEURON_KEYS = ("role", "per", "activation", "bias", "tau", "rest", "source", "signal", "period", "phase", "module", "side",
                "label", "doc", "cells")
_CELL = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.'-]*$")
_GROUP_KEYS = ("sign", "init", "init_range", "doc")
_MODULE_KEYS = ("default", "doc")
_INTEGRATION_KEYS = ("timestep", "substeps", "method")
_SYNAPSE_KEYS = ("from", "to", "kind", "map", "group", "weight", "scale", "sign", "delay", "module", "note")


# The project's connectomes/: a link to it in a checkout, a copy in an installed wheel.
SHIPPED = (Path(__file__).resolve().parent.parent / "connectomes").resolve()


def shipped_circuits() -> list[str]:
    """The names of the circuits that come with the package (connectomes/*.yaml)."""
    return sorted(path.stem for path in SHIPPED.glob("*.yaml"))


def circuit_path(source: str | Path) -> Path:
    """The file a circuit names: `source` where it is one; else, for a name (`swimmer_fast`, `swimmer_fast.yaml`)
    or a relative `connectomes/NAME.yaml` (the default circuit, from another directory), the shipped circuit."""
    path = Path(source)
    if path.exists() or path.is_absolute() or str(path.parent) not in (".", "connectomes"):
        return path
    shipped = SHIPPED / (path.name if path.suffix else f"{path.name}.yaml")
    return shipped if shipped.is_file() else path


def load_circuit(path: str | Path) -> Circuit:
    """Read and validate a circuit YAML file, or a shipped circuit by name (see `circuit_path`)."""
    found = circuit_path(path)
    if not found.exists():
        raise CircuitError(Location(str(path)), "cannot read the circuit file: No such file or directory",
                           f"give a path, or a shipped circuit by name: {', '.join(shipped_circuits())}")
    return load_circuit_text(read_source(found, "circuit file"), str(found))


def load_circuit_text(text: str, file: str | None = None) -> Circuit:
    return load_circuit_data(load_located(text, file), file)


def load_circuit_data(data: Any, file: str | None = None, extending: tuple[Path, ...] = ()) -> Circuit:
    """Validate parsed YAML (or plain dicts, e.g. from an artifact) into a Circuit.

    `extending` lists the files whose `extends` led here, so a loop of bases is an error, not a hang.
    """
    circuit = _Reader(file, extending).circuit(data)
    _check_instances(circuit)
    return circuit


class _Reader:
    """Turns located YAML data into spec objects, raising located errors."""

    def __init__(self, file: str | None, extending: tuple[Path, ...] = ()):
        self.file = file
        self.extending = extending

    def error(self, container: Any, key: str | int | None, path: str, message: str, hint: str | None = None) -> CircuitError:
        return CircuitError(Location(self.file, line_of(container, key), path), message, hint)

    def field_error(self, data: Any, key: str, path: str, message: str, hint: str | None = None) -> CircuitError:
        """An error about `data[key]`, the field `key` of the entry at `path` (a top-level field's path is its key)."""
        return self.error(data, key, f"{path}.{key}" if path else key, message, hint)

    def fields(
        self, data: Any, path: str, allowed: tuple[str, ...], required: tuple[str, ...] = (), at: tuple[Any, str] | None = None
    ) -> Mapping[str, Any]:
        """`data` checked as a mapping of these fields; `at` is the (container, key) it was read from, whose line
        locates a value that has none of its own (nothing, a number)."""
        if not isinstance(data, Mapping):
            container, key = at or (data, None)
            raise self.error(container, key, path, f"expected a mapping of fields, got {_kind(data)}")
        for key in data:
            if key not in allowed:
                raise self.field_error(data, key, path, f"unknown field '{key}'", did_you_mean(key, allowed))
        for key in required:
            if key not in data:
                raise self.error(data, None, path, f"missing required field '{key}'")
        return data

    def value(self, data: Mapping[str, Any], key: str, path: str, check: Callable[[Any], bool], expected: str) -> Any:
        value = data[key]
        if not check(value):
            raise self.field_error(data, key, path, f"expected {expected}, got {_got(value)}")
        return value

    def choice(self, data: Mapping[str, Any], key: str, path: str, options: tuple[str, ...]) -> str:
        value = data[key]
        if not isinstance(value, str):
            raise self.field_error(data, key, path, f"expected one of {', '.join(options)}, got {_got(value)}")
        if value not in options:
            raise self.field_error(data, key, path, f"'{value}' is not valid here", did_you_mean(value, options))
        return value

    def name(self, container: Any, key: Any, path: str) -> str:
        if not isinstance(key, str) or not _NAME.match(key):
            raise self.error(container, key, path, f"'{key}' is not a valid name", "use letters, digits and _")
        return key

    def text(self, data: Mapping[str, Any], key: str, path: str) -> str:
        if key not in data or data[key] is None:
            return ""
        return str(self.value(data, key, path, lambda v: isinstance(v, str | int | float), "text"))

    def circuit(self, data: Any) -> Circuit:
        extending = isinstance(data, Mapping) and "extends" in data
        top = self.fields(data, "", _TOP_KEYS, () if extending else ("neurons", "synapses"))
        base = self.base(top) if extending else Circuit("", (), ())  # no base: nothing to add to
        name = self.text(top, "name", "") or (Path(self.file).stem if self.file else "circuit")
        constants = dict(base.constants) | dict(self.constants(top.get("constants") or {}, top))
        modules = {m.name: m for m in base.modules} | {m.name: m for m in self.modules(top.get("modules") or {}, top)}
        groups = {g.name: g for g in base.groups} | self.groups(top.get("groups") or {}, top)
        neurons = {n.name: n for n in base.neurons} | self.neurons(top.get("neurons", {}), top, list(modules), constants, base,
                                                                   groups)
        if not any(n.role == "output" for n in neurons.values()):
            hint = "give one class role: output"
            raise self.error(top.get("neurons"), None, "neurons", "the circuit has no output neuron", hint)
        self.check_cells(neurons, top.get("neurons"))
        self.check_base_synapses(base, top, neurons, groups)
        synapses = self.synapses(top.get("synapses", []), top, neurons, groups, list(modules), constants, base)
        circuit = Circuit(
            name=name,
            neurons=tuple(neurons.values()),
            synapses=base.synapses + synapses,
            groups=tuple(groups.values()),
            modules=tuple(modules.values()),
            constants=tuple(constants.items()),
            integration=self.integration(top["integration"], top) if "integration" in top else base.integration,
            description=self.text(top, "description", "").strip(),
            reference=self.text(top, "reference", "").strip(),
            file=self.file,
        )
        self.warn_unused(circuit)
        return circuit

    def base(self, top: Mapping[str, Any]) -> Circuit:
        """The circuit named by `extends`, loaded on its own; its items lose their line numbers, which point into
        another file than the one the merged circuit reports."""
        where = self.file if self.file is not None else "."
        raw = top["extends"]
        if not isinstance(raw, str) or not raw.strip():
            raise self.error(top, "extends", "extends", f"expected a file path, got {_got(raw)}")
        path = (Path(where).parent / raw).resolve()
        chain = (*self.extending, Path(where).resolve())
        if path in chain:
            raise self.error(top, "extends", "extends", f"'{raw}' extends this file again", "the bases form a loop")
        at = Location(self.file, line_of(top, "extends"), "extends")
        text = read_source(path, f"base circuit '{raw}'", at)
        base = load_circuit_data(load_located(text, str(path)), str(path), chain)
        return dataclasses.replace(
            base,
            neurons=tuple(dataclasses.replace(n, line=None) for n in base.neurons),
            groups=tuple(dataclasses.replace(g, line=None) for g in base.groups),
            synapses=tuple(dataclasses.replace(s, line=None) for s in base.synapses),
        )

    def check_base_synapses(self, base: Circuit, top: Mapping[str, Any], neurons: Mapping[str, NeuronClass],
                            groups: Mapping[str, Group]) -> None:
        """The base's synapses must still make sense between the neurons and groups that replaced the base's."""
        for index, syn in enumerate(base.synapses):
            pre, post = neurons[syn.pre], neurons[syn.post]
            what = f"{syn.pre} -> {syn.post} (synapses[{index}] of {base.file})"
            for cls in {pre, post} - set(base.neurons):
                section = top["neurons"]
                if cls is post and post.role == "input":
                    raise self.error(section, cls.name, f"neurons.{cls.name}", f"the base synapse {what} cannot end at an input",
                                     "replace it by a hidden neuron")
                problem = _map_problem(syn.map, pre, post) or (syn.kind == "electrical" and _electrical_problem(pre, post))
                if problem:
                    message = f"the base synapse {what} no longer fits: {problem}"
                    raise self.error(section, cls.name, f"neurons.{cls.name}", message)
            if syn.group is not None and syn.sign is not None and groups[syn.group].sign != syn.sign:
                raise self.error(top["groups"], syn.group, f"groups.{syn.group}",
                                 f"sign '{groups[syn.group].sign}' contradicts the base synapse {what}, declared {syn.sign}")

    def integration(self, data: Any, top: Any) -> Integration:
        if not isinstance(data, Mapping):
            raise self.error(top, "integration", "integration",
                             f"expected a mapping {{timestep, substeps, method}}, got {_kind(data)}")
        body = self.fields(data, "integration", _INTEGRATION_KEYS)
        default = Integration()
        timestep = float(self.value(body, "timestep", "integration", lambda v: _is_number(v) and v > 0,
                                    "a positive number of seconds")) if "timestep" in body else default.timestep
        substeps = self.value(body, "substeps", "integration", lambda v: _is_int(v) and v >= 1,
                              "a positive integer") if "substeps" in body else default.substeps
        method = self.choice(body, "method", "integration", METHODS) if "method" in body else default.method
        return Integration(timestep, substeps, method)

    def constants(self, data: Any, top: Any) -> tuple[tuple[str, int], ...]:
        if not isinstance(data, Mapping):
            raise self.error(top, "constants", "constants", "expected a mapping of name: integer")
        for key in data:
            self.name(data, key, f"constants.{key}")
            self.value(data, key, "constants", _is_count, "a non-negative integer")
        return tuple(data.items())

    def modules(self, data: Any, top: Any) -> tuple[Module, ...]:
        if not isinstance(data, Mapping):
            raise self.error(top, "modules", "modules", "expected a mapping of module name: {default, doc}")
        out = []
        for key, body in data.items():
            path = f"modules.{key}"
            self.name(data, key, path)
            if body is None:
                body = {}
            body = self.fields(body, path, _MODULE_KEYS, at=(data, key))
            default = self.value(body, "default", path, _is_bool, "on or off") if "default" in body else False
            out.append(Module(key, default=default, doc=self.text(body, "doc", path)))
        return tuple(out)

    def ref(self, data: Mapping[str, Any], key: str, path: str, names: Mapping[str, Any] | list[str], what: str) -> str:
        """The name at `data[key]`, checked to be text before it is looked up (a list cannot be, a number never is)."""
        value = data[key]
        if not isinstance(value, str):
            raise self.field_error(data, key, path, f"expected the name of a {what}, got {_got(value)}")
        if value not in names:
            raise self.field_error(data, key, path, f"unknown {what} '{value}'", did_you_mean(value, names))
        return value

    def count(self, data: Mapping[str, Any], key: str, path: str, constants: dict[str, int]) -> int | str:
        value = data[key]
        if isinstance(value, str):
            return self.ref(data, key, path, constants, "constant")
        if not _is_count(value) or value < 1:
            raise self.field_error(data, key, path, f"expected a positive integer or a constant's name, got {_got(value)}")
        return value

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
            role = self.choice(body, "role", path, ROLES)
            per_joint = False
            if "per" in body:
                per_joint = self.choice(body, "per", path, ("joint", "single")) == "joint"
            source = None
            if role == "input":
                for forbidden in ("activation", "bias", "tau", "rest"):
                    if forbidden in body:
                        raise self.error(
                            body,
                            forbidden,
                            f"{path}.{forbidden}",
                            f"an input neuron takes no '{forbidden}'",
                            "its value is its source",
                        )
                if "source" not in body:
                    raise self.error(body, None, path, "missing required field 'source' for an input", did_you_mean("", SOURCES))
                source = self.source(body, path, constants, per_joint)
            else:
                for forbidden in ("source", "signal", "period", "phase"):
                    if forbidden in body:
                        raise self.error(
                            body, forbidden, f"{path}.{forbidden}", f"only inputs take '{forbidden}'", "set role: input"
                        )
            default_activation = {"input": "identity", "hidden": "graded", "output": "identity"}[role]
            activation = self.choice(body, "activation", path, ACTIVATIONS) if "activation" in body else default_activation
            bias = float(self.value(body, "bias", path, _is_number, "a number")) if "bias" in body else 0.0
            tau, rest = self.time_constant(body, path, groups)
            module = self.ref(body, "module", path, modules, "module") if "module" in body else None
            side = self.choice(body, "side", path, SIDES) if "side" in body else None
            out[key] = NeuronClass(
                name=key,
                role=role,
                per_joint=per_joint,
                activation=activation,
                bias=bias,
                source=source,
                module=module,
                side=side,
                label=self.text(body, "label", path) or None,
                doc=self.text(body, "doc", path),
                tau=tau,
                rest=rest,
                cells=self.cells(body, path, per_joint, role) if "cells" in body else (),
                line=line_of(data, key),
            )
        return out

    def cells(self, body: Mapping[str, Any], path: str, per_joint: bool, role: str) -> tuple[tuple[str, float | None], ...]:
        """A class's cells from data: a mapping of cell: body position in [0, 1] (per joint), else a list of cells."""
        key = f"{path}.cells"
        raw = body["cells"]
        if role == "input":
            raise self.error(body, "cells", key, "an input neuron has no cells", "its value is its source")
        if per_joint:
            if not isinstance(raw, Mapping) or not raw:
                raise self.error(body, "cells", key, f"expected a mapping of cell name: body position in [0, 1], got {_got(raw)}",
                                 "a per-joint class bins its cells to joints by position, head (0) to tail (1)")
            out = []
            for cell, position in raw.items():
                self.cell_name(raw, cell, key)
                if not _is_number(position) or not 0 <= position <= 1:
                    raise self.error(raw, cell, f"{key}.{cell}", f"expected a body position in [0, 1], got {_got(position)}")
                out.append((cell, float(position)))
            return tuple(out)
        if not isinstance(raw, list) or not raw:
            raise self.error(body, "cells", key, f"expected a non-empty list of cell names, got {_got(raw)}",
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

    def cell_name(self, container: Any, key: Any, path: str, value: Any = None) -> str:
        cell = key if value is None else value
        if not isinstance(cell, str) or not _CELL.match(cell):
            raise self.error(container, key, path, f"'{cell}' is not a valid cell name", "use letters, digits and _ . ' -")
        return cell

    def time_constant(self, body: Mapping[str, Any], path: str, groups: Mapping[str, Group]) -> tuple[float | str | None, float]:
        """A stateful neuron's tau (seconds, or a positive group) and resting level; (None, 0) for a memoryless one."""
        if "tau" not in body:
            if "rest" in body:
                raise self.error(body, "rest", f"{path}.rest", "only a stateful neuron takes 'rest'",
                                 "give it a time constant tau")
            return None, 0.0
        if "bias" in body:
            raise self.error(body, "bias", f"{path}.bias", "a stateful neuron takes no 'bias'", "its resting level is 'rest'")
        raw = body["tau"]
        if isinstance(raw, str):
            tau: float | str = self.ref(body, "tau", path, groups, "group")
            if groups[raw].sign != "positive":
                raise self.error(body, "tau", f"{path}.tau", f"group '{raw}' is {groups[raw].sign}; a time constant's group "
                                 "must be positive", "declare it with sign: positive")
        else:
            tau = float(self.value(body, "tau", path, lambda v: _is_number(v) and v > 0,
                                   "a positive time constant in seconds or a positive group's name"))
        rest = float(self.value(body, "rest", path, _is_number, "a number")) if "rest" in body else 0.0
        return tau, rest

    def source(self, body: Mapping[str, Any], path: str, constants: dict[str, int], per_joint: bool) -> Source:
        kind = self.choice(body, "source", path, SOURCES)
        allowed = {"joint_angle": (), "oscillator": ("period", "phase"), "control": ("signal",)}[kind]
        for key in ("signal", "period", "phase"):
            if key in body and key not in allowed:
                raise self.error(body, key, f"{path}.{key}", f"a '{kind}' source takes no '{key}'")
        if kind == "joint_angle":
            if not per_joint:
                raise self.error(body, "source", f"{path}.source", "a joint_angle input must be per joint", "add per: joint")
            return Source(kind)
        if per_joint:
            raise self.error(body, "per", f"{path}.per", f"a '{kind}' input is a single neuron", "remove per: joint")
        if kind == "oscillator":
            for key in ("period", "phase"):
                if key not in body:
                    raise self.error(body, None, path, f"missing required field '{key}' for an oscillator")
            period = self.count(body, "period", path, constants)
            if isinstance(period, int) and period < 2:
                raise self.error(body, "period", f"{path}.period", "an oscillator period must be at least 2 steps")
            return Source(kind, period=period, phase=self.choice(body, "phase", path, SIDES))
        signal = self.text(body, "signal", path) or path.rsplit(".", 1)[-1]
        return Source(kind, signal=signal)

    def groups(self, data: Any, top: Any) -> dict[str, Group]:
        if not isinstance(data, Mapping):
            raise self.error(top, "groups", "groups", "expected a mapping of group name: {sign, init, init_range}")
        out: dict[str, Group] = {}
        for key, body in data.items():
            path = f"groups.{key}"
            self.name(data, key, path)
            body = self.fields(body, path, _GROUP_KEYS, ("sign",), at=(data, key))
            sign = self.choice(body, "sign", path, SIGNS)
            init = None
            if "init" in body:
                init = float(self.value(body, "init", path, _is_number, "a number"))
                if not _sign_allows(sign, init):
                    raise self.error(body, "init", f"{path}.init", f"init {init:g} contradicts sign '{sign}'")
            init_range = None
            if "init_range" in body:
                pair = self.value(
                    body,
                    "init_range",
                    path,
                    lambda v: isinstance(v, list) and len(v) == 2 and all(_is_number(x) for x in v) and v[0] <= v[1],
                    "[low, high] with low <= high",
                )
                init_range = (float(pair[0]), float(pair[1]))
                if not (_sign_allows(sign, init_range[0]) and _sign_allows(sign, init_range[1])):
                    raise self.error(
                        body, "init_range", f"{path}.init_range", f"range {list(init_range)} contradicts sign '{sign}'"
                    )
            out[key] = Group(key, sign, init, init_range, self.text(body, "doc", path), line=line_of(data, key))
        return out

    def synapses(
        self,
        data: Any,
        top: Any,
        neurons: dict[str, NeuronClass],
        groups: dict[str, Group],
        modules: list[str],
        constants: dict[str, int],
        base: Circuit,
    ) -> tuple[Synapse, ...]:
        """The file's synapses (an extending file's may be none); a repeat of a base synapse is a duplicate."""
        if not isinstance(data, list) or not (data or base.synapses):
            raise self.error(top, "synapses", "synapses", "expected a non-empty list of synapses")
        out: list[Synapse] = []
        seen: dict[tuple[str, str, IndexMap, str], str] = {
            (syn.pre, syn.post, syn.map, syn.kind): f"synapses[{k}] of {base.file}" for k, syn in enumerate(base.synapses)
        }
        for index, body in enumerate(data):
            path = f"synapses[{index}]"
            if not isinstance(body, Mapping):
                raise self.error(data, index, path, f"expected a mapping {{from, to, ...}}, got {_kind(body)}")
            body = self.fields(body, path, _SYNAPSE_KEYS, ("from", "to"))
            pre = neurons[self.ref(body, "from", path, neurons, "neuron class")]
            post = neurons[self.ref(body, "to", path, neurons, "neuron class")]
            if post.role == "input":
                raise self.error(body, "to", f"{path}.to", f"'{post.name}' is an input; nothing may synapse onto it")
            kind = self.choice(body, "kind", path, SYNAPSE_KINDS) if "kind" in body else "chemical"
            index_map = self.index_map(body, path, pre, post, constants)
            if ("group" in body) == ("weight" in body):
                raise self.error(body, None, path, "a synapse needs exactly one of 'group' (learnable) or 'weight' (fixed)")
            group = self.ref(body, "group", path, groups, "group") if "group" in body else None
            weight = float(self.value(body, "weight", path, _is_number, "a number")) if "weight" in body else None
            delay = self.value(body, "delay", path, _is_count, "a non-negative number of control steps") if "delay" in body else 0
            scale = float(self.value(body, "scale", path, lambda v: _is_number(v) and v > 0, "a positive number")) \
                if "scale" in body else 1.0
            sign = self.choice(body, "sign", path, SYNAPSE_SIGNS) if "sign" in body else None
            if kind == "electrical":
                self.check_electrical(body, path, pre, post, group and groups[group], weight)
                if index_map.normalize:
                    raise self.error(body["map"], "normalize", f"{path}.map.normalize", "normalize applies to chemical "
                                     "synapses", "a gap junction's conductance is symmetric: give its counts as they are")
                listed = {(a, b) for a, b, _ in index_map.contacts}
                for a, b, _ in index_map.contacts:
                    if a == b:
                        raise self.error(body, "map", f"{path}.map", f"the gap junction couples cell '{a}' to itself")
                    if (b, a) in listed:
                        raise self.error(body, "map", f"{path}.map", f"gap junction {a} -- {b} is listed both ways",
                                         "a gap junction is symmetric: list each pair once")
            if sign is not None and weight is not None and not _sign_allows(sign, weight):
                raise self.error(
                    body, "weight", f"{path}.weight", f"fixed weight {weight:g} contradicts the declared sign '{sign}'"
                )
            if kind == "chemical" and group is not None and groups[group].sign == "positive":
                raise self.error(body, "group", f"{path}.group", f"group '{group}' is positive, which only time constants and "
                                 "gap junctions take", "a chemical synapse's group is excitatory, inhibitory or unsigned")
            if sign is not None and group is not None and groups[group].sign != sign:
                raise self.error(
                    body,
                    "sign",
                    f"{path}.sign",
                    f"declared sign '{sign}' contradicts group '{group}', which is {groups[group].sign}",
                )
            module = self.ref(body, "module", path, modules, "module") if "module" in body else None
            synapse = Synapse(
                pre.name,
                post.name,
                index_map,
                group=group,
                weight=weight,
                sign=sign,
                module=module,
                note=self.text(body, "note", path),
                kind=kind,
                delay=delay,
                scale=scale,
                line=line_of(data, index),
            )
            key = (pre.name, post.name, index_map, kind)
            if key in seen:
                raise self.error(data, index, path, f"duplicate synapse {pre.name} -> {post.name}", f"same as {seen[key]}")
            seen[key] = path
            out.append(synapse)
        return tuple(out)

    def check_electrical(self, body: Mapping[str, Any], path: str, pre: NeuronClass, post: NeuronClass, group: Group | None,
                         weight: float | None) -> None:
        """A gap junction couples two stateful neurons' states with a conductance >= 0; it has no sign and no delay."""
        for key in ("sign", "delay"):
            if key in body:
                raise self.error(body, key, f"{path}.{key}", f"an electrical synapse takes no '{key}'",
                                 "a gap junction is symmetric and instantaneous")
        problem = _electrical_problem(pre, post)
        if problem:
            raise self.error(body, "from", f"{path}.from", problem, "give both classes a time constant tau")
        if group is not None and group.sign != "positive":
            raise self.error(body, "group", f"{path}.group", f"a conductance's group must be positive, but '{group.name}' is "
                             f"{group.sign}", "declare it with sign: positive")
        if weight is not None and weight < 0:
            raise self.error(body, "weight", f"{path}.weight", f"a conductance must be >= 0, got {weight:g}")

    def index_map(
        self, body: Mapping[str, Any], path: str, pre: NeuronClass, post: NeuronClass, constants: dict[str, int]
    ) -> IndexMap:
        key = f"{path}.map"
        if "map" not in body:
            return IndexMap("same" if pre.per_joint and post.per_joint else "all")
        raw = body["map"]
        if isinstance(raw, str):
            kind = self.choice(body, "map", path, tuple(m for m in MAPS if m not in ("first", "pairs")))
            index_map = IndexMap(kind)
        elif isinstance(raw, Mapping) and "contacts" in raw:
            self.fields(raw, key, ("contacts", "normalize"))
            index_map = self.contacts(raw, key, pre, post)
        elif isinstance(raw, Mapping) and len(raw) == 1 and next(iter(raw)) in ("first", "pairs"):
            kind = next(iter(raw))
            if kind == "first":
                index_map = IndexMap("first", count=self.count(raw, "first", key, constants))
            else:
                pairs = self.value(
                    raw,
                    "pairs",
                    key,
                    lambda v: (
                        isinstance(v, list)
                        and bool(v)
                        and all(isinstance(p, list) and len(p) == 2 and all(_is_int(i) for i in p) for p in v)
                    ),
                    "a non-empty list of [pre index, post index] pairs",
                )
                index_map = IndexMap("pairs", pairs=tuple((int(a), int(b)) for a, b in pairs))
        else:
            raise self.error(
                body, "map", key, f"expected one of {', '.join(MAPS[:5])}, {{first: k}}, {{pairs: [[i, j], ...]}} or "
                f"{{contacts: [[pre cell, post cell, count], ...]}}, got {raw!r}"
            )
        problem = _map_problem(index_map, pre, post)
        if problem:
            raise self.error(body, "map", key, problem)
        return index_map

    def contacts(self, raw: Mapping[str, Any], path: str, pre: NeuronClass, post: NeuronClass) -> IndexMap:
        """Cell-to-cell contacts from data, each with its synapse count: the units they fall in connect, their
        counts summed into a fixed factor on the synapse's weight (with `normalize`, divided by the number of cells
        the post unit merges, so that its input is their mean input). A contact onto the post class's name lands on
        the pre cell's own joint."""
        key = f"{path}.contacts"
        entries = raw["contacts"]
        onto_class = isinstance(entries, list) and all(
            isinstance(e, list) and len(e) == 3 and e[1] == post.name and e[1] not in dict(post.cells) for e in entries)
        for cls in (pre,) if onto_class else (pre, post):
            if not cls.cells:
                raise self.error(raw, "contacts", key, f"map 'contacts' connects cells, but '{cls.name}' has none",
                                 "list the class's cells under 'cells'")
        if not isinstance(entries, list) or not entries:
            raise self.error(raw, "contacts", key,
                             f"expected a non-empty list of [pre cell, post cell, count], got {_got(entries)}")
        pre_cells, post_cells = (dict(c.cells) for c in (pre, post))
        out: list[tuple[str, str, float]] = []
        seen: set[tuple[str, str]] = set()
        for k, entry in enumerate(entries):
            where = f"{key}[{k}]"
            if not (isinstance(entry, list) and len(entry) == 3 and _is_number(entry[2]) and entry[2] > 0):
                raise self.error(entries, k, where, f"expected [pre cell, post cell, count > 0], got {_got(entry)}")
            a, b = (self.cell_name(entries, k, where, c) for c in entry[:2])
            onto = b == post.name and b not in post_cells
            if onto and not (pre.per_joint and post.per_joint):
                raise self.error(entries, k, where, f"a contact onto the class '{b}' lands on its pre cell's joint, but "
                                 f"'{pre.name}' and '{post.name}' are not both per joint", "name a cell of the post class")
            for cell, cells, cls in ((a, pre_cells, pre), *(() if onto else ((b, post_cells, post),))):
                if cell not in cells:
                    raise self.error(entries, k, where, f"'{cell}' is not a cell of '{cls.name}'", did_you_mean(cell, cells))
            if (a, b) in seen:
                raise self.error(entries, k, where, f"contact {a} -> {b} is listed twice")
            seen.add((a, b))
            out.append((a, b, float(entry[2])))
        normalize = bool(self.value(raw, "normalize", path, _is_bool, "true or false")) if "normalize" in raw else False
        return IndexMap("contacts", contacts=tuple(out), normalize=normalize)

    def warn_unused(self, circuit: Circuit) -> None:
        used_pre = {s.pre for s in circuit.synapses}
        used_groups = {s.group for s in circuit.synapses} | {n.tau for n in circuit.neurons if isinstance(n.tau, str)}
        for n in circuit.neurons:
            if n.role == "input" and n.name not in used_pre:
                warnings.warn(
                    CircuitWarning(f"{Location(self.file, n.line, f'neurons.{n.name}')}: input '{n.name}' feeds nothing"),
                    stacklevel=4,
                )
        for g in circuit.groups:
            if g.name not in used_groups:
                warnings.warn(
                    CircuitWarning(f"{Location(self.file, g.line, f'groups.{g.name}')}: group '{g.name}' is used by no synapse"),
                    stacklevel=4,
                )


def _electrical_problem(pre: NeuronClass, post: NeuronClass) -> str | None:
    memoryless = [n.name for n in (pre, post) if not n.stateful]
    if memoryless:
        return (f"a gap junction couples neuron states, but {' and '.join(dict.fromkeys(memoryless))} "
                f"{'is' if len(set(memoryless)) == 1 else 'are'} memoryless")
    return None


def _map_problem(index_map: IndexMap, pre: NeuronClass, post: NeuronClass) -> str | None:
    """Why an index map makes no sense between these classes, or None."""
    kind = index_map.kind
    per = {True: "per joint", False: "single"}
    if kind in ("same", "previous", "next") and not (pre.per_joint and post.per_joint):
        return (
            f"map '{kind}' pairs joint indices, but '{pre.name}' is {per[pre.per_joint]} and "
            f"'{post.name}' is {per[post.per_joint]}; use 'all' or 'head' for single neurons"
        )
    if kind == "head" and not post.per_joint:
        return f"map 'head' selects joints of the target, but '{post.name}' is a single neuron; use 'all'"
    if kind == "first" and pre.per_joint == post.per_joint:
        return (f"map 'first' links a single neuron with the first joints of a per-joint class, but '{pre.name}' and "
                f"'{post.name}' are both {per[pre.per_joint]}" + ("; use 'pairs'" if pre.per_joint else "; use 'all'"))
    if kind == "pairs":
        many = [c.name for c in (pre, post) if not c.per_joint and len(c.cells) > 1]
        if many:
            return f"map 'pairs' indexes joints, but '{many[0]}' has one unit per cell; use 'contacts'"
        for a, b in index_map.pairs:
            if (not pre.per_joint and a not in (0, -1)) or (not post.per_joint and b not in (0, -1)):
                return f"pair [{a}, {b}] indexes a single neuron with something other than 0"
    return None


def _check_instances(circuit: Circuit) -> None:
    """Cycles and unreachable outputs show up on instances; check a small body with default modules. With cells from
    data an output's instance may be idle (its joint holds no cells): only a class that nothing reaches is an error,
    and compiling for a body warns."""
    from ..compiler.instance import check_graph, instantiate

    joints = 3 + max((max(abs(a), abs(b)) for s in circuit.synapses for a, b in s.map.pairs), default=0)
    counts = {s.map.count for s in circuit.synapses if s.map.kind == "first"}  # a joint count: check one joint more
    joints = max([joints] + [v + 1 for name, v in circuit.constants if name in counts])
    graph = instantiate(circuit, joints=joints)
    check_graph(circuit, graph, unreachable="class" if any(n.cells for n in circuit.neurons) else "error")


def _kind(value: Any) -> str:
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, int | float):
        return "a number"
    if isinstance(value, str):
        return "text"
    return "nothing" if value is None else type(value).__name__


def _got(value: Any) -> str:
    """What was written instead: its kind and value ('a list ['q', 'x']'), or 'nothing'."""
    return "nothing" if value is None else f"{_kind(value)} {value!r}"


def _is_bool(v: Any) -> bool:
    return isinstance(v, bool)


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _is_count(v: Any) -> bool:
    return _is_int(v) and v >= 0


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


def _sign_allows(sign: str, value: float) -> bool:
    return sign == "unsigned" or (sign in ("excitatory", "positive") and value >= 0) or (sign == "inhibitory" and value <= 0)
