"""One worker-process protocol (`rl.workers`): replies in order, a worker's exception reaches the caller with its
traceback text, a death is reported rather than waited on, and stopping leaves no process behind; for the
protocol itself and for each of its three users (the vector environment, the population rollout, the critic)."""

import dataclasses
import multiprocessing as mp

import numpy as np
import pytest
import torch

from conftest import SWIMMER
from rl.algos.critic import CriticProcess
from rl.algos.population import PopulationRollout
from rl.envs import EnvSpec, VectorEnv
from rl.networks import Critic
from rl.policies import CircuitActor, load_circuit_model
from rl.workers import Worker, WorkerError, process_context, serve, stop

SHORT = EnvSpec(links=4, time_limit=0.3)


def _call(worker: Worker, method: str, *arguments) -> object:
    worker.request(method, *arguments)
    return worker.reply()


def _dict_worker(contents: dict) -> Worker:
    """A worker serving a dict's methods: a server that needs no code of the tests' in the worker."""
    return Worker(process_context(), serve, (contents,), "dict-worker", "dict worker")


def _assert_gone(processes: list) -> None:
    assert processes and not any(process.is_alive() for process in processes)
    assert not set(processes) & set(mp.active_children())


def test_replies_come_in_order_and_stop_ends_the_worker():
    worker = _dict_worker({"a": 1, "b": 2})
    worker.request("get", "a")
    worker.request("get", "b")
    assert (worker.reply(), worker.reply()) == (1, 2)
    assert _call(worker, "__len__") == 2
    stop([worker])
    _assert_gone([worker.process])
    assert worker.process.exitcode == 0  # it returned on the stop request, not terminated


def test_a_workers_exception_reaches_the_caller_with_its_traceback():
    worker = _dict_worker({})
    with pytest.raises(WorkerError, match=r"(?s)dict worker failed:.*Traceback.*KeyError: 'missing'"):
        _call(worker, "__getitem__", "missing")
    worker.process.join(5)
    assert worker.process.exitcode == 0  # a failure ends the worker
    with pytest.raises(WorkerError, match="dict worker stopped:\ndict-worker exited with code 0"):
        _call(worker, "get", "a")
    stop([worker])


def test_a_killed_worker_is_reported_not_waited_on():
    worker = _dict_worker({})
    worker.process.kill()
    with pytest.raises(WorkerError, match="dict worker stopped:\ndict-worker exited with code -9"):
        _call(worker, "get", "a")
    stop([worker])
    _assert_gone([worker.process])


def test_a_vector_env_worker_failing_a_request_reports_its_traceback_and_leaves_no_process():
    spec = EnvSpec(links=4, time_limit=0.3, randomize={"viscosity": [0.0, 0.1]})
    with VectorEnv(spec, 2, workers=0) as env:
        env.reset()
        state = env.state()
    state["envs"][1]["env"]["reset_next_step"] = True  # refused by the batched backend's load_state
    env = VectorEnv(spec, 2, workers=2)
    processes = env._processes
    with pytest.raises(RuntimeError, match=r"(?s)environment worker failed:.*swimmer 0's state is between episodes"):
        env.load_state(state)
    _assert_gone(processes)  # the failure closed the environment, and with it every worker


def test_a_vector_env_closes_its_workers():
    env = VectorEnv(SHORT, 3, workers=2)
    env.reset()
    env.step(np.zeros((3, SHORT.action_size)))
    processes = env._processes
    env.close()
    _assert_gone(processes)
    assert all(process.exitcode == 0 for process in processes)


@pytest.fixture(scope="module")
def actor() -> CircuitActor:
    return CircuitActor(load_circuit_model(SWIMMER, SHORT), SHORT)


def test_a_population_workers_traceback_reaches_the_caller(actor):
    broken = dataclasses.replace(SHORT)
    object.__setattr__(broken, "links", 2)  # slips past validation; only the workers build environments
    with pytest.raises(RuntimeError, match=r"(?s)population worker failed:.*Traceback.*At least 3 bodies"):
        PopulationRollout(actor, broken, population=2, episodes=1, seed=0, workers=2, device=torch.device("cpu"))


def test_a_population_rollout_closes_its_workers(actor):
    rollout = PopulationRollout(actor, SHORT, population=2, episodes=1, seed=0, workers=2, device=torch.device("cpu"))
    rollout.scores(np.repeat(actor.parameter_vector.detach().numpy()[None], 2, axis=0))
    processes = [worker.process for _, worker in rollout._shards]
    rollout.close()
    _assert_gone(processes)
    assert all(process.exitcode == 0 for process in processes)


def test_the_critic_process_reports_its_traceback_and_closes():
    critic = CriticProcess(Critic(SHORT.obs_size, hidden=(8,)), lr=1e-3, epochs=1, max_grad_norm=None)
    observations = torch.zeros(4, SHORT.obs_size)
    values, next_values = critic.values(observations, observations)
    assert values.shape == next_values.shape == (4,)
    with pytest.raises(RuntimeError, match=r"(?s)the critic's process failed:.*Traceback.*Unexpected key"):
        critic.load({"not a weight": torch.zeros(1)}, {})
    critic.close()
    _assert_gone([critic._process])

    critic = CriticProcess(Critic(SHORT.obs_size, hidden=(8,)), lr=1e-3, epochs=1, max_grad_norm=None)
    critic.fit(observations, torch.zeros(4))
    assert critic.values(observations, observations)[0].shape == (4,)
    critic.close()
    _assert_gone([critic._process])
    assert critic._process.exitcode == 0
