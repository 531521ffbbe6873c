"""`ncap-sweep`: a study declared once (base run × grid × cases × seeds), run here or on a Ray cluster.

Every run of a sweep is an ordinary run directory, `STUDY/runs/HASH`, named by a hash of its complete
config: re-running a sweep skips finished runs and resumes interrupted ones from their checkpoints, and
a changed setting is a new run. Each run records its outcome (`result.json`, and `error.txt` when it
failed) in its directory; `STUDY/summary.csv` (one row per run) is rewritten after every finished run.

One concept per module: `file` reads, validates and expands a sweep file into its runs; `backends` runs
one run anywhere (a local process or a Ray task); `runner` runs a sweep's unfinished runs on a backend;
`results` writes and reads the summary and the transfer evaluation; `cli` is the `ncap-sweep` command.

Examples:
    A sweep file read and its runs listed, as `ncap-sweep --dry-run` lists them (`run_sweep` trains them):

    >>> import pathlib, tempfile, yaml
    >>> from rl.sweep import load_sweep, read_result, run_directory
    >>> folder = tempfile.TemporaryDirectory()
    >>> path = pathlib.Path(folder.name) / "ablations.yaml"
    >>> _ = path.write_text(yaml.safe_dump({"name": "ablations", "base": {"circuit": "swimmer", "steps": 10_000},
    ...                                     "grid": {"compile.sign_constraints": [True, False]}, "seeds": 2}))
    >>> sweep = load_sweep(path)
    >>> study = pathlib.Path(folder.name) / "studies" / sweep.name
    >>> for run in sweep.runs:
    ...     print(run_directory(study, run).relative_to(study).parent, run.label, run.config.seed,
    ...           read_result(run_directory(study, run)).get("status", "to run"))
    runs sign constraints 0 to run
    runs no sign constraints 0 to run
    runs sign constraints 1 to run
    runs no sign constraints 1 to run
    >>> folder.cleanup()
"""

from .backends import LocalBackend, RayBackend, execute_run, read_result, run_directory
from .cli import ncap_sweep, sweep_main
from .file import config_hash, load_sweep
from .results import TIMING, read_summary, write_summary
from .runner import StatusLine, run_sweep

__all__ = [
    "TIMING",
    "LocalBackend",
    "RayBackend",
    "StatusLine",
    "config_hash",
    "execute_run",
    "load_sweep",
    "ncap_sweep",
    "read_result",
    "read_summary",
    "run_directory",
    "run_sweep",
    "sweep_main",
    "write_summary",
]
