"""rl: swimmer environments, learning algorithms and the trainer, built on compiled ncap_graph circuits.

It uses ncap_graph through the compiled module, the artifact, the instanced graph and the shared plumbing
(`ncap_graph.plumbing`). It needs the `rl` extra (`pip install 'ncap-graph[rl]'`): the compiler does not.
"""

import importlib.util
import sys
from pathlib import Path

RL_EXTRA = ("mujoco", "dm_control", "cmaes", "imageio", "tqdm")


def _missing(names: tuple[str, ...]) -> list[str]:
    missing = []
    for name in names:
        try:
            found = importlib.util.find_spec(name) is not None
        except (ImportError, ValueError):  # a module blocked in sys.modules has no spec
            found = False
        if not found:
            missing.append(name)
    return missing


if _absent := _missing(RL_EXTRA):
    _message = f"training needs the rl extra: pip install 'ncap-graph[rl]' (missing: {', '.join(_absent)})"
    if Path(sys.argv[0]).name.startswith("ncap-"):  # a command: one line and exit 2, not a traceback
        print(f"error: {_message}", file=sys.stderr)
        sys.exit(2)
    raise ImportError(_message)
