"""The training package's error: a run configuration, environment spec, sweep file or run directory that is wrong.

A located error as the circuit language's (`ncap_graph.plumbing.LocatedError`), but its own type: a bad
`--steps` is no circuit's fault. Code that catches both catches `LocatedError`.
"""

from __future__ import annotations

from ncap_graph.plumbing import LocatedError

__all__ = ["ConfigError"]


class ConfigError(LocatedError):
    """A setting, file or run directory the training package cannot use, with where and why.

    Args:
        location: Where: the file (None for plain data or options), the line if known, the key.
        message: What is wrong.
        hint: How to fix it, if there is an obvious way.

    Examples:
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.errors import ConfigError
        >>> try:
        ...     EnvSpec.from_dict({"links": 2}, where="run.yaml")
        ... except ConfigError as error:
        ...     print(error)
        ...     print(error.location.key)
        run.yaml: links: links must be an integer >= 3, got 2 (dm_control's swimmer needs at least 3 bodies)
        links
    """
