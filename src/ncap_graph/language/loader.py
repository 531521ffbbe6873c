"""Load and validate circuit files: every mistake is reported with file, line, key and a hint.

A file may `extends: BASE.yaml` (a path relative to it): the base is loaded and validated on its own,
then the file's constants, modules, neurons and groups are added to the base's, an entry with a base
entry's name replacing it (a control input becomes a unit driven by a controller; a module is switched
on by default), and its synapses are appended. The result is one flat circuit.

The file's sections are read by `neurons` (neuron classes, groups) and `synapses` (synapses, index maps), with the
typed getters every input file is read with (`ncap_graph.reader`).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..plumbing import Location, without_cycle_collection
from ..values import got, is_count, kind
from .errors import CircuitError, CircuitWarning
from .neurons import NeuronSections
from .source import line_of, load_located, read_source
from .spec import METHODS, Circuit, Group, Integration, Module, NeuronClass
from .synapses import SynapseSections, electrical_problem, map_problem
from .table import table_entries

__all__ = ["SHIPPED", "circuit_path", "load_circuit", "load_circuit_data", "load_circuit_text", "shipped_circuits"]

_TOP_KEYS = ("name", "extends", "description", "reference", "constants", "integration", "modules", "neurons", "groups",
             "synapses", "synapse_table")
_MODULE_KEYS = ("default", "doc")
_INTEGRATION_KEYS = ("timestep", "substeps", "method")


# The project's connectomes/: a link to it in a checkout, a copy in an installed wheel.
SHIPPED = (Path(__file__).resolve().parent.parent / "connectomes").resolve()


def shipped_circuits() -> list[str]:
    """The names of the circuits that come with the package (connectomes/*.yaml), each loadable by name.

    Returns:
        The names, sorted.

    Examples:
        >>> from ncap_graph.language.loader import shipped_circuits
        >>> shipped_circuits()
        ['celegans_cook2019', 'celegans_motor', 'swimmer', ...]
    """
    return sorted(path.stem for path in SHIPPED.glob("*.yaml"))


def circuit_path(source: str | Path) -> Path:
    """The file a circuit names.

    `source` where it is one; else, for a name (`swimmer_fast`, `swimmer_fast.yaml`) or a relative `connectomes/NAME.yaml` (the
    default circuit, from another directory), the shipped circuit.

    Args:
        source: A path, or the name of a shipped circuit.

    Returns:
        The path to read: the shipped circuit's file for a name that has one, else `source` as given.

    Examples:
        >>> from pathlib import Path
        >>> from ncap_graph.language.loader import SHIPPED, circuit_path
        >>> circuit_path("swimmer_fast") == SHIPPED / "swimmer_fast.yaml"
        True
        >>> circuit_path("no_such_circuit.yaml")
        PosixPath('no_such_circuit.yaml')
    """
    path = Path(source)
    if path.exists() or path.is_absolute() or str(path.parent) not in (".", "connectomes"):
        return path
    shipped = SHIPPED / (path.name if path.suffix else f"{path.name}.yaml")
    return shipped if shipped.is_file() else path


def load_circuit(path: str | Path) -> Circuit:
    """Read and validate a circuit YAML file, or a shipped circuit by name (see `circuit_path`).

    Args:
        path: A circuit file, or the name of a shipped circuit (`swimmer`, `celegans_motor`).

    Returns:
        The validated circuit.

    Raises:
        CircuitError: The file does not exist or is invalid; the error names its file, line and key.

    Examples:
        >>> import ncap_graph as ng
        >>> circuit = ng.load_circuit("swimmer")
        >>> circuit.name, circuit.neuron("q").per_joint
        ('swimmer', True)
    """
    found = circuit_path(path)
    if not found.exists():
        raise CircuitError(Location(str(path)), "cannot read the circuit file: No such file or directory",
                           f"give a path, or a shipped circuit by name: {', '.join(shipped_circuits())}")
    return load_circuit_text(read_source(found, "circuit file"), str(found))


@without_cycle_collection()
def load_circuit_text(text: str, file: str | None = None) -> Circuit:
    """Validate a circuit from YAML text.

    Args:
        text: The circuit file's text.
        file: The file to name in errors and to resolve `extends` against; None for text from nowhere.

    Returns:
        The validated circuit.

    Raises:
        CircuitError: The text is not valid YAML or not a valid circuit.

    Examples:
        >>> import ncap_graph as ng
        >>> circuit = ng.load_circuit_text('''
        ... name: tiny
        ... neurons:
        ...   q: {role: input, source: joint_angle, per: joint}
        ...   m: {role: output, per: joint}
        ... groups:
        ...   w: {sign: excitatory}
        ... synapses:
        ...   - {from: q, to: m, group: w}
        ... ''')
        >>> [n.name for n in circuit.neurons], circuit.synapses[0].map.kind
        (['q', 'm'], 'same')
    """
    return load_circuit_data(load_located(text, file), file)


@without_cycle_collection()
def load_circuit_data(data: Any, file: str | None = None, extending: tuple[Path, ...] = ()) -> Circuit:
    """Validate parsed YAML (or plain dicts, e.g. from an artifact) into a Circuit.

    Args:
        data: The file's data, as `yaml.safe_load` or `Circuit.to_dict` gives it.
        file: The file to name in errors and to resolve `extends` against.
        extending: The files whose `extends` led here, so a loop of bases is an error, not a hang.

    Returns:
        The validated circuit.

    Raises:
        CircuitError: The data is not a valid circuit.

    Examples:
        >>> import ncap_graph as ng
        >>> circuit = ng.load_circuit("swimmer")
        >>> ng.load_circuit_data(circuit.to_dict()) == circuit
        True
    """
    circuit = _Reader(file, extending).circuit(data)
    _check_instances(circuit)
    return circuit


class _Reader(NeuronSections, SynapseSections):
    """Turns located YAML data into spec objects, raising located errors; `extending` lists the files whose `extends` led here."""

    def __init__(self, file: str | None, extending: tuple[Path, ...] = ()):
        super().__init__(file)
        self.extending = extending

    def circuit(self, data: Any) -> Circuit:
        extending = isinstance(data, Mapping) and "extends" in data
        top = self.fields(data, "", _TOP_KEYS, () if extending else ("neurons",))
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
        table = table_entries(top, self.file) if "synapse_table" in top else []
        synapses = self.synapses(top.get("synapses", []), table, top, neurons, groups, list(modules), constants, base)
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
        """The circuit named by `extends`, loaded on its own.

        Its entries keep where they were written (the base's file and lines), so a mistake found in one later names the base.
        """
        where = self.file if self.file is not None else "."
        raw = top["extends"]
        if not isinstance(raw, str) or not raw.strip():
            raise self.error(top, "extends", "extends", f"expected a file path, got {got(raw)}")
        path = (Path(where).parent / raw).resolve()
        chain = (*self.extending, Path(where).resolve())
        if path in chain:
            raise self.error(top, "extends", "extends", f"'{raw}' extends this file again", "the bases form a loop")
        at = Location(self.file, line_of(top, "extends"), "extends")
        text = read_source(path, f"base circuit '{raw}'", at)
        return load_circuit_data(load_located(text, str(path)), str(path), chain)

    def check_base_synapses(self, base: Circuit, top: Mapping[str, Any], neurons: Mapping[str, NeuronClass],
                            groups: Mapping[str, Group]) -> None:
        """The base's synapses must still make sense between the neurons and groups that replaced the base's."""
        for index, syn in enumerate(base.synapses):
            pre, post = neurons[syn.pre], neurons[syn.post]
            what = f"{syn.pre} -> {syn.post} ({syn.located(base.file, f'synapses[{index}]')})"
            for cls in {pre, post} - set(base.neurons):
                section = top["neurons"]
                if cls is post and post.role == "input":
                    raise self.error(section, cls.name, f"neurons.{cls.name}", f"the base synapse {what} cannot end at an input",
                                     "replace it by a hidden neuron")
                problem = map_problem(syn.map, pre, post) or (syn.kind == "electrical" and electrical_problem(pre, post))
                if problem:
                    message = f"the base synapse {what} no longer fits: {problem}"
                    raise self.error(section, cls.name, f"neurons.{cls.name}", message)
            if syn.group is not None and syn.sign is not None and groups[syn.group].sign != syn.sign:
                raise self.error(top["groups"], syn.group, f"groups.{syn.group}",
                                 f"sign '{groups[syn.group].sign}' contradicts the base synapse {what}, declared {syn.sign}")
            for gain in syn.gains:
                if groups[gain].sign != "positive":
                    raise self.error(top["groups"], gain, f"groups.{gain}",
                                     f"'{gain}' is a gain of the base synapse {what}, so it must stay positive")

    def integration(self, data: Any, top: Any) -> Integration:
        if not isinstance(data, Mapping):
            raise self.error(top, "integration", "integration",
                             f"expected a mapping {{timestep, substeps, method}}, got {kind(data)}")
        body = self.fields(data, "integration", _INTEGRATION_KEYS)
        default = Integration()
        timestep = self.number(body, "timestep", "integration", above=0, finite=True, expected="a positive number of seconds",
                               default=default.timestep)
        substeps = self.integer(body, "substeps", "integration", at_least=1, expected="a positive integer",
                                default=default.substeps)
        method = self.choice(body, "method", "integration", METHODS, default=default.method)
        return Integration(timestep, substeps, method)

    def constants(self, data: Any, top: Any) -> tuple[tuple[str, int], ...]:
        if not isinstance(data, Mapping):
            raise self.error(top, "constants", "constants", "expected a mapping of name: integer")
        for key in data:
            self.name(data, key, f"constants.{key}")
            self.value(data, key, "constants", is_count, "a non-negative integer")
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
            default = self.boolean(body, "default", path, "on or off", default=False)
            out.append(Module(key, default=default, doc=self.text(body, "doc", path)))
        return tuple(out)

    def warn_unused(self, circuit: Circuit) -> None:
        used_pre = {s.pre for s in circuit.synapses}
        used_groups = {g for s in circuit.synapses for g in s.groups}
        used_groups |= {n.tau for n in circuit.neurons if isinstance(n.tau, str)}
        for n in circuit.neurons:
            if n.role == "input" and n.name not in used_pre:
                warnings.warn(
                    CircuitWarning(f"{n.located(self.file, f'neurons.{n.name}')}: input '{n.name}' feeds nothing"),
                    stacklevel=4,
                )
        for g in circuit.groups:
            if g.name not in used_groups:
                warnings.warn(
                    CircuitWarning(f"{g.located(self.file, f'groups.{g.name}')}: group '{g.name}' is used by no synapse"),
                    stacklevel=4,
                )


def _check_instances(circuit: Circuit) -> None:
    """Cycles and unreachable outputs show up on instances; check a small body with default modules.

    With cells from data an output's instance may be idle (its joint holds no cells): only a class that nothing reaches is an
    error, and compiling for a body warns.
    """
    from ..compiler.instance import check_graph, instantiate

    joints = 3 + max((max(abs(a), abs(b)) for s in circuit.synapses for a, b in s.map.pairs), default=0)
    counts = {s.map.count for s in circuit.synapses if s.map.kind == "first"}  # a joint count: check one joint more
    joints = max([joints] + [v + 1 for name, v in circuit.constants if name in counts])
    graph = instantiate(circuit, joints=joints)
    check_graph(circuit, graph, unreachable="class" if any(n.cells for n in circuit.neurons) else "error")
