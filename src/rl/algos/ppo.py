"""Proximal Policy Optimisation with tonic's settings, as the seed trained its swimmers.

Each update collects one segment (`segment` transitions across all environments), computes GAE
advantages that bootstrap from the critic at time limits, then takes up to `actor_epochs` full-batch
clipped-ratio steps, stopping early once the policy's KL to the behaviour policy passes `target_kl`,
and `critic_epochs` full-batch regression steps on the lambda-returns. The observation normaliser is
updated after the update (as tonic does), so the old log-probabilities are exactly the behaviour policy's.

The critic's fit reads neither the actor nor the next segment, so on the CPU it runs in a process of its own
(`critic_process`, `rl.algos.critic`) while the actor learns and the next segment is collected: the same numbers,
and the time of the critic's 80 epochs (~40% of an update) off the main process's path.

A stateful circuit actor is recurrent: its state is carried through the rollout (each episode starting
at rest), stored at the start of every `bptt` steps, and the update unrolls all those chunks side by side
from their stored states, backpropagating through time within each chunk (truncated BPTT).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from ..envs import EnvSpec, VectorEnv
from ..networks import Critic, DiagonalGaussian, GaussianActor, ObservationNormalizer
from .base import FinishedEpisodes, adam, deterministic_actions, epoch_metrics, gradient_step, learner_threads, trainable
from .critic import CriticFit, CriticProcess
from .settings import SettingError, check_settings

__all__ = ["PPO", "PPOConfig", "Segment", "gae"]

# Above this many leaky neurons an actor's update is slow at tonic's 80 epochs: the whole-worm recipe's settings instead
LARGE_STATE, LARGE_STATE_EPOCHS, LARGE_STATE_LR = 100, 10, 2.4e-3


@dataclass
class PPOConfig:
    """PPO's hyperparameters (`RunConfig.algo_config`); the defaults are tonic's PPO with the seed's discount.

    Attributes:
        n_envs: Environments collecting each segment.
        workers: Environment processes; None: one per core up to n_envs (with `critic_process`, one fewer, and this
            process steps a share too); 0: in-process.
        critic_process: On the CPU, the critic learns in a process of its own while the actor learns.
        segment: Transitions per update, across all environments (a multiple of n_envs).
        gamma: The discount.
        gae_lambda: GAE's lambda.
        clip_ratio: The policy ratio's clip.
        target_kl: Stop the actor's epochs once the KL to the behaviour policy exceeds this.
        actor_epochs: Full-batch actor epochs per segment, at most.
        critic_epochs: Critic epochs per segment.
        actor_lr: The actor's Adam step size.
        critic_lr: The critic's Adam step size.
        max_grad_norm: Clip gradients to this norm; None: no clipping (tonic's).
        entropy_coef: The entropy bonus.
        normalize_advantages: Standardise the advantages per segment.
        update_threads: Torch threads while learning; None: one per environment worker (they wait meanwhile).
        bptt: A stateful actor's truncated backpropagation through time: steps per chunk (divides segment / n_envs).

    Raises:
        SettingError: A setting of the wrong type or out of range, or a segment that n_envs does not divide.

    Examples:
        >>> from rl.algos.ppo import PPOConfig
        >>> config = PPOConfig(n_envs=8, segment=2048)
        >>> config.segment // config.n_envs, config.actor_epochs, config.gamma  # steps per environment per segment
        (256, 80, 0.99)
        >>> PPOConfig(n_envs=3, segment=8)
        Traceback (most recent call last):
        ...
        rl.algos.settings.SettingError: segment: must be a multiple of n_envs (3), got 8
    """

    n_envs: int = 16
    workers: int | None = None  # environment processes; None: one per core up to n_envs (with critic_process,
    # one fewer, and this process steps a share too), 0: in-process
    critic_process: bool = True  # on the CPU, the critic learns in a process of its own while the actor learns
    segment: int = 4096  # transitions per update, across all environments (256 steps each for 16 envs)
    gamma: float = 0.99
    gae_lambda: float = 0.97
    clip_ratio: float = 0.2
    target_kl: float = 0.015  # stop the actor's epochs once the KL to the behaviour policy exceeds this
    actor_epochs: int = 80
    critic_epochs: int = 80
    actor_lr: float = 3e-4
    critic_lr: float = 1e-3
    max_grad_norm: float | None = None  # tonic clips no gradients; 0.5 is the usual choice when clipping
    entropy_coef: float = 0.0
    normalize_advantages: bool = True
    update_threads: int | None = None  # torch threads while learning; None: one per environment worker (they wait meanwhile)
    bptt: int = 32  # a stateful actor's truncated backpropagation through time: steps per chunk (divides segment / n_envs)

    def __post_init__(self) -> None:
        check_settings(self, at_least={"n_envs": 1, "workers": 0, "segment": 1, "gamma": 0, "gae_lambda": 0,
                                       "actor_epochs": 1, "critic_epochs": 1, "update_threads": 1, "bptt": 1},
                       above={"clip_ratio": 0, "actor_lr": 0, "critic_lr": 0, "max_grad_norm": 0},
                       at_most={"gamma": 1, "gae_lambda": 1})
        if self.segment % self.n_envs:
            raise SettingError("segment", f"must be a multiple of n_envs ({self.n_envs}), got {self.segment}")


@dataclass
class Segment:
    """One segment of experience, (steps per env, n_envs, ...) float32 tensors.

    Attributes:
        observations: What the actor saw at each step.
        next_observations: What each step reached, before any reset, so time-limited episodes can be bootstrapped.
        actions: The actions taken.
        rewards: The rewards.
        resets: 1 where an episode ended at this step: no advantage flows back across it.
        terminations: 1 at a true terminal state: no value beyond it.
        starts: A recurrent actor's state at each chunk's start (chunks, n_envs, state_size); None for a memoryless one.

    Examples:
        >>> import torch
        >>> from rl.algos.ppo import Segment
        >>> steps, n_envs, obs_size, action_size = 4, 2, 16, 3
        >>> segment = Segment(*[torch.zeros(steps, n_envs, size) for size in (obs_size, obs_size, action_size)],
        ...                   *[torch.zeros(steps, n_envs) for _ in range(3)])
        >>> segment.observations.flatten(0, 1).shape, segment.starts  # flat, as PPO's update reads it
        (torch.Size([8, 16]), None)
    """

    observations: torch.Tensor
    next_observations: torch.Tensor  # before any reset, so time-limited episodes can be bootstrapped
    actions: torch.Tensor
    rewards: torch.Tensor
    resets: torch.Tensor  # an episode ended at this step: no advantage flows back across it
    terminations: torch.Tensor  # a true terminal state: no value beyond it
    starts: torch.Tensor | None = None  # a recurrent actor's state at each chunk's start (chunks, n_envs, state_size)


def gae(rewards: torch.Tensor, values: torch.Tensor, next_values: torch.Tensor, resets: torch.Tensor,
        terminations: torch.Tensor, gamma: float, lam: float) -> torch.Tensor:
    """Generalised advantage estimates for (T, N) tensors.

    `next_values` are the values of the states each step reached, before any reset: episodes cut by a time
    limit bootstrap from them, only true terminations count as zero. The trace stops at every reset.

    Args:
        rewards: (T, N) rewards.
        values: (T, N) values of the states acted in.
        next_values: (T, N) values of the states reached, before any reset.
        resets: (T, N) 1 where an episode ended with the step.
        terminations: (T, N) 1 where it ended in a true terminal state.
        gamma: The discount.
        lam: GAE's lambda.

    Returns:
        (T, N) advantages.

    Examples:
        >>> import torch
        >>> from rl.algos.ppo import gae
        >>> rewards, zeros = torch.ones(3, 2), torch.zeros(3, 2)
        >>> resets = torch.tensor([[0.0, 0.0], [0.0, 1.0], [0.0, 0.0]])  # environment 1's episode ends at step 1
        >>> gae(rewards, zeros, zeros, resets, zeros, gamma=0.9, lam=1.0)
        tensor([[2.7100, 1.9000],
                [1.9000, 1.0000],
                [1.0000, 1.0000]])
    """
    deltas = rewards + gamma * next_values * (1.0 - terminations) - values
    advantages = torch.zeros_like(deltas)
    running = torch.zeros_like(deltas[0])
    for t in reversed(range(len(deltas))):
        running = deltas[t] + gamma * lam * (1.0 - resets[t]) * running
        advantages[t] = running
    return advantages


class PPO:
    """PPO for any Gaussian actor (MLP or compiled circuit) with an MLP critic; see `rl.algos.base.Algorithm`.

    The caller builds (and seeds) the networks; `seed` seeds the environments and the exploration noise.
    Checkpoints hold the learner (networks, optimisers, normaliser, noise generator, step count) and the
    episodes in flight, so a resumed run continues exactly as an uninterrupted one.

    Args:
        actor: The Gaussian actor, its mean an MLP or a `CircuitActor` (stateful ones learn by truncated BPTT).
        critic: The critic.
        normalizer: The observation normaliser the networks share, updated after each update; None: none.
        spec: The environment.
        config: The hyperparameters.
        seed: Seeds the environments and the exploration noise.
        device: Where the networks learn.

    Raises:
        ValueError: A stateful actor's `bptt` does not divide the steps per environment in a segment.
        WorkerError: An environment worker failed to start.

    Examples:
        >>> import numpy as np
        >>> import torch
        >>> from rl.algos.ppo import PPO, PPOConfig
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.networks import Critic, GaussianActor, MeanMLP
        >>> spec = EnvSpec(links=4)
        >>> _ = torch.manual_seed(0)
        >>> actor = GaussianActor(MeanMLP(spec.obs_size, spec.action_size), spec.action_size)
        >>> config = PPOConfig(n_envs=2, workers=0, critic_process=False, segment=8, actor_epochs=1, critic_epochs=1)
        >>> algo = PPO(actor, Critic(spec.obs_size), None, spec, config, seed=0)
        >>> sorted(algo.train(algo.steps_per_round)), algo.env_steps  # one segment: 4 steps of 2 environments
        (['ppo/clip_fraction', 'ppo/epochs', 'ppo/kl', 'ppo/policy_loss', 'ppo/std', 'ppo/value_loss'], 8)
        >>> algo.act(np.zeros((1, spec.obs_size), dtype=np.float32)).shape
        (1, 3)
        >>> algo.close()
    """

    def __init__(self, actor: GaussianActor, critic: Critic, normalizer: ObservationNormalizer | None, spec: EnvSpec,
                 config: PPOConfig, seed: int, device: torch.device | str = "cpu"):
        self.device = torch.device(device)
        remote = config.critic_process and self.device.type == "cpu"
        if remote:
            CriticProcess.start_server()  # its imports overlap building the actor's optimiser below
        self.actor, self.critic, self.normalizer, self.config = actor.to(self.device), critic.to(self.device), normalizer, config
        self.steps_per_env = config.segment // config.n_envs
        self.steps_per_round = self.steps_per_env * config.n_envs  # a segment
        self.actor_optimizer = adam(trainable(actor), config.actor_lr)
        self.generator = torch.Generator(device=self.device).manual_seed(seed)
        self.recurrent = bool(getattr(actor.mean, "stateful", False))
        self.rollout_state = None  # a recurrent actor's state in the episodes in flight
        if self.recurrent:
            if self.steps_per_env % config.bptt:
                raise ValueError(f"bptt ({config.bptt}) must divide the steps per environment in a segment "
                                 f"({self.steps_per_env} = segment / n_envs)")
            self.rollout_state = actor.mean.circuit.initial_state(config.n_envs).to(self.device)
        self.announcement = self._announcement()
        workers, main_share = config.workers, False
        if workers is None and remote:  # the critic's process shares a core with a worker; this process steps too
            workers, main_share = max(0, (os.cpu_count() or 1) - 1), True
        learner = CriticProcess if remote else CriticFit
        self.critic_learner = learner(self.critic, config.critic_lr, config.critic_epochs, config.max_grad_norm)
        try:
            self.env = VectorEnv(spec, config.n_envs, seed=seed, workers=workers, main_share=main_share)
        except BaseException:
            self.critic_learner.close()
            raise
        self.observations = self.env.reset()
        self.env_steps = 0

    def _announcement(self) -> str | None:
        """What ncap-train says where tonic's epochs make a large stateful actor slow to learn (docs/whole-worm.md)."""
        if not self.recurrent or self.config.actor_epochs != PPOConfig.actor_epochs:
            return None
        layout = self.actor.mean.circuit.step_layout
        if layout.units <= LARGE_STATE:
            return None
        return (f"each of up to {self.config.actor_epochs} epochs a segment backpropagates through {layout.units} leaky neurons "
                f"over {layout.substeps} substeps a step; at this size fewer, larger steps run ~7x faster: "
                f"--set actor_epochs={LARGE_STATE_EPOCHS} --set actor_lr={LARGE_STATE_LR:g} (docs/whole-worm.md: "
                "the whole connectome's training-time tests past 900 within 4e5 steps, less steady beyond)")

    def train(self, steps: int) -> dict[str, float]:
        """Collect and learn from whole segments until at least `steps` more environment steps are taken.

        Args:
            steps: Environment steps to take at least.

        Returns:
            The updates' mean losses, KL, clip fraction, epochs and std, and the finished episodes' scores.
        """
        target = self.env_steps + steps
        updates: list[dict[str, float]] = []
        episodes = FinishedEpisodes(self.env.spec)
        while self.env_steps < target:
            segment = self._collect(episodes)
            with learner_threads(self.config.update_threads, self.env.workers):
                updates.append(self._update(segment))
        self.critic_learner.learnt()
        for update in updates:
            update["ppo/value_loss"] = update["ppo/value_loss"].result()
        return epoch_metrics(updates, episodes)

    def _collect(self, episodes: FinishedEpisodes) -> Segment:
        """Step every environment `steps_per_env` times, the policy called once per step on the whole batch."""
        observations, next_observations, actions, rewards, resets, terminations, starts = [], [], [], [], [], [], []
        for t in range(self.steps_per_env):
            obs = torch.from_numpy(self.observations).to(self.device)
            with torch.no_grad():
                if self.recurrent:
                    if t % self.config.bptt == 0:
                        starts.append(self.rollout_state)
                    mean, self.rollout_state = self.actor.mean.step(obs, self.rollout_state)
                    action = self.actor.around(mean, self.generator)
                else:
                    action = self.actor.sample(obs, self.generator)
            result = self.env.step(action.cpu().numpy())
            observations.append(obs)
            next_observations.append(torch.from_numpy(result.next_observations).to(self.device))
            actions.append(action)
            rewards.append(torch.from_numpy(result.rewards).to(self.device))
            resets.append(torch.from_numpy(result.resets).to(self.device))
            terminations.append(torch.from_numpy(result.terminations).to(self.device))
            episodes.add(result)
            self.observations = result.observations
        self.env_steps += self.steps_per_round
        return Segment(torch.stack(observations), torch.stack(next_observations), torch.stack(actions),
                       torch.stack(rewards), torch.stack(resets).float(), torch.stack(terminations).float(),
                       torch.stack(starts) if starts else None)

    def distribution(self, segment: Segment, inputs: torch.Tensor | None = None) -> DiagonalGaussian:
        """The actor's distribution at every step of the segment, flat (T * n_envs, action_size) as the observations.

        `inputs`: the actor's `inputs` of those observations, when already computed.

        A recurrent actor unrolls each `bptt`-step chunk from its stored start state, all chunks as one batch.

        Args:
            segment: The segment.
            inputs: The actor's `inputs` of its observations, when already computed.

        Returns:
            The actor's Gaussian at every step, (T * n_envs, action_size).
        """
        if not self.recurrent:
            return self.actor.distribution_of(self.actor.inputs(segment.observations.flatten(0, 1))
                                              if inputs is None else inputs)
        steps, n_envs = segment.observations.shape[:2]
        chunks, length = len(segment.starts), self.config.bptt
        # (T, N, obs) -> (chunk, L, N, obs) -> (L, chunk * N, obs): chunk c's step l of env n is row c * N + n
        obs = segment.observations.reshape(chunks, length, n_envs, -1).transpose(0, 1).reshape(length, chunks * n_envs, -1)
        means = self.actor.mean.unroll(obs, segment.starts.reshape(chunks * n_envs, -1))
        means = means.reshape(length, chunks, n_envs, -1).transpose(0, 1).reshape(steps * n_envs, -1)
        return self.actor.gaussian(means)

    def _update(self, segment: Segment) -> dict[str, Any]:
        """The critic's epochs (here or in its process) and full-batch actor epochs (KL early stop).

        The normaliser learns the segment last. The value loss is a future, read once the critic has learnt.
        """
        cfg = self.config
        obs = segment.observations.flatten(0, 1)
        actions = segment.actions.flatten(0, 1)
        values, next_values = (v.view_as(segment.rewards) for v in
                               self.critic_learner.values(obs, segment.next_observations.flatten(0, 1)))
        inputs = None if self.recurrent else self.actor.inputs(obs)  # encoded once for every epoch
        with torch.no_grad():
            old_log_probs = self.distribution(segment, inputs).log_prob(actions)
        advantages = gae(segment.rewards, values, next_values, segment.resets, segment.terminations,
                         cfg.gamma, cfg.gae_lambda)
        returns = (advantages + values).flatten()
        advantages = advantages.flatten()
        if cfg.normalize_advantages:
            advantages = (advantages - advantages.mean()) / (advantages.std(correction=0) + 1e-8)
        value_loss = self.critic_learner.fit(obs, returns)

        epochs = 0
        for _ in range(cfg.actor_epochs):
            epochs += 1
            distribution = self.distribution(segment, inputs)
            log_probs = distribution.log_prob(actions)
            ratio = torch.exp(log_probs - old_log_probs)
            clipped = ratio.clamp(1 - cfg.clip_ratio, 1 + cfg.clip_ratio)
            policy_loss = -torch.min(ratio * advantages, clipped * advantages).mean()
            loss = policy_loss - cfg.entropy_coef * distribution.entropy().mean()
            gradient_step(self.actor_optimizer, self.actor, loss, cfg.max_grad_norm)
            with torch.no_grad():
                kl = (old_log_probs - log_probs).mean().item()  # of the policy before this step, as tonic
                clip_fraction = (ratio != clipped).float().mean().item()
            if kl > cfg.target_kl:
                break

        if self.normalizer is not None:
            self.normalizer.update(obs)  # a tensor on the device: the statistics are updated where they live
        return {"ppo/policy_loss": policy_loss.item(), "ppo/value_loss": value_loss, "ppo/kl": kl,
                "ppo/clip_fraction": clip_fraction, "ppo/epochs": float(epochs),
                "ppo/std": self.actor.log_std.exp().mean().item()}

    def act(self, observations: np.ndarray) -> np.ndarray:
        """The actor's mean action: deterministic, for tests and evaluation.

        Args:
            observations: (n, obs_size) observations.

        Returns:
            (n, action_size) actions.
        """
        return deterministic_actions(self.actor, observations, self.device)

    def state_dict(self) -> dict[str, Any]:
        """Actor, critic, normaliser, optimisers, generator and environments, to resume exactly.

        Returns:
            Tensors and plain data by name.
        """
        return {"actor": self.actor.state_dict(), "critic": self.critic.state_dict(),
                "normalizer": None if self.normalizer is None else self.normalizer.state_dict(),
                "actor_optimizer": self.actor_optimizer.state_dict(), "critic_optimizer": self.critic_learner.optimizer_state(),
                "generator": self.generator.get_state(), "env_steps": self.env_steps, "env": self.env.state(),
                "rollout_state": self.rollout_state}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Resume from a `state_dict`.

        Args:
            state: `state_dict`'s data, from a PPO built with the same networks and settings.
        """
        self.actor.load_state_dict(state["actor"])
        self.critic_learner.load(state["critic"], state["critic_optimizer"])
        if self.normalizer is not None:
            self.normalizer.load_state_dict(state["normalizer"])
        self.actor_optimizer.load_state_dict(state["actor_optimizer"])
        self.generator.set_state(state["generator"])
        self.env_steps = state["env_steps"]
        self.observations = self.env.load_state(state["env"])
        if self.recurrent:
            self.rollout_state = state["rollout_state"].to(self.device)

    def close(self) -> None:
        """Stop the environment workers and the critic's process."""
        self.env.close()
        self.critic_learner.close()
