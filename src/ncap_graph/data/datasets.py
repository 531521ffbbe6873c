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
from dataclasses import dataclass, field
from pathlib import Path

from ..language.errors import CircuitError
from ..language.source import read_source
from ..plumbing import Location, did_you_mean


@dataclass(frozen=True)
class Dataset:
    file: str  # in cect/cache
    citation: str
    doc: str


WANG_2024 = ("Wang, Vidal, Sural et al. (2024) A neurotransmitter atlas of C. elegans males and hermaphrodites. "
             "eLife 13:RP95402 (via cect's OpenWormUnifiedReader: Cook 2019 chemical synapses split by the presynaptic "
             "cell's transmitter)")
COOK_2019 = ("Cook, Jarrell, Brittin et al. (2019) Whole-animal connectomes of both Caenorhabditis elegans sexes. "
             "Nature 571:63-71")
DATASETS: dict[str, Dataset] = {
    "cook2019": Dataset("Cook2019HermReader.json", COOK_2019, "adult hermaphrodite: 302 neurons, 95 body-wall muscles, more"),
    "cook2019_male": Dataset("Cook2019MaleReader.json", COOK_2019, "adult male"),
    "witvliet2021": Dataset("WitvlietDataReader8.json", "Witvliet, Mulcahy, Mitchell et al. (2021) Connectomes across "
                            "development reveal principles of brain maturation. Nature 596:257-261 (dataset 8, adult)",
                            "adult nerve ring (no ventral cord)"),
    "varshney2011": Dataset("VarshneyDataReader.json", "Varshney, Chen, Paniagua, Hall & Chklovskii (2011) Structural "
                            "properties of the Caenorhabditis elegans neuronal network. PLoS Comput. Biol. 7:e1001066",
                            "hermaphrodite somatic neurons"),
    "white1986": Dataset("White_whole.json", "White, Southgate, Thomson & Brenner (1986) The structure of the nervous "
                         "system of the nematode Caenorhabditis elegans. Phil. Trans. R. Soc. Lond. B 314:1-340",
                         "hermaphrodite, whole animal"),
}
TRANSMITTER_FILE = "OpenWormUnifiedReader.json"
ELECTRICAL_CLASSES = ("Generic_GJ",)
CSV_COLUMNS = ("pre", "post", "kind", "count")


@dataclass
class Connectome:
    """Counts between named cells. `electrical` holds each gap junction once, keyed (a, b) with a < b."""

    cells: list[str]
    chemical: dict[tuple[str, str], float] = field(default_factory=dict)
    electrical: dict[tuple[str, str], float] = field(default_factory=dict)
    transmitters: dict[str, tuple[str, ...]] = field(default_factory=dict)  # presynaptic cell -> its transmitters
    signs: dict[tuple[str, str], str] = field(default_factory=dict)  # per-synapse signs given in a CSV
    source: str = ""
    citation: str = ""
    transmitter_source: str = ""


def cect_dir() -> Path:
    """The installed `cect` package's data cache, found without importing it."""
    spec = importlib.util.find_spec("cect")
    if spec is None or not spec.submodule_search_locations:
        raise CircuitError(Location(None, None, "dataset"), "the cect datasets are not installed",
                           "pip install --no-deps cect==0.3.5 (its data files are all ncap-import reads)")
    return Path(next(iter(spec.submodule_search_locations))) / "cache"


def load_dataset(name: str) -> Connectome:
    """A cect dataset by name (see DATASETS), with transmitters from Wang et al. 2024."""
    if name not in DATASETS:
        raise CircuitError(Location(None, None, "dataset"), f"unknown dataset '{name}'",
                           did_you_mean(name, DATASETS) or f"one of {', '.join(DATASETS)}, or a .csv edge list")
    dataset = DATASETS[name]
    connectome = read_cect_json(cect_dir() / dataset.file)
    connectome.source, connectome.citation = f"cect {dataset.file}", dataset.citation
    connectome.transmitters = read_transmitters(cect_dir() / TRANSMITTER_FILE)
    connectome.transmitter_source = WANG_2024
    return connectome


def read_cect_json(path: Path) -> Connectome:
    data = _json(path)
    cells = data["nodes"]
    out = Connectome(list(cells))
    for synclass, matrix in data["connections"].items():
        electrical = synclass in ELECTRICAL_CLASSES
        for i, row in enumerate(matrix):
            for j, count in enumerate(row):
                if not count:
                    continue
                if electrical:
                    if i != j:
                        key = (cells[i], cells[j]) if cells[i] < cells[j] else (cells[j], cells[i])
                        out.electrical[key] = max(out.electrical.get(key, 0.0), float(count))  # symmetric: each pair twice
                else:
                    out.chemical[cells[i], cells[j]] = out.chemical.get((cells[i], cells[j]), 0.0) + float(count)
    return out


def read_transmitters(path: Path) -> dict[str, tuple[str, ...]]:
    """Each presynaptic cell's transmitters: the synapse classes its chemical synapses fall in."""
    data = _json(path)
    found: dict[str, set[str]] = {}
    for synclass, matrix in data["connections"].items():
        if synclass in ELECTRICAL_CLASSES:
            continue
        for i, row in enumerate(matrix):
            if any(row):
                found.setdefault(data["nodes"][i], set()).add(synclass)
    return {cell: tuple(sorted(names)) for cell, names in found.items()}


def _json(path: Path) -> dict:
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
        if not isinstance(data.get("nodes"), list) or not isinstance(data.get("connections"), dict):
            raise ValueError("expected {'nodes': [...], 'connections': {...}}")
        return data
    except (OSError, ValueError) as error:
        raise CircuitError(Location(str(path), None, "dataset"), f"cannot read the dataset: {error}") from None


def read_csv(path: str | Path) -> Connectome:
    """An edge list: pre, post, kind (chemical | electrical), count, and optionally transmitter or sign.

    A gap junction may be listed once or both ways (the larger count is kept); a repeated chemical pair adds up.
    """
    text = read_source(path, "edge list")
    where = str(path)
    reader = csv.DictReader(io.StringIO(text))
    columns = [c.strip() for c in reader.fieldnames or []]
    missing = [c for c in CSV_COLUMNS if c not in columns]
    if missing:
        raise CircuitError(Location(where, 1, "header"), f"missing column '{missing[0]}'",
                           f"the header must name {', '.join(CSV_COLUMNS)} and optionally transmitter or sign")
    out = Connectome([], source=f"edge list {Path(path).name}", citation="")
    seen: dict[str, None] = {}
    for line, raw in enumerate(reader, start=2):
        row = {k.strip(): (v or "").strip() for k, v in raw.items() if k is not None}
        if None in raw:
            raise CircuitError(Location(where, line, "row"), f"expected {len(columns)} fields, got more")
        pre, post, kind = row["pre"], row["post"], row["kind"]
        for key in ("pre", "post"):
            if not row[key]:
                raise CircuitError(Location(where, line, key), f"expected a cell name in column '{key}', got nothing")
        if kind not in ("chemical", "electrical"):
            raise CircuitError(Location(where, line, "kind"), f"expected chemical or electrical, got '{kind}'",
                               did_you_mean(kind, ("chemical", "electrical")))
        try:
            count = float(row["count"])
        except ValueError:
            count = -1.0
        if not count > 0:
            raise CircuitError(Location(where, line, "count"), f"expected a positive synapse count, got '{row['count']}'")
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


def load_connectome(source: str) -> Connectome:
    """A dataset name, a cect-style .json file, or a .csv edge list."""
    if source.endswith(".csv"):
        return read_csv(source)
    if source.endswith(".json"):
        connectome = read_cect_json(Path(source))
        connectome.source = Path(source).name
        return connectome
    return load_dataset(source)
