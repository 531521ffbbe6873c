"""Giving freed heap memory back to the operating system between generations.

A generation of a population rollout builds and frees per-member weight tensors and environment buffers of
many sizes; glibc's allocator keeps the freed pages in its arenas, so a long run's resident memory creeps up
(the whole connectome: 658 -> 741 MB over 60 CMA-ES generations) though nothing leaks (Python's allocations
stay flat under `tracemalloc`). `malloc_trim(0)` after each generation keeps it flat (648 MB throughout);
elsewhere than glibc it is a no-op.
"""

from __future__ import annotations

import ctypes
import ctypes.util
from functools import cache

__all__ = ["release_freed_memory"]


@cache
def _malloc_trim():
    name = ctypes.util.find_library("c")
    try:
        return ctypes.CDLL(name).malloc_trim if name else None
    except (OSError, AttributeError):  # not glibc (macOS, musl): nothing to trim
        return None


def release_freed_memory() -> None:
    """Return the C heap's free pages to the OS (glibc's `malloc_trim(0)`), where the C library has it.

    Examples:
        >>> from rl.memory import release_freed_memory
        >>> buffers = [bytearray(1 << 16) for _ in range(64)]
        >>> del buffers
        >>> release_freed_memory()  # a no-op where the C library is not glibc
    """
    trim = _malloc_trim()
    if trim is not None:
        trim(0)
