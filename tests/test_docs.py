"""The documentation runs as printed: every example of README.md and docs/*.md, and the site builds with --strict.

The convention (docs/contributing.md, "Documentation examples"), by a fenced block's language:
- `python`: executed, in page order, in one namespace per page;
- `console`: each `$ COMMAND` line is run; the lines after it are its expected output (stdout and stderr);
- `bash`: each command is run and must succeed;
- `yaml`: parsed, or, with a first line `# file: NAME`, written to NAME (as printed, mistakes included);
- `csv`: with a first line `# file: NAME`, the lines after it written to NAME;
- anything else (`text`): shown only.
A page runs in a scratch directory holding copies of connectomes/ and sweeps/ and empty docs/ and out/.
`ncap-*` commands run in this process through their console-script entry points; others run as programs.
Commands that train or score many episodes run with tiny budgets (`shrunk`): after the first on a page,
expected outputs are compared with their numbers masked.
"""

from __future__ import annotations

import io
import os
import re
import shlex
import shutil
import subprocess
import sys
from contextlib import redirect_stderr, redirect_stdout
from importlib.metadata import entry_points
from pathlib import Path

import pytest
import yaml

from conftest import ROOT

PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
SCRIPTS = {e.name: e for e in entry_points(group="console_scripts") if e.name.startswith("ncap-")}
README_HEAD = """\
# ncap-graph

```bash
bash scripts/demo.sh    # set up, compile the swimmer circuit, train it (CMA-ES, 1e5 steps), evaluate, video + diagram
bash scripts/test.sh    # set up, then lint (ruff) and run the test suite (pytest)
```
"""  # CI's own commands (.ci/run runs the second): the docs test runs neither
FENCE = re.compile(r"^```([\w-]*)[^\n]*\n(.*?)^```[ \t]*$", re.S | re.M)
NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?")
# option -> tiny value, and options added; keyed by command (an ncap-* name or a bench/ script)
SHRINK: dict[str, tuple[dict[str, str], tuple[str, ...]]] = {
    "ncap-train": ({"--steps": "80", "--epoch-steps": "40", "--test-episodes": "1", "--time-limit": "0.3"},
                   ("--no-progress", "--set", "workers=0")),
    "ncap-eval": ({"--episodes": "1", "--workers": "0"}, ()),
    "ncap-lesion": ({"--episodes": "1"}, ()),
    "ncap-plot-paths": ({"--episodes": "2"}, ()),
    "ncap-plot-activity": ({"--steps": "0:10"}, ()),  # a shrunk run's episodes are 10 steps long
    "bench/forward.py": ({"--seconds": "0.01", "--repeats": "1"}, ()),
    "bench/scale.py": ({"--joints": "30"}, ("--no-probe",)),
    "bench/body_limits.py": ({"--generations": "1", "--episodes": "1"}, ()),
    "bench/start_limit.py": ({"--generations": "1", "--poses": "1", "--steps": "5"}, ()),
}


def blocks(page: Path) -> list[tuple[str, str]]:
    """(language, text) of each fenced block that starts at the margin."""
    return [(m.group(1), m.group(2)) for m in FENCE.finditer(page.read_text(encoding="utf-8"))]


def commands(text: str) -> list[str]:
    """A block's logical lines (backslash continuations joined), comments and blank lines dropped."""
    text = re.sub(r"\\\n\s*", " ", text)
    return [line for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#")]


def shrink(argv: list[str], scratch: Path) -> bool:
    """Cut a command's budgets in place (see SHRINK; a sweep file is rewritten); True if anything was cut."""
    key = argv[1] if argv[0] == "python" else argv[0]
    if argv[0] == "ncap-sweep" and (scratch / argv[1]).is_file() and "--dry-run" not in argv:
        shrink_sweep(scratch / argv[1])
        return True
    if key not in SHRINK:
        return False
    values, extra = SHRINK[key]
    resume = key == "ncap-train" and "--resume" in argv  # a run resumes as configured: --steps alone may change
    for option, value in values.items():
        if option in argv:
            argv[argv.index(option) + 1] = value
        elif not resume:
            argv += [option, value]
    argv += ["--no-progress"] if resume else extra
    return True


def shrink_sweep(path: Path) -> None:
    """Tiny runs, one seed, each case's own axes at their first value, and a small transfer evaluation."""
    data = yaml.safe_load(path.read_text())
    env = {**data["base"].get("env", {}), "time_limit": 0.3}
    data["base"] |= {"steps": 80, "epoch_steps": 40, "test_episodes": 1, "env": env}
    data["seeds"] = 1 if isinstance(data.get("seeds", 1), int) else data["seeds"][:1]
    for case in data.get("cases", []):
        case["grid"] = {axis: values[:1] for axis, values in case.get("grid", {}).items()}
    if "summary" in data:
        data["summary"]["budgets"] = [40]
    if "evaluate" in data:
        data["evaluate"] |= {"episodes": 1, "links": data["evaluate"]["links"][:2]}
    path.write_text(yaml.safe_dump(data, sort_keys=False))


def run(command: str, scratch: Path) -> tuple[int, str, bool]:
    """Run one command line in `scratch`: its exit code, its output (stdout and stderr) and whether it was shrunk."""
    pipeline = [shlex.split(part, comments=True) for part in command.split(" | ")]
    argv, downstream = pipeline[0], pipeline[1:]
    shrunk = shrink(argv, scratch)
    if argv[0] in SCRIPTS:
        code, out, err = run_entry_point(argv)
    else:
        program = [sys.executable, str(ROOT / argv[1]), *argv[2:]] if argv[0] == "python" else argv  # bench/ beside tests/
        done = subprocess.run(program, cwd=scratch, capture_output=True, text=True)
        code, out, err = done.returncode, done.stdout, done.stderr
    for program in downstream:  # a pipe into another program: it reads the command's stdout
        done = subprocess.run(program, cwd=scratch, input=out, capture_output=True, text=True)
        code, out, err = code or done.returncode, done.stdout, err + done.stderr
    if shrunk:  # a budget cut to a part of a generation: the run's note that it trains whole rounds is the cut's
        err = "".join(line for line in err.splitlines(keepends=True) if "trains in whole rounds of" not in line)
    return code, out + err, shrunk


def run_entry_point(argv: list[str]) -> tuple[int, str, str]:
    """An ncap-* console script called in this process, as the shell would call it."""
    main = SCRIPTS[argv[0]].load()
    out, err = io.StringIO(), io.StringIO()
    saved = sys.argv
    sys.argv = argv
    try:
        with redirect_stdout(out), redirect_stderr(err):
            main()
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    finally:
        sys.argv = saved
    return code, out.getvalue(), err.getvalue()


def lines(text: str, masked: bool) -> list[str]:
    rows = [line.rstrip() for line in text.strip("\n").splitlines()]
    if masked:
        rows = [" ".join(NUMBER.sub("#", line).split()) for line in rows]
    return rows


def console(text: str) -> list[tuple[str, str]]:
    """(command, expected output) of each `$ ` line of a console block."""
    pairs: list[tuple[str, list[str]]] = []
    for line in re.sub(r"\\\n\s*", " ", text).splitlines():
        if line.startswith("$ "):
            pairs.append((line[2:], []))
        else:
            pairs[-1][1].append(line)
    return [(command, "\n".join(expected)) for command, expected in pairs]


def scratch_directory(path: Path) -> Path:
    for folder in ("connectomes", "sweeps"):
        shutil.copytree(ROOT / folder, path / folder)
    (path / "docs").mkdir()
    (path / "out").mkdir()
    return path


@pytest.mark.parametrize("page", PAGES, ids=[p.relative_to(ROOT).as_posix() for p in PAGES])
def test_page_examples_run_as_printed(page, tmp_path, monkeypatch):
    scratch = scratch_directory(tmp_path)
    monkeypatch.chdir(scratch)
    monkeypatch.setenv("COLUMNS", "100")  # argparse wraps --help at the terminal's width
    namespace: dict = {"__name__": "__docs__"}
    masked = False
    for number, (language, text) in enumerate(blocks(page), 1):
        where = f"{page.name}, block {number} ({language})"
        if language == "python":
            exec(compile(text, where, "exec"), namespace)
        elif language == "yaml":
            name = re.match(r"# file: (\S+)\n", text)
            if name:
                (scratch / name.group(1)).write_text(text)  # as printed: a page may show a broken file on purpose
            else:
                yaml.safe_load(text)
        elif language == "csv" and (name := re.match(r"# file: (\S+)\n", text)):
            (scratch / name.group(1)).write_text(text[name.end():])
        elif language in ("console", "bash"):
            checks = console(text) if language == "console" else [(c, None) for c in commands(text)]
            for command, expected in checks:
                if command.startswith("bash scripts/"):
                    continue  # the project's own entry points (README_HEAD): minutes each, and CI runs them
                code, output, shrunk = run(command, scratch)
                masked = masked or shrunk
                if expected is None or not expected.startswith("error:"):
                    assert code == 0, f"{where}: `{command}` exited {code}:\n{output[-3000:]}"
                if expected is not None:
                    assert lines(output, masked) == lines(expected, masked), f"{where}: `{command}` printed\n{output}"


def test_readme_is_short_starts_with_the_two_commands_and_links_into_the_docs():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert len(text) <= 12_000
    assert text.startswith(README_HEAD)
    links = re.findall(r"\]\(((?:docs|notebooks)/[^)#]+)", text)
    assert links and all((ROOT / link).exists() for link in links), [link for link in links if not (ROOT / link).exists()]


def test_every_command_has_its_help_in_the_command_reference():
    helped = {command.split()[0] for language, text in blocks(ROOT / "docs" / "cli.md") if language == "console"
              for command, _ in console(text) if command.endswith(" --help")}
    assert helped == set(SCRIPTS)


def test_the_site_builds_strictly(tmp_path):
    """Served under a subpath (NCAP_SITE_URL) with a repository (NCAP_REPO_URL): 404 page and header follow."""
    published = {"NCAP_SITE_URL": "https://example.org/docs/ncap-graph/", "NCAP_REPO_URL": "https://example.org/code"}
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                          cwd=ROOT, capture_output=True, text=True,
                          env={**os.environ, "NO_MKDOCS_2_WARNING": "1", **published})
    assert done.returncode == 0, done.stderr[-5000:]
    missing_page = (tmp_path / "site" / "404.html").read_text()
    assert 'href="/docs/ncap-graph/assets/' in missing_page  # its styles load from any depth under the subpath
    assert 'href="https://example.org/code"' in (tmp_path / "site" / "index.html").read_text()
    reference = (tmp_path / "site" / "api" / "ncap_graph" / "index.html").read_text()
    for section in ("Parameters:", "Returns:", "Raises:", "Attributes:", "Examples:"):  # Google docstrings, rendered
        assert section in reference, section


MAP_HEADER = re.compile(r"map: (.+?) {2,}a: (per joint|single) {2,}b: (per joint|single)$")


def map_drawing(header: str, joints: int = 4) -> str:
    """Which instances of `a` a map connects to which of `b` (● a synapse), from the compiler's instanced graph."""
    from ncap_graph import instantiate, load_circuit_data

    spec, pre, post = MAP_HEADER.match(header).groups()
    per = {"per joint": {"per": "joint"}, "single": {}}
    neurons = {
        "a": {"role": "input", **per[pre], **({"source": "joint_angle"} if pre == "per joint" else {"source": "control"})},
        "b": {"role": "hidden", **per[post]},
        "q": {"role": "input", "per": "joint", "source": "joint_angle"},
        "out": {"role": "output", "per": "joint"},
    }
    synapses = [{"from": "a", "to": "b", "map": yaml.safe_load(spec), "weight": 1}, {"from": "b", "to": "out", "weight": 1},
                {"from": "q", "to": "out", "weight": 1}]  # every output reached, whatever the map
    graph = instantiate(load_circuit_data({"neurons": neurons, "synapses": synapses}), joints).to_networkx()
    names = {side: [f"{side}[{i}]" for i in range(joints)] if kind == "per joint" else [side]
             for side, kind in (("a", pre), ("b", post))}
    rows = [header, " " * 6 + "".join(b.center(6) for b in names["b"])]
    rows += [a.ljust(6) + "".join(("●" if graph.has_edge(a, b) else "·").center(6) for b in names["b"]) for a in names["a"]]
    return "\n".join(row.rstrip() for row in rows)


def test_index_map_drawings_are_what_the_compiler_connects():
    page = ROOT / "docs" / "language.md"
    drawings = [text for language, text in blocks(page) if language == "text" and text.startswith("map: ")]
    assert len(drawings) >= 7
    for text in drawings:
        assert text.rstrip("\n") == map_drawing(text.splitlines()[0])


def test_every_listed_error_message_is_one_the_code_can_print():
    """The language reference's table of messages: each piece between placeholders (…) is in the source."""
    source = "".join(p.read_text() for p in (ROOT / "src" / "ncap_graph").rglob("*.py"))
    source = re.sub(r"\{[^{}]*\}", "…", re.sub(r"\"\s*\n\s*f?\"", "", source))  # joined literals, fields as …
    source = source.replace("……", "…")
    table = (ROOT / "docs" / "language.md").read_text().split("Every message, by kind")[1]
    messages = re.findall(r"`([^`]+)`", table)
    assert len(messages) > 50
    for message in messages:
        for piece in message.split("…"):
            assert piece.strip(" .") in source, f"{message!r}: {piece!r} is in no message of src/ncap_graph"


def test_study_results_are_the_studies_own_numbers():
    """Every `mean ± CI` of the results page's ablation and transfer-study tables, and of the README's results, is in
    the studies' reports."""
    page = (ROOT / "docs" / "results.md").read_text().replace("−", "-")
    ablations, transfer = page.split("## Ablations")[1].split("## Transfer")
    transfer = transfer.split("## Navigation")[0]
    for section, study in ((ablations, "ablations"), (transfer, "transfer")):
        report = (ROOT / "studies" / study / "report.md").read_text()
        numbers = re.findall(r"[-+]?\d+\.\d ± \d+\.\d", section)
        assert len(numbers) >= 12
        for number in numbers:
            assert number.lstrip("+") in report, f"{number} is not in studies/{study}/report.md"
    reports = "".join((ROOT / "studies" / study / "report.md").read_text() for study in ("ablations", "transfer"))
    headline = (ROOT / "README.md").read_text().split("## Results")[1].split("## Documentation")[0]
    assert all(n in reports for n in re.findall(r"\d+\.\d ± \d+\.\d", headline)), "the README's results are the studies'"


def test_every_algorithm_setting_is_documented_with_its_default():
    """The training page's table of each algorithm lists every field of its config dataclass, with its default."""
    import dataclasses

    from rl.trainer import ALGORITHMS

    page = (ROOT / "docs" / "training.md").read_text()
    for key in ("cmaes", "es", "ppo", "ddpg"):
        section = re.search(rf"^### .*\(`{key}`.*?\n(.*?)(?=^#)", page, re.S | re.M).group(1)
        rows = dict(re.findall(r"^\| `(\w+)` \| (.+?) \|", section, re.M))
        configs = [ALGORITHMS[key][1], *([ALGORITHMS["d4pg"][1]] if key == "ddpg" else [])]
        for config in configs:
            defaults = {f.name: f.default if f.default is not dataclasses.MISSING else f.default_factory()
                        for f in dataclasses.fields(config)}
            assert set(rows) == set(defaults), f"{key}: documented {sorted(rows)}"
            for name, value in defaults.items():
                documented = re.findall(r"`([^`]+)`", rows[name])
                shown = documented[documented.index("d4pg") + 1] if config is not configs[0] and "d4pg" in documented \
                    else documented[0]
                assert shown == str(value), f"{config.__name__}.{name}: documented {shown}, default {value}"


def _counts(name: str) -> dict[str, int]:
    """What the docs say of a shipped imported circuit, from the file and its compiled 6-link body."""
    from ncap_graph import compile_circuit, load_circuit

    circuit = load_circuit(ROOT / "connectomes" / f"{name}.yaml")
    compiled = compile_circuit(circuit, joints=5)
    muscles = [n for n in circuit.neurons if n.name in ("MD", "MV")]
    pairs = {kind: len({(s.pre, s.post) for s in circuit.synapses if s.kind == kind and s.map.kind == "contacts"})
             for kind in ("chemical", "electrical")}
    return {"neurons": sum(len(n.cells) for n in circuit.neurons if n.cells and n not in muscles),
            "muscles": sum(len(n.cells) for n in muscles), "classes": sum(1 for n in circuit.neurons if n.cells),
            "chemical": pairs["chemical"], "electrical": pairs["electrical"], "units": len(compiled.instance.neurons),
            "synapses": len(compiled.instance.synapses), "gaps": len(compiled.instance.gap_junctions),
            "parameters": len(compiled.plan.parameters)}


@pytest.mark.parametrize("name", ["celegans_motor", "celegans_cook2019"])
def test_the_counts_the_docs_give_of_the_shipped_connectomes_are_the_files(name):
    """Numbers written in prose drift: each one stated of these files is computed here from the file itself."""
    c = _counts(name)
    header = (f"# {c['neurons']} neurons and {c['muscles']} muscles in {c['classes']} classes; {c['chemical']} chemical "
              f"and {c['electrical']} electrical class pairs from data")
    assert header in (ROOT / "connectomes" / f"{name}.yaml").read_text()
    row = f"| {c['units']:,} | {c['synapses']:,} | {c['gaps']:,} | {c['parameters']:,} |"
    assert re.search(rf"^\| `{name}\.yaml` \|.*{re.escape(row)}$", (ROOT / "docs" / "connectomes.md").read_text(), re.M)
    readme = (ROOT / "README.md").read_text()
    if name == "celegans_motor":
        assert (f"({c['neurons']} neurons and {c['muscles']} muscles in {c['classes']} classes, {c['parameters']} "
                "parameters)") in readme
        assert f"the {c['electrical']} electrical class pairs" in (ROOT / "docs" / "connectomes.md").read_text()
    else:
        assert f"{c['units']} units, {c['synapses']:,} synapses, {c['gaps']} gap junctions" in readme
        assert f"{c['parameters']} parameters" in readme
