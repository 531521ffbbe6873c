"""Read a NeuroML 2 network of graded cells (as c302 writes them, or this project's export) as a `Connectome`.

What carries over is the wiring: each population's cells (a population of one cell is named by its id, as c302
names them; a larger one `id_k`), each graded (`continuousProjection`) synapse's count and sign, each electrical
(`electricalProjection`) junction's count, and a cell's transmitters from its `neurotransmitter` property. A count
is a connection's weight (its absolute value where the sign is in the weight, as this project's `ncapSynapse`). A
sign comes from the synapse component: c302's `outputSynapse` has one, this project's are signed by their weight,
conductance-based graded synapses (`gradedSynapse`, c302's C1) leave it to the presynaptic transmitter. A junction
written in both directions (as c302 writes them) counts once. Inputs (stimulation) are not wiring and are skipped.

What cannot carry over is a located error (file, line, element): a spiking cell or a spiking (`projection`)
connection, a synapse component of a type it does not know, a component defined nowhere, a file that is not
NeuroML 2 XML.
"""

from __future__ import annotations

import re
import xml.sax
from dataclasses import dataclass, field
from pathlib import Path

from ..data.datasets import Connectome
from ..language.errors import CircuitError
from ..language.source import read_source
from ..plumbing import Location

__all__ = ["read_neuroml"]

SPIKING_CELLS = frozenset({
    "iafCell", "iafTauCell", "iafRefCell", "iafTauRefCell", "izhikevichCell", "izhikevich2007Cell", "adExIaFCell",
    "fitzHughNagumoCell", "fitzHughNagumo1969Cell", "pinskyRinzelCA3Cell", "hindmarshRose1984Cell", "spikeGenerator",
    "spikeGeneratorRandom", "spikeGeneratorPoisson", "spikeGeneratorRefPoisson", "spikeArray", "IF_curr_alpha",
    "IF_curr_exp", "IF_cond_alpha", "IF_cond_exp", "EIF_cond_exp_isfa_ista", "EIF_cond_alpha_isfa_ista", "HH_cond_exp",
    "SpikeSourcePoisson"})
SIGNED_BY_WEIGHT = re.compile(r"ncap(Delayed)?Synapse\d*$")  # this project's export: the signed weight
SIGNED_BY_PARAMETER = frozenset({"outputSynapse"})  # c302's W2D: sign = +-1
SIGNED_BY_TRANSMITTER = frozenset({"gradedSynapse", "gradedSynapse2", "linearGradedSynapse"})
GAP_JUNCTIONS = frozenset({"gapJunction"})


@dataclass
class Element:
    """An XML element with the line it starts on."""

    tag: str
    attrs: dict[str, str]
    line: int
    children: list[Element] = field(default_factory=list)

    def all(self, *tags: str) -> list[Element]:
        """The children with any of these tags, in file order."""
        return [c for c in self.children if c.tag in tags]


class _Builder(xml.sax.ContentHandler):
    def __init__(self) -> None:
        super().__init__()
        self.stack: list[Element] = []
        self.root: Element | None = None

    def startElement(self, name, attrs):
        element = Element(name.rpartition(":")[2], dict(attrs), self._locator.getLineNumber())
        if self.stack:
            self.stack[-1].children.append(element)
        else:
            self.root = element
        self.stack.append(element)

    def endElement(self, name):  # noqa: ARG002
        self.stack.pop()


def parse(path: Path, what: str = "NeuroML file") -> Element:
    """The file's element tree; malformed XML is a located error at the line where the parser stopped."""
    text = read_source(path, what)
    builder = _Builder()
    try:
        xml.sax.parseString(text.encode("utf-8"), builder)
    except xml.sax.SAXParseException as exc:
        raise CircuitError(Location(str(path), exc.getLineNumber()), f"not XML: {exc.getMessage()}") from None
    return builder.root


@dataclass(frozen=True)
class Defined:
    """A component: its type and parameters, and where it was written."""

    type: str
    attrs: dict[str, str]
    where: Location


def components(path: Path, root: Element, seen: set[Path] | None = None) -> dict[str, Defined]:
    """Every component by id in the file and the files it includes (NeuroML `include href`, LEMS `Include file`)."""
    seen = set() if seen is None else seen
    seen.add(path.resolve())
    found: dict[str, Defined] = {}
    for child in root.children:
        if child.tag in ("include", "Include"):
            included = path.parent / (child.attrs.get("href") or child.attrs.get("file", ""))
            if included.is_file() and included.resolve() not in seen:
                found |= components(included, parse(included, "included NeuroML or LEMS file"), seen)
        elif "id" in child.attrs and child.tag not in ("network", "ComponentType"):
            type_ = child.attrs.get("type", "") if child.tag == "Component" else child.tag
            found[child.attrs["id"]] = Defined(type_, child.attrs, Location(str(path), child.line, child.tag))
    return found


def read_neuroml(path: str | Path) -> Connectome:
    """The wiring of the first network in a NeuroML 2 file (see the module docstring).

    Args:
        path: A NeuroML 2 file; the components it uses may be defined in the files it includes.

    Returns:
        The wiring, its populations' cells named as c302 names them.

    Raises:
        CircuitError: What cannot carry over, located at its element: a spiking cell or connection, an unknown synapse
            type, a component defined nowhere, a file that is not NeuroML 2 XML.

    Examples:
        A c302-like network of three graded cells: a synapse of count 3 and a junction written both ways:

        >>> import pathlib, tempfile
        >>> from ncap_graph.interchange.neuroml_read import read_neuroml
        >>> network = '''<neuroml xmlns="http://www.neuroml.org/schema/neuroml2" id="demo">
        ...   <cellW2D id="cell" tau="100ms"/> <outputSynapse id="exc" sign="1"/> <silentSynapse id="silent"/>
        ...   <gapJunction id="gj" conductance="1nS"/>
        ...   <network id="demo">
        ...     <population id="AVBL" component="cell" size="1">
        ...       <property tag="neurotransmitter" value="Acetylcholine"/></population>
        ...     <population id="VB1" component="cell" size="1"/> <population id="VB2" component="cell" size="1"/>
        ...     <continuousProjection id="c" presynapticPopulation="AVBL" postsynapticPopulation="VB1">
        ...       <continuousConnectionInstanceW id="0" preCell="../AVBL/0/cell" postCell="../VB1/0/cell"
        ...         preComponent="silent" postComponent="exc" weight="3"/></continuousProjection>
        ...     <electricalProjection id="g" presynapticPopulation="VB1" postsynapticPopulation="VB2">
        ...       <electricalConnectionInstanceW id="0" preCell="../VB1/0/cell" postCell="../VB2/0/cell" synapse="gj" weight="2"/>
        ...       <electricalConnectionInstanceW id="1" preCell="../VB2/0/cell" postCell="../VB1/0/cell" synapse="gj" weight="2"/>
        ...     </electricalProjection>
        ...   </network>
        ... </neuroml>'''
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     path = pathlib.Path(tmp) / "demo.nml"
        ...     _ = path.write_text(network)
        ...     wiring = read_neuroml(path)
        ...     _ = path.write_text(network.replace("cellW2D", "iafCell"))
        ...     read_neuroml(path)
        Traceback (most recent call last):
        ...
        ncap_graph.language.errors.CircuitError: ...demo.nml:5: population AVBL.component: 'cell' is a spiking cell (iafCell) ...
        >>> wiring.cells, wiring.chemical, wiring.signs, wiring.electrical
        (['AVBL', 'VB1', 'VB2'], {('AVBL', 'VB1'): 3.0}, {('AVBL', 'VB1'): 'excitatory'}, {('VB1', 'VB2'): 2.0})
        >>> wiring.transmitters["AVBL"], wiring.source
        (('Acetylcholine',), 'NeuroML network demo.nml')
    """
    path = Path(path)
    root = parse(path)
    where = str(path)
    if root.tag != "neuroml":
        raise CircuitError(Location(where, root.line, root.tag), f"expected a NeuroML 2 document (<neuroml>), found <{root.tag}>")
    networks = root.all("network")
    if not networks:
        raise CircuitError(Location(where, root.line, "neuroml"), "the file has no <network>")
    defined = components(path, root)
    reader = _Network(where, defined)
    network = networks[0]
    for element in network.children:
        reader.element(element)
    out = Connectome(cells=reader.cells, chemical=reader.chemical, electrical=reader.electrical,
                     transmitters=reader.transmitters, signs=reader.signs, source=f"NeuroML network {path.name}")
    out.transmitter_source = "the populations' neurotransmitter properties" if reader.transmitters else ""
    return out


class _Network:
    """Reads a network's elements one at a time into counts."""

    def __init__(self, file: str, defined: dict[str, Defined]):
        self.file, self.defined = file, defined
        self.cells: list[str] = []
        self.members: dict[str, list[str]] = {}  # population -> its cells, by index
        self.chemical: dict[tuple[str, str], float] = {}
        self.electrical: dict[tuple[str, str], float] = {}
        self.directed_gaps: dict[tuple[str, str], float] = {}
        self.transmitters: dict[str, tuple[str, ...]] = {}
        self.signs: dict[tuple[str, str], str] = {}

    def at(self, element: Element, key: str | None = None) -> Location:
        return Location(self.file, element.line, f"{element.tag} {element.attrs.get('id', '')}".strip()
                        + (f".{key}" if key else ""))

    def number(self, element: Element, key: str, default: float) -> float:
        text = element.attrs.get(key)
        try:
            return default if text is None else float(text)
        except ValueError:
            raise CircuitError(self.at(element, key), f"expected a number, got '{text}'") from None

    def element(self, element: Element) -> None:
        if element.tag == "population":
            self.population(element)
        elif element.tag == "continuousProjection":
            self.projection(element, chemical=True)
        elif element.tag == "electricalProjection":
            self.projection(element, chemical=False)
        elif element.tag == "projection":
            synapse = element.attrs.get("synapse", "?")
            raise CircuitError(self.at(element), f"a spiking projection (synapse '{synapse}', by spike events)",
                               "ncap-import reads graded (continuousProjection) and electrical projections")

    def population(self, element: Element) -> None:
        component = element.attrs.get("component", "")
        cell = self.defined.get(component)
        if cell is None:
            raise CircuitError(self.at(element, "component"), f"component '{component}' is defined neither in the file "
                               "nor in the files it includes", "put its definition's file beside it")
        if cell.type in SPIKING_CELLS:
            raise CircuitError(self.at(element, "component"), f"'{component}' is a spiking cell ({cell.type})",
                               "ncap-import reads networks of graded cells (as c302's C1 or W2D)")
        pop = element.attrs.get("id")
        if not pop:
            raise CircuitError(self.at(element), "a population needs an id")
        size = int(self.number(element, "size", len(element.all("instance")) or 1))
        names = [pop] if size == 1 else [f"{pop}_{k}" for k in range(size)]
        self.members[pop] = names
        self.cells += names
        transmitter = next((p.attrs.get("value", "") for p in element.all("property")
                            if p.attrs.get("tag") == "neurotransmitter"), "")
        if transmitter:
            found = tuple(sorted({t.strip() for t in re.split(r"[;,]", transmitter) if t.strip()}))
            self.transmitters |= dict.fromkeys(names, found)

    def cell(self, element: Element, end: str, population: str) -> str:
        """The cell at one end of a connection: `../pop/index/component`, `../pop[index]` or an index."""
        text = element.attrs.get(f"{end}Cell", "")
        match = re.fullmatch(r"(?:\.\./)?(?:(\w+)(?:/(\d+)(?:/\w+)?|\[(\d+)\]))|(\d+)", text)
        if match is None:
            raise CircuitError(self.at(element, f"{end}Cell"), f"expected a cell path such as ../{population}/0/cell, "
                               f"got '{text}'")
        pop = match.group(1) or population
        index = int(next(g for g in match.groups()[1:] if g is not None))
        members = self.members.get(pop)
        if members is None or index >= len(members):
            raise CircuitError(self.at(element, f"{end}Cell"), f"'{text}' names no cell of a population read so far")
        return members[index]

    def projection(self, element: Element, chemical: bool) -> None:
        pre_pop, post_pop = element.attrs.get("presynapticPopulation", ""), element.attrs.get("postsynapticPopulation", "")
        for connection in element.children:
            if not connection.tag.startswith(("continuousConnection", "electricalConnection")):
                continue
            pre, post = self.cell(connection, "pre", pre_pop), self.cell(connection, "post", post_pop)
            weight = self.number(connection, "weight", 1.0)
            if chemical:
                self.chemical_synapse(connection, pre, post, weight)
            else:
                self.gap_junction(connection, pre, post, weight)

    def synapse_type(self, connection: Element, key: str, known: frozenset[str] | None = None) -> Defined:
        name = connection.attrs.get(key, "")
        synapse = self.defined.get(name)
        if synapse is None:
            raise CircuitError(self.at(connection, key), f"synapse component '{name}' is defined neither in the file nor "
                               "in the files it includes")
        kinds = known or SIGNED_BY_PARAMETER | SIGNED_BY_TRANSMITTER
        if synapse.type not in kinds and not (known is None and SIGNED_BY_WEIGHT.match(synapse.type)):
            expected = ", ".join(sorted(kinds | ({"ncapSynapse"} if known is None else set())))
            raise CircuitError(self.at(connection, key), f"'{name}' is a {synapse.type}, a synapse ncap-import does not "
                               "read", f"expected one of {expected}")
        return synapse

    def chemical_synapse(self, connection: Element, pre: str, post: str, weight: float) -> None:
        synapse = self.synapse_type(connection, "postComponent")
        sign = None
        if SIGNED_BY_WEIGHT.match(synapse.type):
            sign = "excitatory" if weight > 0 else "inhibitory"
        elif synapse.type in SIGNED_BY_PARAMETER:
            sign = "excitatory" if float(synapse.attrs.get("sign", 1)) * weight > 0 else "inhibitory"
        if weight == 0:
            return
        self.chemical[pre, post] = self.chemical.get((pre, post), 0.0) + abs(weight)
        if sign is not None:
            if self.signs.get((pre, post), sign) != sign:
                raise CircuitError(self.at(connection), f"{pre} -> {post} is both excitatory and inhibitory")
            self.signs[pre, post] = sign

    def gap_junction(self, connection: Element, pre: str, post: str, weight: float) -> None:
        self.synapse_type(connection, "synapse", GAP_JUNCTIONS)
        if pre == post:
            raise CircuitError(self.at(connection), f"the gap junction couples {pre} to itself")
        self.directed_gaps[pre, post] = self.directed_gaps.get((pre, post), 0.0) + abs(weight)
        key = (min(pre, post), max(pre, post))
        self.electrical[key] = max(self.directed_gaps.get((pre, post), 0.0), self.directed_gaps.get((post, pre), 0.0))
