"""A circuit file's synapses and their index maps, read into spec objects, each checked against the classes it joins."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from ..plumbing import Location, did_you_mean
from ..values import got, is_int, is_number, kind
from .neurons import CircuitFields, sign_allows
from .source import line_of
from .spec import MAPS, SYNAPSE_KINDS, SYNAPSE_SIGNS, Circuit, Group, IndexMap, NeuronClass, Synapse

_SYNAPSE_KEYS = ("from", "to", "kind", "map", "group", "weight", "scale", "sign", "delay", "module", "note")


class SynapseSections(CircuitFields):
    """The `synapses:` section."""

    def synapses(
        self,
        data: Any,
        table: list,
        top: Any,
        neurons: dict[str, NeuronClass],
        groups: dict[str, Group],
        modules: list[str],
        constants: dict[str, int],
        base: Circuit,
    ) -> tuple[Synapse, ...]:
        """The file's synapses, its list's then its table's (an extending file's may be none).

        A repeat of a base synapse is a duplicate.
        """
        if ("synapses" in top and not isinstance(data, list)) or not (data or table or base.synapses):
            raise self.error(top, "synapses", "synapses", "expected a non-empty list of synapses (or a synapse_table)")
        out: list[Synapse] = []
        seen: dict[tuple[str, str, IndexMap, str], str] = {
            (syn.pre, syn.post, syn.map, syn.kind): str(syn.located(base.file, f"synapses[{k}]"))
            for k, syn in enumerate(base.synapses)
        }
        entries = [(data, index, f"synapses[{index}]") for index in range(len(data))]
        entries += [(table, index, "synapse_table") for index in range(len(table))]
        for section, index, path in entries:
            body = section[index]
            if not isinstance(body, Mapping):
                raise self.error(section, index, path, f"expected a mapping {{from, to, ...}}, got {kind(body)}")
            body = self.fields(body, path, _SYNAPSE_KEYS, ("from", "to"))
            synapse = self.synapse(body, path, neurons, groups, modules, constants, line_of(section, index))
            key = (synapse.pre, synapse.post, synapse.map, synapse.kind)
            if key in seen:
                raise self.error(section, index, path, f"duplicate synapse {synapse.pre} -> {synapse.post}",
                                 f"same as {seen[key]}")
            seen[key] = str(synapse.at) if section is table else path
            out.append(synapse)
        return tuple(out)

    def synapse(self, body: Mapping[str, Any], path: str, neurons: dict[str, NeuronClass], groups: dict[str, Group],
                modules: list[str], constants: dict[str, int], line: int | None) -> Synapse:
        """One entry of `synapses`: its classes, index map, group or fixed weight, and options."""
        pre = neurons[self.ref(body, "from", path, neurons, "neuron class")]
        post = neurons[self.ref(body, "to", path, neurons, "neuron class")]
        if post.role == "input":
            raise self.field_error(body, "to", path, f"'{post.name}' is an input; nothing may synapse onto it")
        synapse_kind = self.choice(body, "kind", path, SYNAPSE_KINDS, default="chemical")
        index_map = self.index_map(body, path, pre, post, constants)
        if ("group" in body) == ("weight" in body):
            raise self.error(body, None, path, "a synapse needs exactly one of 'group' (learnable) or 'weight' (fixed)")
        group, gains = self.groups_of(body, path, groups) if "group" in body else (None, ())
        weight = self.number(body, "weight", path, finite=True, default=None)
        delay = self.integer(body, "delay", path, at_least=0, expected="a whole number of control steps >= 0", default=0)
        scale = self.number(body, "scale", path, above=0, finite=True, expected="a positive number", default=1.0)
        sign = self.choice(body, "sign", path, SYNAPSE_SIGNS, default=None)
        if synapse_kind == "electrical":
            self.check_electrical(body, path, pre, post, group and groups[group], weight)
            self.check_gap_junctions(body, path, index_map)
        self.check_sign(body, path, synapse_kind, sign, weight, group and groups[group])
        return Synapse(
            pre.name,
            post.name,
            index_map,
            group=group,
            gains=gains,
            weight=weight,
            sign=sign,
            module=self.ref(body, "module", path, modules, "module") if "module" in body else None,
            note=self.text(body, "note", path),
            kind=synapse_kind,
            delay=delay,
            scale=scale,
            at=Location(self.file, line, path),
        )

    def groups_of(self, body: Mapping[str, Any], path: str, groups: dict[str, Group]) -> tuple[str, tuple[str, ...]]:
        """`group: NAME`, or `group: [NAME, GAIN, ...]`.

        The product of the groups' values (factorised sharing, e.g. a presynaptic class's signed gain times a postsynaptic class's
        positive one); the gains after the first are positive.
        """
        names = body["group"]
        if not isinstance(names, list):
            return self.ref(body, "group", path, groups, "group"), ()
        if not names:
            raise self.field_error(body, "group", path, "expected a group's name or a list of them, got []")
        for k, name in enumerate(names):
            self.ref(names, k, f"{path}.group", groups, "group")
            if k and groups[name].sign != "positive":
                raise self.field_error(names, k, f"{path}.group", f"group '{name}' multiplies '{names[0]}' but is "
                                       f"{groups[name].sign}", "the groups after the first are gains: declare them positive")
        if len(set(names)) < len(names):
            raise self.field_error(body, "group", path, f"a group appears twice in {names}")
        return names[0], tuple(names[1:])

    def check_sign(self, body: Mapping[str, Any], path: str, synapse_kind: str, sign: str | None, weight: float | None,
                   group: Group | None) -> None:
        """A declared sign must hold for the fixed weight or the group; a chemical synapse's group is not positive."""
        if sign is not None and weight is not None and not sign_allows(sign, weight):
            raise self.field_error(body, "weight", path, f"fixed weight {weight:g} contradicts the declared sign '{sign}'")
        if synapse_kind == "chemical" and group is not None and group.sign == "positive":
            raise self.field_error(body, "group", path, f"group '{group.name}' is positive, which only time constants and "
                                   "gap junctions take", "a chemical synapse's group is excitatory, inhibitory or unsigned")
        if sign is not None and group is not None and group.sign != sign:
            raise self.field_error(body, "sign", path,
                                   f"declared sign '{sign}' contradicts group '{group.name}', which is {group.sign}")

    def check_electrical(self, body: Mapping[str, Any], path: str, pre: NeuronClass, post: NeuronClass, group: Group | None,
                         weight: float | None) -> None:
        """A gap junction couples two stateful neurons' states with a conductance >= 0; it has no sign and no delay."""
        for key in ("sign", "delay"):
            if key in body:
                raise self.field_error(body, key, path, f"an electrical synapse takes no '{key}'",
                                       "a gap junction is symmetric and instantaneous")
        problem = electrical_problem(pre, post)
        if problem:
            raise self.field_error(body, "from", path, problem, "give both classes a time constant tau")
        if group is not None and group.sign != "positive":
            raise self.field_error(body, "group", path, f"a conductance's group must be positive, but '{group.name}' is "
                                   f"{group.sign}", "declare it with sign: positive")
        if weight is not None and weight < 0:
            raise self.field_error(body, "weight", path, f"a conductance must be >= 0, got {weight:g}")

    def check_gap_junctions(self, body: Mapping[str, Any], path: str, index_map: IndexMap) -> None:
        """A gap junction's contacts: symmetric counts, each pair once, no cell coupled to itself."""
        if index_map.normalize:
            raise self.error(body["map"], "normalize", f"{path}.map.normalize", "normalize applies to chemical "
                             "synapses", "a gap junction's conductance is symmetric: give its counts as they are")
        listed = {(a, b) for a, b, _ in index_map.contacts}
        for a, b, _ in index_map.contacts:
            if a == b:
                raise self.field_error(body, "map", path, f"the gap junction couples cell '{a}' to itself")
            if (b, a) in listed:
                raise self.field_error(body, "map", path, f"gap junction {a} -- {b} is listed both ways",
                                       "a gap junction is symmetric: list each pair once")

    def index_map(
        self, body: Mapping[str, Any], path: str, pre: NeuronClass, post: NeuronClass, constants: dict[str, int]
    ) -> IndexMap:
        """A synapse's `map`: a named map, `first: N`, explicit `pairs` or `contacts` from data."""
        key = f"{path}.map"
        if "map" not in body:
            return IndexMap("same" if pre.per_joint and post.per_joint else "all")
        raw = body["map"]
        if isinstance(raw, str):
            index_map = IndexMap(self.choice(body, "map", path, tuple(m for m in MAPS if m not in ("first", "pairs"))))
        elif isinstance(raw, Mapping) and "contacts" in raw:
            self.fields(raw, key, ("contacts", "normalize"))
            index_map = self.contacts(raw, key, pre, post)
        elif isinstance(raw, Mapping) and len(raw) == 1 and next(iter(raw)) == "first":
            index_map = IndexMap("first", count=self.count(raw, "first", key, constants))
        elif isinstance(raw, Mapping) and len(raw) == 1 and next(iter(raw)) == "pairs":
            pairs = self.value(
                raw,
                "pairs",
                key,
                lambda v: (
                    isinstance(v, list)
                    and bool(v)
                    and all(isinstance(p, list) and len(p) == 2 and all(is_int(i) for i in p) for p in v)
                ),
                "a non-empty list of [pre index, post index] pairs",
            )
            index_map = IndexMap("pairs", pairs=tuple((int(a), int(b)) for a, b in pairs))
        else:
            raise self.error(
                body, "map", key, f"expected one of {', '.join(MAPS[:5])}, {{first: k}}, {{pairs: [[i, j], ...]}} or "
                f"{{contacts: [[pre cell, post cell, count], ...]}}, got {raw!r}"
            )
        problem = map_problem(index_map, pre, post)
        if problem:
            raise self.error(body, "map", key, problem)
        return index_map

    def contacts(self, raw: Mapping[str, Any], path: str, pre: NeuronClass, post: NeuronClass) -> IndexMap:
        """Cell-to-cell contacts from data, each with its synapse count.

        The units they fall in connect, their counts summed into a fixed factor on the synapse's weight (with `normalize`, divided
        by the number of cells the post unit merges, so that its input is their mean input). A contact onto the post class's name
        lands on the pre cell's own joint.
        """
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
                             f"expected a non-empty list of [pre cell, post cell, count], got {got(entries)}")
        out: dict[tuple[str, str], float] = {}
        for k in range(len(entries)):
            a, b, count = self.contact(entries, k, key, pre, post)
            if (a, b) in out:
                raise self.error(entries, k, f"{key}[{k}]", f"contact {a} -> {b} is listed twice")
            out[a, b] = count
        normalize = self.boolean(raw, "normalize", path, default=False)
        return IndexMap("contacts", contacts=tuple((a, b, n) for (a, b), n in out.items()), normalize=normalize)

    def contact(self, entries: list, k: int, path: str, pre: NeuronClass, post: NeuronClass) -> tuple[str, str, float]:
        """One [pre cell, post cell, count] of a contacts map."""
        where, entry = f"{path}[{k}]", entries[k]
        if not (isinstance(entry, list) and len(entry) == 3 and is_number(entry[2]) and math.isfinite(entry[2]) and entry[2] > 0):
            raise self.error(entries, k, where, f"expected [pre cell, post cell, count > 0], got {got(entry)}")
        a, b = (self.cell_name(entries, k, where, c) for c in entry[:2])
        pre_cells, post_cells = dict(pre.cells), dict(post.cells)
        onto = b == post.name and b not in post_cells
        if onto and not (pre.per_joint and post.per_joint):
            raise self.error(entries, k, where, f"a contact onto the class '{b}' lands on its pre cell's joint, but "
                             f"'{pre.name}' and '{post.name}' are not both per joint", "name a cell of the post class")
        for cell, cells, cls in ((a, pre_cells, pre), *(() if onto else ((b, post_cells, post),))):
            if cell not in cells:
                raise self.error(entries, k, where, f"'{cell}' is not a cell of '{cls.name}'", did_you_mean(cell, cells))
        return a, b, float(entry[2])


def electrical_problem(pre: NeuronClass, post: NeuronClass) -> str | None:
    """Why a gap junction cannot join these classes (a memoryless one has no state to couple), or None."""
    memoryless = [n.name for n in (pre, post) if not n.stateful]
    if memoryless:
        return (f"a gap junction couples neuron states, but {' and '.join(dict.fromkeys(memoryless))} "
                f"{'is' if len(set(memoryless)) == 1 else 'are'} memoryless")
    return None


def map_problem(index_map: IndexMap, pre: NeuronClass, post: NeuronClass) -> str | None:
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
