"""The compiler, importer and drawing install and run without the rl extra (MuJoCo, dm_control, ...)."""

import subprocess
import sys
from pathlib import Path

import tomllib

ROOT = Path(__file__).resolve().parent.parent
BLOCK = "import sys\nfor name in ('mujoco', 'dm_control', 'cmaes', 'imageio', 'tqdm'):\n    sys.modules[name] = None\n"


def _python(code: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", BLOCK + code, *args], capture_output=True, text=True, cwd=ROOT, timeout=120)


def test_the_core_dependencies_leave_physics_and_training_to_the_rl_extra():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    core = " ".join(project["dependencies"])
    for name in ("mujoco", "dm-control", "cmaes", "imageio", "tqdm"):
        assert name not in core
        assert any(r.startswith(name) for r in project["optional-dependencies"]["rl"])


def test_compile_draw_and_import_run_with_the_rl_packages_blocked(tmp_path):
    code = (
        "from ncap_graph.cli import compile_main, draw_main\n"
        "from ncap_graph.data import importer\n"
        f"assert compile_main(['connectomes/swimmer.yaml', '--links', '4', '-o', r'{tmp_path}/s.ncap']) == 0\n"
        f"assert draw_main([r'{tmp_path}/s.ncap', '--backend', 'matplotlib', '-o', r'{tmp_path}/s.svg']) == 0\n"
        "assert not [m for m in sys.modules if m.split('.')[0] in ('mujoco', 'dm_control', 'rl') and sys.modules[m]]\n"
    )
    done = _python(code)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "s.ncap").stat().st_size > 0 and (tmp_path / "s.svg").read_text().startswith("<?xml")


def test_the_training_package_without_its_extra_names_the_extra():
    done = _python("import rl")
    assert done.returncode == 1 and "ImportError: training needs the rl extra: pip install 'ncap-graph[rl]'" in done.stderr
    command = _python("sys.argv[0] = 'ncap-train'\nimport rl.cli")
    assert command.returncode == 2 and command.stderr.startswith("error: training needs the rl extra")
    assert "Traceback" not in command.stderr
