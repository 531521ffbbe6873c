"""The code's shape: sizes a reader can hold, no import cycle, and the seams between the packages.

The size limits count code: docstrings (the API reference's arguments, returns and examples) are not counted, so
documenting a function in full never forces it apart.
"""

import ast
from pathlib import Path

import networkx as nx

SRC = Path(__file__).resolve().parent.parent / "src"
LIMITS = {"file": 500, "class": 300, "function": 60}


def _modules() -> dict[str, Path]:
    modules = {}
    for path in SRC.rglob("*.py"):
        parts = path.relative_to(SRC).with_suffix("").parts
        modules[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return modules


def _is_type_checking(node: ast.stmt) -> bool:
    return isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)


def _imports(name: str, path: Path, modules: dict[str, Path]) -> set[str]:
    """The project modules `name` imports at module level (not in functions, not for type checking only)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    pending = [n for n in ast.parse(path.read_text()).body if not _is_type_checking(n)]
    while pending:
        node = pending.pop()
        if isinstance(node, (ast.If, ast.Try)):
            pending += [n for n in ast.iter_child_nodes(node) if isinstance(n, ast.stmt)]
        elif isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name in modules}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, *([base] if base else [])])
            for alias in node.names:
                target = f"{base}.{alias.name}"
                found.add(target if target in modules else base)
    return {m for m in found if m in modules and m != name}


def _docstring_lines(node: ast.AST) -> int:
    """Lines of the docstrings in `node`: its own and those of the classes and functions inside it."""
    lines = 0
    for inner in ast.walk(node):
        if isinstance(inner, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef) and inner.body:
            first = inner.body[0]
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) and isinstance(
                    first.value.value, str):
                lines += first.end_lineno - first.lineno + 1
    return lines


def test_no_source_file_class_or_function_is_too_long():
    too_long = []
    for path in sorted(SRC.rglob("*.py")):
        text = path.read_text()
        where = path.relative_to(SRC)
        tree = ast.parse(text)
        if text.count("\n") - _docstring_lines(tree) > LIMITS["file"]:
            too_long.append(f"{where}: {text.count(chr(10)) - _docstring_lines(tree)} lines of code")
        for node in ast.walk(tree):
            kind = "class" if isinstance(node, ast.ClassDef) else "function" if isinstance(
                node, ast.FunctionDef | ast.AsyncFunctionDef) else None
            size = node.end_lineno - node.lineno + 1 - _docstring_lines(node) if kind else 0
            if kind and size > LIMITS[kind]:
                too_long.append(f"{where}:{node.lineno} {kind} {node.name}: {size} lines of code")
    assert not too_long, f"over the limits {LIMITS}:\n" + "\n".join(too_long)


def test_no_import_cycle_between_modules():
    modules = _modules()
    graph = nx.DiGraph((name, target) for name, path in modules.items() for target in _imports(name, path, modules))
    cycles = [sorted(c) for c in nx.strongly_connected_components(graph) if len(c) > 1]
    assert not cycles, f"import cycles: {cycles}"
    assert ("ncap_graph.compiler.population", "ncap_graph.compiler.module") in graph.edges  # the checker sees imports


def test_the_compiler_never_imports_the_training_package():
    modules = _modules()
    for name, path in modules.items():
        if name.startswith("ncap_graph"):
            assert not any(m.split(".")[0] == "rl" for m in _imports(name, path, modules)), name


def test_the_numpy_population_reads_no_private_attribute_of_the_module():
    """It executes the step definition over the module's public layouts and weights, not the module's internals."""
    tree = ast.parse((SRC / "ncap_graph" / "compiler" / "population.py").read_text())
    private = {ast.unparse(n) for n in ast.walk(tree) if isinstance(n, ast.Attribute) and n.attr.startswith("_")
               and ast.unparse(n.value).endswith("module")}
    assert not private, private
