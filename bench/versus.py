"""A benchmark script run on two versions of the project in one run: before against after a change.

    python bench/versus.py --baseline REV [--rounds R] [--times REGEX] [--rates REGEX] -- bench/SCRIPT.py [ARGS...]

The baseline's `src/` is unpacked from git (`git archive REV src`); the script (the working tree's) then runs in
fresh processes with `PYTHONPATH` at the baseline's `src/` and at the working tree's, alternating, `--rounds`
times, so that a shared machine's slow spells fall on both alike. Each run prints one JSON object; every numeric
leaf whose path matches `--times` (lower is better, e.g. µs) or `--rates` (higher is better, e.g. steps/s) is
compared: its median over rounds per version, and the slowdown (new time / old time, or old rate / new rate:
above 1 is slower). It prints one JSON object: the figures, each slowdown, their median and the worst.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tarfile
import tempfile
from io import BytesIO
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent


def leaves(data: Any, path: str = "") -> dict[str, float]:
    """Every numeric leaf of a JSON value, keyed by its path (a/b/c)."""
    if isinstance(data, dict):
        return {k: v for key, value in data.items() for k, v in leaves(value, f"{path}/{key}" if path else str(key)).items()}
    if isinstance(data, list):
        return {k: v for i, value in enumerate(data) for k, v in leaves(value, f"{path}/{i}").items()}
    if isinstance(data, int | float) and not isinstance(data, bool):
        return {path: float(data)}
    return {}


def run(script: list[str], src: Path) -> dict[str, float]:
    env = {**os.environ, "PYTHONPATH": str(src)}
    done = subprocess.run([sys.executable, *script], capture_output=True, text=True, env=env, cwd=ROOT, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(script)} failed with the sources at {src}:\n{done.stderr[-3000:]}")
    return leaves(json.loads(done.stdout))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--baseline", required=True, help="the commit to compare with")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--times", default=r"(^|/)(us|.*_us)(/|$)|µs", help="paths of timings (lower is better)")
    parser.add_argument("--rates", default=r"per_second|steps_per_s", help="paths of rates (higher is better)")
    parser.add_argument("script", nargs=argparse.REMAINDER, help="-- bench/SCRIPT.py [ARGS...]")
    args = parser.parse_args()
    script = [a for a in args.script if a != "--"] if args.script[:1] == ["--"] else args.script
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", args.baseline, "src"], check=True,
                             capture_output=True).stdout
    with tempfile.TemporaryDirectory() as tmp:
        with tarfile.open(fileobj=BytesIO(archive)) as files:
            files.extractall(tmp, filter="data")
        sources = {"old": Path(tmp) / "src", "new": ROOT / "src"}
        samples: dict[str, list[dict[str, float]]] = {"old": [], "new": []}
        for _ in range(args.rounds):
            for version, src in sources.items():
                samples[version].append(run(script, src))
    times, rates = re.compile(args.times), re.compile(args.rates)
    common = [k for k in samples["new"][0] if all(k in s for runs in samples.values() for s in runs)]
    medians = {v: {k: statistics.median(s[k] for s in runs) for k in common} for v, runs in samples.items()}
    slowdown = {}
    for key in common:
        old, new = medians["old"][key], medians["new"][key]
        if times.search(key) and old > 0:
            slowdown[key] = round(new / old, 3)
        elif rates.search(key) and new > 0:
            slowdown[key] = round(old / new, 3)
    print(json.dumps({
        "script": script, "baseline": args.baseline, "rounds": args.rounds,
        "figures": {k: {"old": medians["old"][k], "new": medians["new"][k]} for k in slowdown},
        "slowdown": slowdown,
        "median_slowdown": statistics.median(slowdown.values()) if slowdown else None,
        "worst": max(slowdown.items(), key=lambda kv: kv[1]) if slowdown else None,
    }, indent=1))


if __name__ == "__main__":
    main()
