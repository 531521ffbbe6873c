"""PPO learns from the swimmer reproducibly, checkpoints everything it needs, and its parts compute what they claim."""

import copy
import io
import math
from collections.abc import Callable, Iterator

import numpy as np
import pytest
import torch
from torch import nn

from conftest import ROOT
from rl.algos.base import FinishedEpisodes
from rl.algos.ppo import PPO, PPOConfig, gae
from rl.envs import EnvSpec
from rl.networks import MLP, Critic, DiagonalGaussian, GaussianActor, MeanMLP, ObservationNormalizer
from rl.policies import CircuitActor, load_circuit_model

CPG = ROOT / "connectomes" / "swimmer_cpg.yaml"

SPEC = EnvSpec(links=4, time_limit=0.6)  # 20 steps per episode: every segment crosses episode boundaries
SMALL = {"n_envs": 4, "workers": 0, "segment": 256}  # 64 steps per environment, in-process for determinism

Make = Callable[..., PPO]


@pytest.fixture
def make() -> Iterator[Make]:
    """Build seeded PPO learners on SPEC with small segments; all are closed after the test.

    Torch runs single-threaded meanwhile: its tiny full-batch ops gain nothing from threads, and on a busy
    machine spinning OpenMP threads made these tests 20x slower.
    """
    made: list[PPO] = []
    threads = torch.get_num_threads()
    torch.set_num_threads(1)

    def build(seed: int = 0, mean: nn.Module | None = None, learnable_std: bool = False, **config: object) -> PPO:
        torch.manual_seed(seed)
        normalizer = ObservationNormalizer(SPEC.obs_size)
        mean = mean or MeanMLP(SPEC.obs_size, SPEC.action_size, normalizer=normalizer)
        actor = GaussianActor(mean, SPEC.action_size, learnable_std=learnable_std)
        critic = Critic(SPEC.obs_size, normalizer=normalizer)
        ppo = PPO(actor, critic, normalizer, SPEC, PPOConfig(**{**SMALL, **config}), seed=seed)
        made.append(ppo)
        return ppo

    yield build
    for ppo in made:
        ppo.close()
    torch.set_num_threads(threads)


def _parameters(ppo: PPO) -> list[torch.Tensor]:
    return [*ppo.actor.state_dict().values(), *ppo.critic.state_dict().values()]


def _assert_same(first: PPO, second: PPO) -> None:
    for a, b in zip(_parameters(first), _parameters(second), strict=True):
        assert torch.equal(a, b)


def test_gae_matches_a_hand_computation():
    gamma, lam = 0.9, 0.8
    # env 0: a normal step, a time limit (bootstraps from next value 4, no trace across), a true termination
    # env 1: no episode end, so the trace runs through all three steps
    rewards = torch.tensor([[1.0, 0.0], [2.0, 0.0], [3.0, 1.0]])
    values = torch.tensor([[0.5, 0.0], [1.0, 0.0], [1.5, 0.0]])
    next_values = torch.tensor([[1.0, 0.0], [4.0, 0.0], [2.0, 10.0]])
    resets = torch.tensor([[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]])
    terminations = torch.tensor([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0]])
    a2 = 3.0 - 1.5, 1.0 + 0.9 * 10.0
    a1 = 2.0 + 0.9 * 4.0 - 1.0, 0.72 * a2[1]
    a0 = 1.0 + 0.9 * 1.0 - 0.5 + 0.72 * a1[0], 0.72 * a1[1]
    expected = torch.tensor([a0, a1, a2])
    torch.testing.assert_close(gae(rewards, values, next_values, resets, terminations, gamma, lam), expected)


def test_normalizer_merges_batches_like_numpy_over_everything():
    rng = np.random.default_rng(0)
    batches = [rng.normal(3.0, [0.5, 2.0, 7.0], (n, 3)).astype(np.float32) for n in (1, 17, 200, 5)]
    normalizer = ObservationNormalizer(3, clip=2.0)
    for batch in batches:
        normalizer.update(batch)
    seen = np.concatenate(batches).astype(np.float64)
    np.testing.assert_allclose(normalizer.mean.numpy(), seen.mean(0), rtol=1e-12)
    np.testing.assert_allclose(normalizer.var.numpy(), seen.var(0), rtol=1e-12)
    assert normalizer.count.item() == len(seen)
    x = torch.from_numpy(batches[2])
    out = normalizer.normalize(x)
    assert out.dtype == torch.float32
    expected = ((seen[18:218] - seen.mean(0)) / seen.std(0)).clip(-2.0, 2.0)
    np.testing.assert_allclose(out.numpy(), expected, rtol=1e-5, atol=1e-6)
    restored = ObservationNormalizer(3, clip=2.0)
    restored.load_state_dict(normalizer.state_dict())
    torch.testing.assert_close(restored(x), out)


def test_normalizer_reconverts_its_statistics_after_every_change_and_in_copies():
    normalizer = ObservationNormalizer(3)
    x = torch.randn(10, 3)

    def expected(n: ObservationNormalizer) -> torch.Tensor:
        return ((x - n.mean.float()) / n.var.sqrt().clamp_min(1e-2).float()).clamp(-5.0, 5.0)

    normalizer(x)  # converted and cached at the initial statistics
    normalizer.update(3 * torch.randn(5, 3) + 1)
    assert torch.equal(normalizer(x), expected(normalizer))
    other = ObservationNormalizer(3)
    other.update(torch.randn(7, 3) - 4)
    normalizer.load_state_dict(other.state_dict())
    assert torch.equal(normalizer(x), expected(other))
    assert normalizer(x.double()).dtype == torch.float64
    stale = ObservationNormalizer(3)
    stale(x)  # cached before the update: copies must not normalise with that cache
    stale.update(torch.randn(5, 3) + 2)
    buffer = io.BytesIO()
    torch.save(stale, buffer)
    buffer.seek(0)
    for copied in (copy.deepcopy(stale), torch.load(buffer, weights_only=False)):
        assert torch.equal(copied(x), expected(stale))


def test_networks_shapes_squashing_and_std_storage():
    assert [type(layer) for layer in MLP(3, (4, 5), 2, "relu")] == [nn.Linear, nn.ReLU, nn.Linear, nn.ReLU, nn.Linear]
    normalizer = ObservationNormalizer(SPEC.obs_size)
    mean = MeanMLP(SPEC.obs_size, SPEC.action_size, normalizer=normalizer)
    obs = 100 * torch.randn(8, SPEC.obs_size)
    before = mean(obs)
    assert before.shape == (8, SPEC.action_size) and before.abs().max() < 1
    normalizer.update(obs.numpy())
    assert not torch.allclose(mean(obs), before)  # the actor reads observations through the normaliser
    assert Critic(SPEC.obs_size, normalizer=normalizer)(obs).shape == (8,)

    fixed, learnt = GaussianActor(mean, SPEC.action_size), GaussianActor(mean, SPEC.action_size, learnable_std=True)
    assert "log_std" not in dict(fixed.named_parameters()) and "log_std" in dict(learnt.named_parameters())
    assert fixed.state_dict().keys() == learnt.state_dict().keys()
    torch.testing.assert_close(fixed.distribution(obs).stddev, torch.full((8, SPEC.action_size), 0.1))
    zeros = torch.zeros(20000, SPEC.obs_size)
    noise = fixed.sample(zeros, torch.Generator().manual_seed(0)) - mean(zeros)
    assert abs(noise.std().item() - 0.1) < 0.002 and abs(noise.mean().item()) < 0.002


def test_the_diagonal_gaussian_is_torch_normal_bit_for_bit_and_critic_and_actor_split_their_forward():
    generator = torch.Generator().manual_seed(0)
    mean, actions = torch.randn(64, 5, generator=generator), torch.randn(64, 5, generator=generator)
    log_std = torch.randn(5, generator=generator, requires_grad=True)
    ours, theirs = DiagonalGaussian(mean, log_std), torch.distributions.Normal(mean, log_std.exp().expand_as(mean))
    assert torch.equal(ours.log_prob(actions), theirs.log_prob(actions).sum(-1))
    assert torch.equal(ours.entropy(), theirs.entropy().sum(-1))
    assert torch.equal(ours.stddev, theirs.stddev)
    (grad,) = torch.autograd.grad(ours.log_prob(actions).sum(), log_std)
    (expected,) = torch.autograd.grad(theirs.log_prob(actions).sum(), log_std)
    torch.testing.assert_close(grad, expected)

    normalizer = ObservationNormalizer(SPEC.obs_size)
    obs = torch.randn(8, SPEC.obs_size, generator=generator) * 3
    normalizer.update(obs.numpy())
    critic = Critic(SPEC.obs_size, normalizer=normalizer)
    assert torch.equal(critic.value(critic.inputs(obs)), critic(obs))
    assert torch.equal(critic.inputs(obs), normalizer(obs)) and not critic.inputs(obs).requires_grad
    # the actor's forward in two parts, so that PPO's epochs encode a segment once: the same distribution
    circuit = CircuitActor(load_circuit_model(ROOT / "connectomes" / "swimmer.yaml", SPEC), SPEC)
    mlp = MeanMLP(SPEC.obs_size, SPEC.action_size, normalizer=normalizer)
    for mean in (mlp, circuit, nn.Linear(SPEC.obs_size, SPEC.action_size)):  # the last one does not split
        actor = GaussianActor(mean, SPEC.action_size)
        inputs = actor.inputs(obs)
        assert not inputs.requires_grad
        assert torch.equal(actor.distribution_of(inputs).mean, actor.distribution(obs).mean)
    stateful = GaussianActor(CircuitActor(load_circuit_model(CPG, SPEC), SPEC), SPEC.action_size)
    with pytest.raises(ValueError, match="use step or unroll"):
        stateful.distribution_of(stateful.inputs(obs))


def test_train_reports_finite_metrics_and_counts_every_step(make: Make):
    ppo = make()
    calls = 0
    step = ppo.env.step

    def counting_step(actions: np.ndarray):
        nonlocal calls
        calls += 1
        return step(actions)

    ppo.env.step = counting_step
    metrics = ppo.train(1000)  # four segments of 256
    assert ppo.env_steps == calls * SMALL["n_envs"] == 1024
    for key in ("ppo/policy_loss", "ppo/value_loss", "ppo/kl", "ppo/epochs", "ppo/clip_fraction", "ppo/std",
                "train/episode_score/mean", "train/episode_length/mean", "train/episodes"):
        assert math.isfinite(metrics[key]), key
    assert 1 <= metrics["ppo/epochs"] <= 80
    assert metrics["train/episode_length/mean"] == SPEC.max_steps
    assert metrics["train/episodes"] == 1024 // SMALL["n_envs"] // SPEC.max_steps * SMALL["n_envs"]  # all finished in the call
    ppo.train(1)
    assert ppo.env_steps == 1280  # whole segments only


def test_kl_threshold_stops_the_actor_epochs(make: Make):
    assert make(actor_epochs=5, target_kl=-1.0).train(512)["ppo/epochs"] == 1
    assert make(actor_epochs=5, target_kl=math.inf).train(512)["ppo/epochs"] == 5


def test_only_a_learnable_std_is_trained(make: Make):
    initial = torch.full((SPEC.action_size,), math.log(0.1))
    fixed, learnt = make(), make(learnable_std=True)
    for ppo in (fixed, learnt):
        ppo.train(512)
    assert torch.equal(fixed.actor.log_std, initial)
    assert not torch.equal(learnt.actor.log_std.detach(), initial)


def test_same_seed_same_run_other_seed_other_run(make: Make):
    first, second, other = make(0), make(0), make(1)
    results = [ppo.train(768) for ppo in (first, second, other)]
    assert results[0] == results[1]
    _assert_same(first, second)
    assert results[0] != results[2]


def test_updates_use_a_thread_per_waiting_worker_and_stay_reproducible(make: Make, monkeypatch: pytest.MonkeyPatch):
    threads_seen: list[int] = []
    update = PPO._update

    def counting(self: PPO, segment):
        threads_seen.append(torch.get_num_threads())
        return update(self, segment)

    monkeypatch.setattr(PPO, "_update", counting)
    first, second = make(0, workers=2), make(0, workers=2)
    assert first.train(512) == second.train(512)
    _assert_same(first, second)
    assert threads_seen == [2, 2, 2, 2]  # two segments each: learning on 2 threads while 2 workers wait
    assert torch.get_num_threads() == 1  # collection is back on one
    make(0, workers=2, update_threads=1).train(256)
    assert threads_seen[4:] == [1]  # as configured


def test_the_critic_learns_in_its_own_process_with_the_same_numbers_and_checkpoints_across(make: Make):
    remote, local = make(0), make(0, critic_process=False)
    assert type(remote.critic_learner).__name__ == "CriticProcess" and type(local.critic_learner).__name__ == "CriticFit"
    assert remote.train(512) == local.train(512)  # value losses included
    _assert_same(remote, local)  # the main process's critic holds what its process learnt
    buffer = io.BytesIO()
    torch.save(remote.state_dict(), buffer)
    buffer.seek(0)
    state = torch.load(buffer, weights_only=True)
    assert all(torch.equal(a, b) for a, b in zip(state["critic_optimizer"]["state"][0].values(),
                                                 local.state_dict()["critic_optimizer"]["state"][0].values(), strict=True))
    resumed = make(seed=5, critic_process=False)  # a checkpoint of one kind resumes in the other
    resumed.load_state_dict(state)
    assert resumed.train(512) == remote.train(512)
    _assert_same(resumed, remote)


def test_a_critic_process_that_dies_is_reported(make: Make):
    ppo = make(0)
    ppo.train(256)
    ppo.critic_learner._process.kill()
    ppo.critic_learner._process.join()
    with pytest.raises(RuntimeError, match="the critic's process stopped"):
        ppo.train(256)


def _cpg_actor() -> CircuitActor:
    """The swimmer with a half-centre oscillator: a stateful circuit, so PPO's actor is recurrent."""
    return CircuitActor(load_circuit_model(CPG, SPEC), SPEC)


@pytest.mark.parametrize("actor", ["mlp", "stateful circuit"])
def test_checkpoint_restores_actions_and_resumes_the_same_run(make: Make, actor: str):
    mean = (lambda: _cpg_actor()) if actor == "stateful circuit" else (lambda: None)
    original = make(0, mean=mean())
    original.train(512)
    buffer = io.BytesIO()
    torch.save(original.state_dict(), buffer)
    buffer.seek(0)
    state = torch.load(buffer, weights_only=True)
    if original.recurrent:  # 20-step episodes in 64-step segments: a state in flight that is not the rest state
        assert not torch.equal(state["rollout_state"], _cpg_actor().circuit.initial_state(SMALL["n_envs"]))

    resumed = make(seed=7, mean=mean())  # other weights, other noise: everything must come from the checkpoint
    resumed.load_state_dict(state)
    assert resumed.env_steps == 512
    np.testing.assert_array_equal(resumed.act(original.observations), original.act(original.observations))
    np.testing.assert_array_equal(resumed.observations, original.observations)  # the episodes in flight, restored
    assert resumed.train(512) == original.train(512)
    _assert_same(resumed, original)
    assert resumed.env_steps == original.env_steps == 1024


def test_normalizer_sees_every_observation_acted_on_and_actors_without_one_see_them_raw(make: Make):
    received: list[torch.Tensor] = []

    class RawProbe(nn.Module):
        """A linear actor without a normaliser (as a circuit), recording what it is fed while acting."""

        def __init__(self):
            super().__init__()
            self.linear = nn.Linear(SPEC.obs_size, SPEC.action_size)

        def forward(self, obs: torch.Tensor) -> torch.Tensor:
            if not torch.is_grad_enabled():
                received.append(obs.clone())
            return self.linear(obs)

    ppo = make(mean=RawProbe())
    acted_on: list[np.ndarray] = []
    step = ppo.env.step

    def recording_step(actions: np.ndarray):
        acted_on.append(ppo.observations.copy())
        return step(actions)

    ppo.env.step = recording_step
    ppo.train(768)
    seen = np.concatenate(acted_on).astype(np.float64)
    np.testing.assert_allclose(ppo.normalizer.mean.numpy(), seen.mean(0), rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(ppo.normalizer.var.numpy(), seen.var(0), rtol=1e-10, atol=1e-12)
    first_segment = torch.cat(received[:64])  # its 64 collection steps, then the update's one batched call
    assert torch.equal(first_segment, torch.from_numpy(np.concatenate(acted_on[:64])))
    assert torch.equal(received[64], first_segment)


def test_a_recurrent_actor_unrolls_chunks_as_the_plain_loop_computes_and_differentiates_them(make: Make):
    """PPO's chunked truncated BPTT (all chunks of a segment side by side from their stored start states) gives the
    log-probabilities and their gradient that a plain loop gives, one environment and one step at a time."""
    ppo = make(0, mean=_cpg_actor(), bptt=16)
    segment = ppo._collect(FinishedEpisodes(SPEC))
    steps, n_envs = segment.actions.shape[:2]
    assert segment.starts.shape == (steps // 16, n_envs, ppo.actor.mean.circuit.state_size)
    actions = segment.actions.flatten(0, 1)
    theta = ppo.actor.mean.parameter_vector
    chunked = ppo.distribution(segment).log_prob(actions).sum()
    (chunked_grad,) = torch.autograd.grad(chunked, theta)

    plain, states = [], [None] * n_envs
    for t in range(steps):  # the loop: every env, every step; a chunk restarts from its stored state
        row = []
        for n in range(n_envs):
            state = segment.starts[t // 16, n : n + 1] if t % 16 == 0 else states[n]
            mean, states[n] = ppo.actor.mean.step(segment.observations[t, n : n + 1], state)
            row.append(mean)
        plain.append(torch.cat(row))
    means = torch.stack(plain).flatten(0, 1)
    looped = ppo.actor.gaussian(means).log_prob(actions).sum()
    (looped_grad,) = torch.autograd.grad(looped, theta)
    torch.testing.assert_close(chunked, looped, rtol=1e-5, atol=1e-4)
    torch.testing.assert_close(chunked_grad, looped_grad, rtol=1e-4, atol=1e-3)
    assert chunked_grad.abs().sum() > 0
    # the rollout's behaviour actions came from the same means (plus the noise): one step of the rollout, replayed
    with torch.no_grad():
        first, _ = ppo.actor.mean.step(segment.observations[0], segment.starts[0])
    torch.testing.assert_close(means[:n_envs], first)


def test_bptt_must_divide_the_steps_per_environment(make: Make):
    with pytest.raises(ValueError, match="bptt"):
        make(0, mean=_cpg_actor(), bptt=48)
