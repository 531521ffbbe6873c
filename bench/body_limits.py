"""How fast the swimmer's body can swim and turn at all, against what a navigation circuit gets out of it.

Navigation misses are mostly far targets the swimmer runs out of time for, so its success rate is bounded
by the body's speed and turning rate. This script measures both ceilings and a circuit's share of them:

- `open_loop`: CMA-ES over open-loop periodic torques, tau_j(t) = clip(3 a_j sin(2 pi t / T - phi_j) + b_j)
  with one period T (30-90 control steps) and each joint's amplitude a, phase phi and bias b, maximising
  the straight-line speed (the nose's net displacement) or the turning rate (the head's net yaw); every
  candidate starts from the same random pose;
- `circuit`: the circuit (default `connectomes/swimmer_navigate.yaml`) driven by a fixed virtual target
  in the head frame, its turn and speed commands held: 100 m straight ahead for its swimming speed, 100 m
  to the right and 20 m ahead (right = 1, speed = 1) for its held-turn rate.

Both are measured from `--settle` s to the end of a 30-s episode, so the wave has built up; the circuit's
speed is also given over the whole episode (start-up included). `share` = circuit / open-loop ceiling.
A search is noisy, so its figure is a lower bound on the ceiling. Prints one JSON object.

    python bench/body_limits.py [--links N] [--viscosity V] [--circuit YAML] [--generations G] [--seed S]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import platform
import time
from collections.abc import Callable
from functools import partial
from pathlib import Path

import numpy as np
import torch
from cmaes import CMA

from ncap_graph.language.errors import CircuitError
from rl.envs import EnvSpec, flatten_observation, make_env
from rl.envs.spec import CONTROL_TIMESTEP
from rl.policies import CircuitActor, load_circuit_model

ROOT = Path(__file__).resolve().parent.parent
CIRCUIT = ROOT / "connectomes" / "swimmer_navigate.yaml"
POSE_SEED = 0  # the random starting pose every open-loop candidate shares
VIRTUAL_TARGETS = {"speed": (0.0, -100.0), "turn": (-100.0, -20.0)}  # to_target in the head frame: ahead; right

Policy = Callable[[int, np.ndarray], np.ndarray]  # (step index, flat observation) -> torques


def rollout(spec: EnvSpec, policy: Policy, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Nose positions (steps, 2) and the head's unwrapped yaw (steps,) over one episode."""
    env = make_env(spec, seed)
    step = env.reset()
    nose, yaw = [], []
    for i in range(spec.max_steps):
        step = env.step(policy(i, flatten_observation(step, i, spec.max_steps)))
        nose.append(env.physics.named.data.geom_xpos["nose", :2].copy())
        axis = env.physics.named.data.xmat["head"].reshape(3, 3)[:2, 1]  # the head's local y axis in the world
        yaw.append(np.arctan2(axis[1], axis[0]))
    env.physics.free()
    return np.array(nose), np.unwrap(np.array(yaw))


def rates(spec: EnvSpec, policy: Policy, seed: int, settle_s: float) -> dict[str, float]:
    """Speed (m/s, net displacement) and yaw rate (rad/s) from `settle_s` on, and speed over the whole episode."""
    nose, yaw = rollout(spec, policy, seed)
    start = round(settle_s / CONTROL_TIMESTEP)
    span = (len(nose) - 1 - start) * CONTROL_TIMESTEP
    return {
        "speed_m_s": float(np.linalg.norm(nose[-1] - nose[start]) / span),
        "turn_rad_s": float(abs(yaw[-1] - yaw[start]) / span),
        "episode_speed_m_s": float(np.linalg.norm(nose[-1] - nose[0]) / (len(nose) * CONTROL_TIMESTEP)),
    }


def period_steps(x: np.ndarray) -> float:
    """The open-loop period, 30-90 control steps, from its logit x[0]."""
    return 30.0 + 60.0 / (1.0 + np.exp(-x[0]))


def open_loop(x: np.ndarray) -> Policy:
    """The periodic torques of search vector x = (period logit, amplitudes, phases, biases)."""
    period = period_steps(x)
    amplitude, phase, bias = np.split(x[1:], 3)
    return lambda i, _obs: np.clip(3.0 * amplitude * np.sin(2 * np.pi * i / period - phase) + bias, -1.0, 1.0)


def _open_loop_rates(x: np.ndarray, spec: EnvSpec, settle_s: float) -> dict[str, float]:
    return rates(spec, open_loop(x), POSE_SEED, settle_s)


def search(spec: EnvSpec, key: str, generations: int, seed: int, settle_s: float, pool) -> dict[str, object]:
    """CMA-ES for the open-loop torques that maximise `key`; the best candidate's figures and parameters."""
    joints = spec.action_size
    start = np.concatenate([[0.0], np.full(joints, 0.5), 1.4 * np.arange(joints), np.zeros(joints)])
    optimizer = CMA(mean=start, sigma=0.5, seed=seed, population_size=14)
    candidate_rates = partial(_open_loop_rates, spec=spec, settle_s=settle_s)
    best: tuple[dict[str, float], np.ndarray] = ({key: -np.inf}, start)
    for _ in range(generations):
        xs = [optimizer.ask() for _ in range(optimizer.population_size)]
        results = pool.map(candidate_rates, xs)
        optimizer.tell([(x, -r[key]) for x, r in zip(xs, results, strict=True)])
        i = max(range(len(results)), key=lambda k: results[k][key])
        if results[i][key] > best[0][key]:
            best = (results[i], xs[i])
    return {**best[0], "period_steps": round(float(period_steps(best[1])), 1),
            "evaluations": generations * optimizer.population_size}


def held(actor: CircuitActor, to_target: tuple[float, float]) -> Policy:
    """The circuit's torques with the nose-to-target vector replaced by a fixed one."""
    where = actor.to_target

    def policy(_i: int, obs: np.ndarray) -> np.ndarray:
        obs = obs.copy()
        if where is not None:
            obs[where] = to_target
        with torch.no_grad():
            return actor(torch.as_tensor(obs)[None])[0].numpy()

    return policy


def circuit_rates(spec: EnvSpec, actor: CircuitActor, seeds: range, settle_s: float) -> dict[str, dict[str, float]]:
    """The circuit's held commands, averaged over episodes from the task's random poses."""
    out = {}
    for command, to_target in VIRTUAL_TARGETS.items():
        runs = [rates(spec, held(actor, to_target), seed, settle_s) for seed in seeds]
        out[command] = {k: round(float(np.mean([r[k] for r in runs])), 4) for k in runs[0]}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--links", type=int, default=6)
    parser.add_argument("--viscosity", type=float, default=None, help="fluid viscosity (default: the body's own)")
    parser.add_argument("--circuit", type=Path, default=CIRCUIT)
    parser.add_argument("--generations", type=int, default=60, help="CMA-ES generations per ceiling (14 candidates each)")
    parser.add_argument("--episodes", type=int, default=4, help="random starting poses the circuit's figures average")
    parser.add_argument("--settle", type=float, default=10.0, help="seconds before the rates are measured")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    torch.set_num_threads(1)
    try:  # a bad body or circuit fails before minutes of search, with its location
        navigate = EnvSpec(env="navigate", links=args.links, viscosity=args.viscosity)
        body = EnvSpec(env="swim", links=args.links, viscosity=args.viscosity)
        actor = CircuitActor(load_circuit_model(args.circuit, navigate), navigate)
    except (CircuitError, OSError) as error:
        parser.error(str(error))
    started = time.perf_counter()
    with multiprocessing.get_context("fork").Pool() as pool:
        ceiling = {key: search(body, key, args.generations, args.seed, args.settle, pool)
                   for key in ("speed_m_s", "turn_rad_s")}
    circuit = circuit_rates(navigate, actor, range(1000, 1000 + args.episodes), args.settle)
    share = {"speed": circuit["speed"]["speed_m_s"] / ceiling["speed_m_s"]["speed_m_s"],
             "turn": circuit["turn"]["turn_rad_s"] / ceiling["turn_rad_s"]["turn_rad_s"]}
    print(json.dumps({
        "links": args.links,
        "viscosity": args.viscosity,
        "settle_s": args.settle,
        "open_loop": {"fastest": ceiling["speed_m_s"], "fastest_turn": ceiling["turn_rad_s"]},
        "circuit": {"file": str(args.circuit), **circuit},
        "share": {k: round(v, 3) for k, v in share.items()},
        "wall_s": round(time.perf_counter() - started, 1),
        "machine": {"cpu": platform.processor() or platform.machine(), "cores": multiprocessing.cpu_count()},
    }, indent=2))


if __name__ == "__main__":
    main()
