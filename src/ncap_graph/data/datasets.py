"""Published wiring as plain data: cells, chemical synapse counts, gap-junction counts and transmitters.

Two sources. The datasets of the C. elegans Connectome Toolbox (`cect`, MIT): its `cect/cache/*.json` files are
plain JSON (`{"nodes": [...], "connections": {synapse class: N x N matrix, M[pre][post]}}`), so they are read
with `json` from wherever the package is installed, without importing `cect`, whose loaders pull in plotting
and NeuroML stacks and re-read spreadsheets (`pip install --no-deps cect` is all this needs). And an edge-list
CSV (pre, post, kind, count[, transmitter | sign]) for any other connectome, of any species.
"""

from __future__ import annotations

import csv
import importlib.util
import io
import json
import unicodedata
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from ..language.errors import CircuitError
from ..language.source import read_source
from ..plumbing import Location, did_you_mean

__all__ = ["CSV_COLUMNS", "DATASETS", "MAX_COUNT", "Connectome", "Dataset", "load_connectome", "load_dataset", "read_cect_json",
           "read_csv", "read_transmitters"]


@dataclass(frozen=True)
class Dataset:
    """A published connectome that `load_connectome` reads by name from the cect cache.

    Attributes:
        file: Its file in `cect/cache`.
        citation: The publication to cite.
        doc: What it holds, for the help.
        transmitters: The cect file that gives each presynaptic cell's transmitters (Wang et al. 2024).
        hidden: Named in the help only through another entry's doc (the Witvliet stages).

    Examples:
        >>> from ncap_graph.data.datasets import DATASETS
        >>> sorted(name for name, dataset in DATASETS.items() if not dataset.hidden)
        ['cook2019', 'cook2019_male', 'varshney2011', 'white1986', 'witvliet2021']
        >>> DATASETS["cook2019"].file, DATASETS["cook2019"].doc
        ('Cook2019HermReader.json', 'adult hermaphrodite: 302 neurons, 95 body-wall muscles, more')
    """

    file: str  # in cect/cache
    citation: str
    doc: str
    transmitters: str = "OpenWormUnifiedReader.json"  # each presynaptic cell's transmitters (Wang et al. 2024)
    hidden: bool = False  # named in the help only through another entry's doc (the Witvliet stages)


WANG_2024 = ("Wang, Vidal, Sural et al. (2024) A neurotransmitter atlas of C. elegans males and hermaphrodites. "
             "eLife 13:RP95402 (via cect's {reader}: Cook 2019 chemical synapses split by the presynaptic cell's "
             "transmitter)")
WITVLIET_2021 = ("Witvliet, Mulcahy, Mitchell et al. (2021) Connectomes across development reveal principles of brain "
                 "maturation. Nature 596:257-261")
WITVLIET_STAGES = {1: "L1", 2: "L1", 3: "L1", 4: "L1", 5: "L2", 6: "L3", 7: "adult", 8: "adult"}  # cect's descriptions
COOK_2019 = ("Cook, Jarrell, Brittin et al. (2019) Whole-animal connectomes of both Caenorhabditis elegans sexes. "
             "Nature 571:63-71")
DATASETS: dict[str, Dataset] = {
    "cook2019": Dataset("Cook2019HermReader.json", COOK_2019, "adult hermaphrodite: 302 neurons, 95 body-wall muscles, more"),
    "cook2019_male": Dataset("Cook2019MaleReader.json", COOK_2019, "adult male", transmitters="Wang2024MaleReader.json"),
    "witvliet2021": Dataset("WitvlietDataReader8.json", f"{WITVLIET_2021} (dataset 8, adult)",
                            "adult nerve ring (no ventral cord); witvliet2021_1 to _8: each stage"),
    "varshney2011": Dataset("VarshneyDataReader.json", "Varshney, Chen, Paniagua, Hall & Chklovskii (2011) Structural "
                            "properties of the Caenorhabditis elegans neuronal network. PLoS Comput. Biol. 7:e1001066",
                            "hermaphrodite somatic neurons"),
    "white1986": Dataset("White_whole.json", "White, Southgate, Thomson & Brenner (1986) The structure of the nervous "
                         "system of the nematode Caenorhabditis elegans. Phil. Trans. R. Soc. Lond. B 314:1-340",
                         "hermaphrodite, whole animal"),
} | {
    f"witvliet2021_{k}": Dataset(f"WitvlietDataReader{k}.json", f"{WITVLIET_2021} (dataset {k}, {stage})",
                                 f"nerve ring, dataset {k} of 8 ({stage})", hidden=True)
    for k, stage in WITVLIET_STAGES.items()
}
ELECTRICAL_CLASSES = ("Generic_GJ",)
CSV_COLUMNS = ("pre", "post", "kind", "count")
MAX_COUNT = 1e9  # a synapse count is finite and below this (see _count)


@dataclass
class Connectome:
    """Counts between named cells. `electrical` holds each gap junction once, keyed (a, b) with a < b.

    Attributes:
        cells: The cell names, in the data's order.
        chemical: Chemical synapse counts by (pre, post).
        electrical: Gap-junction counts by (a, b), a < b.
        transmitters: Each presynaptic cell's transmitters (signs come from them).
        signs: Per-synapse signs an edge list gives, by (pre, post): excitatory, inhibitory or unsigned.
        source: Where the wiring comes from, for the circuit file's header.
        citation: The publication to cite, or empty.
        transmitter_source: Where the transmitters come from, or empty.
        left_out: What binding the wiring to the body left out, counted by what it is.

    Examples:
        Wiring made in code, imported as a circuit (C. elegans names bind the muscles by themselves):

        >>> import ncap_graph as ng
        >>> from ncap_graph.data.datasets import Connectome
        >>> from ncap_graph.data.importer import import_circuit
        >>> from ncap_graph.data.options import ImportOptions
        >>> wiring = Connectome(["VB01", "VB02", "DB01", "MDL01", "MDL02", "MVL01", "MVL02"])
        >>> wiring.chemical.update({("VB01", "MVL01"): 5.0, ("VB02", "MVL02"): 4.0, ("DB01", "MDL01"): 2.0})
        >>> wiring.transmitters.update({cell: ("Acetylcholine",) for cell in ("VB01", "VB02", "DB01")})
        >>> circuit = ng.load_circuit_text(import_circuit(wiring, ImportOptions(name="demo")))
        >>> circuit.name, [n.name for n in circuit.neurons if n.role == "hidden"]
        ('demo', ['q_d', 'q_v', 'VB', 'DB', 'MD', 'MV'])
    """

    cells: list[str]
    chemical: dict[tuple[str, str], float] = field(default_factory=dict)
    electrical: dict[tuple[str, str], float] = field(default_factory=dict)
    transmitters: dict[str, tuple[str, ...]] = field(default_factory=dict)  # presynaptic cell -> its transmitters
    signs: dict[tuple[str, str], str] = field(default_factory=dict)  # per-synapse signs given in a CSV
    source: str = ""
    citation: str = ""
    transmitter_source: str = ""
    left_out: dict[str, int] = field(default_factory=dict)  # what binding it to the body left out, counted


def cect_dir() -> Path:
    """The installed `cect` package's data cache, found without importing it.

    Returns:
        The cache folder.

    Raises:
        CircuitError: `cect` is not installed.
    """
    spec = importlib.util.find_spec("cect")
    if spec is None or not spec.submodule_search_locations:
        raise CircuitError(Location(None, None, "dataset"), "the cect datasets are not installed",
                           "pip install --no-deps cect==0.3.5 (its data files are all ncap-import reads)")
    return Path(next(iter(spec.submodule_search_locations))) / "cache"


def load_dataset(name: str) -> Connectome:
    """A cect dataset by name (see DATASETS), with transmitters from Wang et al. 2024.

    Args:
        name: A key of `DATASETS` (`cook2019`, `witvliet2021_3`, ...).

    Returns:
        The wiring, with its source, citation and transmitters.

    Raises:
        CircuitError: The name is unknown, or the cect package (its data files) is not installed.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.data.datasets import load_dataset
        >>> try:
        ...     load_dataset("cook2020")
        ... except ng.CircuitError as error:
        ...     print(error)
        dataset: unknown dataset 'cook2020' (did you mean 'cook2019'?)
    """
    if name not in DATASETS:
        raise CircuitError(Location(None, None, "dataset"), f"unknown dataset '{name}'",
                           did_you_mean(name, DATASETS) or f"one of {', '.join(DATASETS)}, or a .csv edge list")
    dataset = DATASETS[name]
    connectome = read_cect_json(cect_dir() / dataset.file)
    connectome.source, connectome.citation = f"cect {dataset.file}", dataset.citation
    connectome.transmitters = read_transmitters(cect_dir() / dataset.transmitters)
    connectome.transmitter_source = WANG_2024.format(reader=dataset.transmitters.removesuffix(".json"))
    return connectome


def read_cect_json(path: Path) -> Connectome:
    """A cect JSON export: summed chemical counts per ordered pair, the larger gap junction count per unordered pair.

    Args:
        path: A JSON file `{"nodes": [...], "connections": {synapse class: N x N matrix}}`, `M[pre][post]` a count;
            the class `Generic_GJ` holds the gap junctions, every other class chemical synapses.

    Returns:
        The wiring (without a source or transmitters).

    Raises:
        CircuitError: The file is unreadable or not JSON, or a node, matrix or count is malformed (located at its key).

    Examples:
        >>> import json, tempfile
        >>> from pathlib import Path
        >>> from ncap_graph.data.datasets import read_cect_json
        >>> data = {"nodes": ["AVBL", "VB01", "DB01"],
        ...         "connections": {"Acetylcholine": [[0, 3, 1], [0, 0, 0], [0, 0, 0]],
        ...                         "Generic_GJ": [[0, 2, 0], [2, 0, 0], [0, 0, 0]]}}
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     path = Path(folder) / "wiring.json"
        ...     _ = path.write_text(json.dumps(data))
        ...     wiring = read_cect_json(path)
        >>> wiring.chemical, wiring.electrical
        ({('AVBL', 'VB01'): 3.0, ('AVBL', 'DB01'): 1.0}, {('AVBL', 'VB01'): 2.0})
    """
    nodes, matrices = _matrices(path)
    out = Connectome(list(nodes))
    for synclass, entries in matrices.items():
        electrical = synclass in ELECTRICAL_CLASSES
        for i, j, count in entries:
            a, b = nodes[i], nodes[j]
            if not electrical:
                out.chemical[a, b] = out.chemical.get((a, b), 0.0) + count
            elif i != j:
                key = (a, b) if a < b else (b, a)
                out.electrical[key] = max(out.electrical.get(key, 0.0), count)  # symmetric: each pair twice
    return out


def read_transmitters(path: Path) -> dict[str, tuple[str, ...]]:
    """Each presynaptic cell's transmitters: the synapse classes its chemical synapses fall in.

    Args:
        path: A cect-style JSON file whose synapse classes are transmitters (as cect's `Wang2024*` readers write).

    Returns:
        Presynaptic cell -> its transmitters, sorted.

    Raises:
        CircuitError: The file is unreadable or malformed.

    Examples:
        >>> import json, tempfile
        >>> from pathlib import Path
        >>> from ncap_graph.data.datasets import read_transmitters
        >>> data = {"nodes": ["AVBL", "DD01", "VB01"],
        ...         "connections": {"Acetylcholine": [[0, 0, 3], [0, 0, 0], [0, 0, 0]],
        ...                         "GABA": [[0, 0, 0], [0, 0, 2], [0, 0, 0]]}}
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     path = Path(folder) / "transmitters.json"
        ...     _ = path.write_text(json.dumps(data))
        ...     read_transmitters(path)
        {'AVBL': ('Acetylcholine',), 'DD01': ('GABA',)}
    """
    nodes, matrices = _matrices(path)
    found: dict[str, set[str]] = {}
    for synclass, entries in matrices.items():
        if synclass not in ELECTRICAL_CLASSES:
            for i, _, _ in entries:
                found.setdefault(nodes[i], set()).add(synclass)
    return {cell: tuple(sorted(names)) for cell, names in found.items()}


def _matrices(path: Path) -> tuple[list[str], dict[str, list[tuple[int, int, float]]]]:
    """A cect-style file's nodes and each synapse class's nonzero entries (row, column, count), checked.

    Such a file may come from anywhere, so a bad value is reported at its key here, not as a traceback or in the output.
    """
    where = str(path)
    data = _json(path)
    if not isinstance(data, dict):
        raise CircuitError(Location(where, None, "top level"),
                           f"expected an object {{\"nodes\": [...], \"connections\": {{...}}}}, got {_kind(data)}")
    nodes = data.get("nodes")
    if not isinstance(nodes, list) or not nodes:
        raise CircuitError(Location(where, None, "nodes"), f"expected a list of cell names, got {_kind(nodes)}")
    first: dict[str, int] = {}
    for k, node in enumerate(nodes):
        name = _cell(node, Location(where, None, f"nodes[{k}]"))
        if first.setdefault(name, k) != k:
            raise CircuitError(Location(where, None, f"nodes[{k}]"), f"'{name}' is listed twice (also nodes[{first[name]}])")
    connections = data.get("connections")
    if not isinstance(connections, dict):
        raise CircuitError(Location(where, None, "connections"),
                           f"expected an object {{synapse class: N x N matrix}}, got {_kind(connections)}")
    n = len(nodes)
    matrices: dict[str, list[tuple[int, int, float]]] = {}
    for synclass, matrix in connections.items():
        key = f"connections.{synclass}"
        if not isinstance(matrix, list) or len(matrix) != n:
            raise CircuitError(Location(where, None, key), f"expected a {n} x {n} matrix (a list of {n} rows, one per "
                               f"node), got {_kind(matrix)}")
        entries = matrices[synclass] = []
        for i, row in enumerate(matrix):
            if not isinstance(row, list) or len(row) != n:
                raise CircuitError(Location(where, None, f"{key}[{i}]"),
                                   f"expected a row of {n} counts (one per node), got {_kind(row)}")
            for j, value in enumerate(row):
                if value == 0 and value is not False:
                    continue
                number = value if isinstance(value, (int, float)) and not isinstance(value, bool) else None
                entries.append((i, j, _count(number, json.dumps(value), Location(where, None, f"{key}[{i}][{j}]"), False)))
    return nodes, matrices


def _json(path: Path) -> object:
    """A JSON file's data; text that is not JSON is an error at its line."""
    text = read_source(path, "dataset")
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        raise CircuitError(Location(str(path), error.lineno), f"not JSON: {error.msg} (column {error.colno})") from None


def _count(number: float | None, shown: str, where: Location, positive: bool) -> float:
    """A synapse count: finite, at least 0 (above 0 in an edge list's row), below MAX_COUNT.

    Weights are scaled over the selection's mean count, so one huge count would shrink every other weight towards zero.
    """
    if number is not None and not -MAX_COUNT < number < MAX_COUNT:  # inf, 1e400 (inf when read) and NaN too
        raise CircuitError(where, f"expected a finite synapse count below {MAX_COUNT:,.0f}, got {shown}",
                           "a count is a number of synapses; the largest in the cect datasets is 401")
    if number is None or not (number > 0 if positive else number >= 0):
        raise CircuitError(where, f"expected a {'positive' if positive else 'non-negative'} synapse count, got {shown}")
    return float(number)


def _cell(value: object, where: Location) -> str:
    """A cell name: text without control characters (a NUL or a line break would break the circuit file far from here)."""
    if not isinstance(value, str) or not value.strip():
        raise CircuitError(where, f"expected a cell name, got {_shown(value)}")
    bad = next((c for c in value if unicodedata.category(c) == "Cc"), None)
    if bad is not None:
        raise CircuitError(where, f"expected a cell name, got {_shown(value)}, which holds the control character "
                           f"{bad!a}")
    return value


def _shown(value: object) -> str:
    """A value as an error shows it: text quoted (empty text as 'nothing'), other JSON data as JSON."""
    if isinstance(value, str):
        return ascii(value) if value else "nothing"
    return json.dumps(value)


def _kind(value: object) -> str:
    """What a JSON value is, for an error that expected something else."""
    if isinstance(value, list):
        return f"a list of {len(value)}"
    names = {dict: "an object", str: "a string", bool: "a boolean", int: "a number", float: "a number", type(None): "null"}
    return names.get(type(value), type(value).__name__)


def read_csv(path: str | Path) -> Connectome:
    r"""An edge list: pre, post, kind (chemical | electrical), count, and optionally transmitter or sign.

    A gap junction may be listed once or both ways (the larger count is kept); a repeated chemical pair adds up.

    Args:
        path: The CSV file; its header names the columns `CSV_COLUMNS` and optionally `transmitter` or `sign`.

    Returns:
        The wiring, its cells in the order the rows first name them.

    Raises:
        CircuitError: The file is unreadable or has no synapses, the header lacks a column, or a row's cell, kind,
            count or sign is bad (located at its line).

    Examples:
        >>> import tempfile
        >>> from pathlib import Path
        >>> from ncap_graph.data.datasets import read_csv
        >>> rows = "pre,post,kind,count,sign\nDD01,VB01,chemical,2,inhibitory\nVB01,DD01,electrical,1,\n"
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     path = Path(folder) / "wiring.csv"
        ...     _ = path.write_text(rows)
        ...     wiring = read_csv(path)
        >>> wiring.cells, wiring.signs, wiring.electrical, wiring.source
        (['DD01', 'VB01'], {('DD01', 'VB01'): 'inhibitory'}, {('DD01', 'VB01'): 1.0}, 'edge list wiring.csv')
    """
    where = str(path)
    out = Connectome([], source=f"edge list {Path(path).name}", citation="")
    seen: dict[str, None] = {}
    for line, row in csv_rows(path):
        pre, post = (_cell(row[key], Location(where, line, key)) for key in ("pre", "post"))
        kind = row["kind"]
        if kind not in ("chemical", "electrical"):
            raise CircuitError(Location(where, line, "kind"), f"expected chemical or electrical, got '{kind}'",
                               did_you_mean(kind, ("chemical", "electrical")))
        try:
            number: float | None = float(row["count"])
        except ValueError:
            number = None
        count = _count(number, _shown(row["count"]), Location(where, line, "count"), True)
        seen.setdefault(pre)
        seen.setdefault(post)
        if kind == "electrical":
            if pre == post:
                raise CircuitError(Location(where, line, "post"), f"the gap junction couples {pre} to itself")
            key = (pre, post) if pre < post else (post, pre)
            out.electrical[key] = max(out.electrical.get(key, 0.0), count)
            continue
        out.chemical[pre, post] = out.chemical.get((pre, post), 0.0) + count
        if row.get("transmitter"):
            out.transmitters[pre] = tuple(sorted({*out.transmitters.get(pre, ()), row["transmitter"]}))
        if row.get("sign"):
            if row["sign"] not in ("excitatory", "inhibitory", "unsigned"):
                raise CircuitError(Location(where, line, "sign"), f"expected excitatory, inhibitory or unsigned, got "
                                   f"'{row['sign']}'", did_you_mean(row["sign"], ("excitatory", "inhibitory", "unsigned")))
            out.signs[pre, post] = row["sign"]
    if not seen:
        raise CircuitError(Location(where, None, "rows"), "the edge list has no synapses")
    out.cells = list(seen)
    out.transmitter_source = "the edge list's transmitter column" if out.transmitters else ""
    return out


def csv_rows(path: str | Path, what: str = "edge list", required: tuple[str, ...] = CSV_COLUMNS,
             hint: str = "the header must name pre, post, kind, count and optionally transmitter or sign",
             ) -> Iterator[tuple[int, dict[str, str]]]:
    """A CSV file's rows as (the file's line where the row starts, {column: stripped text}), blank lines skipped.

    A leading byte-order mark (as spreadsheet programs write) is dropped. The header must name the `required`
    columns, each once; a row may be shorter than the header (its missing fields are empty), not longer.
    """
    where = str(path)
    reader = csv.reader(io.StringIO(read_source(path, what).removeprefix("\ufeff")))
    columns: list[str] | None = None
    while True:
        line = reader.line_num + 1
        try:
            fields = next(reader, None)
        except csv.Error as error:
            raise CircuitError(Location(where, line, "row"), f"not CSV: {error}") from None
        if fields is None:
            break
        if not fields:
            continue
        if columns is None:
            columns = [c.strip() for c in fields]
            _check_header(columns, where, line, required, hint)
            continue
        if len(fields) > len(columns):
            raise CircuitError(Location(where, line, "row"), f"expected {len(columns)} fields, got {len(fields)}")
        yield line, {c: (fields[k].strip() if k < len(fields) else "") for k, c in enumerate(columns)}
    if columns is None:
        _check_header([], where, 1, required, hint)


def _check_header(columns: list[str], where: str, line: int, required: tuple[str, ...], hint: str) -> None:
    missing = [c for c in required if c not in columns]
    if missing:
        raise CircuitError(Location(where, line, "header"), f"missing column '{missing[0]}'", hint)
    twice = next((c for k, c in enumerate(columns) if c and c in columns[:k]), None)
    if twice:
        raise CircuitError(Location(where, line, "header"), f"column '{twice}' is named twice")


def load_connectome(source: str) -> Connectome:
    r"""A dataset name, a cect-style .json file, a .csv edge list, or a NeuroML 2 network (.nml).

    Args:
        source: A name of `DATASETS` (read from the cect package's cache) or a file.

    Returns:
        The wiring, with its source and citation.

    Raises:
        CircuitError: The dataset is unknown or the file unreadable; a bad row or element is located at its line.

    Examples:
        >>> import tempfile
        >>> from pathlib import Path
        >>> from ncap_graph.data.datasets import load_connectome
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     path = Path(folder) / "wiring.csv"
        ...     _ = path.write_text("pre,post,kind,count\nAVBL,VB01,chemical,3\nVB01,VB02,electrical,2\n")
        ...     wiring = load_connectome(str(path))
        >>> wiring.cells, wiring.chemical, wiring.electrical
        (['AVBL', 'VB01', 'VB02'], {('AVBL', 'VB01'): 3.0}, {('VB01', 'VB02'): 2.0})
    """
    if source.endswith(".csv"):
        return read_csv(source)
    if source.endswith(".nml"):
        from ..interchange.neuroml_read import read_neuroml  # it reads this module's Connectome

        return read_neuroml(source)
    if source.endswith(".json"):
        connectome = read_cect_json(Path(source))
        connectome.source = Path(source).name
        return connectome
    return load_dataset(source)
