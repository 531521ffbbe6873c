"""The training package's error: a run configuration, environment spec, sweep file or run directory that is wrong.

A located error as the circuit language's (`ncap_graph.plumbing.LocatedError`), but its own type: a bad
`--steps` is no circuit's fault. Code that catches both catches `LocatedError`.
"""

from __future__ import annotations

from ncap_graph.plumbing import LocatedError


class ConfigError(LocatedError):
    """A setting, file or run directory the training package cannot use, with where and why."""
