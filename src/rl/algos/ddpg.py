"""DDPG and D4PG with tonic's settings, as the seed trained its swimmers with D4PG.

One or more environments step with the deterministic actor plus Gaussian noise (uniform random actions
during the warm-up). Every step's transitions wait in an n-step window; once a window holds n steps its
oldest becomes one replay transition: the discounted rewards up to the first episode end, the observation
to bootstrap from (the one reached before any reset, so time limits bootstrap) and the discount to apply
(zero after a true termination). Every `steps_between_updates` environment steps, `updates_per_step_block`
gradient steps follow, each on a uniform batch: the critic regresses on the target networks' bootstrapped
returns (D4PG: cross-entropy to the categorical projection of the target distribution), then the actor
ascends the critic's expected Q, then the targets move by Polyak averaging.

The actor is any deterministic module mapping raw observations to actions (a compiled circuit, or an MLP
actor that normalises inside); observations are never normalised for everyone: the critic owns its own
normaliser, and every `ObservationNormalizer` in the actor or critic learns from each observation acted on.
"""

from __future__ import annotations

import copy
from collections import deque
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
import torch
from torch import nn

from ..envs import EnvSpec, VectorEnv
from ..networks import MLP, ObservationNormalizer
from .base import FinishedEpisodes, adam, deterministic_actions, epoch_metrics, gradient_step, learner_threads, trainable
from .replay import Replay, Step, n_step_transition
from .settings import SettingError, check_settings

__all__ = ["D4PG", "DDPG", "ActionCritic", "D4PGConfig", "DDPGConfig", "categorical_projection"]


@dataclass
class DDPGConfig:
    """DDPG's hyperparameters (`RunConfig.algo_config`); the defaults are tonic's DDPG with the seed's discount.

    Attributes:
        n_envs: Environments collecting (tonic trains off-policy with one).
        workers: Environment processes; None: one per core up to n_envs (none for one); 0: in-process.
        replay_size: Transitions the replay buffer holds.
        batch_size: Transitions per gradient step.
        steps_between_updates: Environment steps (all environments counted) between update blocks.
        updates_per_step_block: Gradient steps per block: one per environment step on average.
        warmup_steps: Uniform random actions, and no learning, for this many environment steps.
        actor_lr: The actor's Adam step size.
        critic_lr: The critic's Adam step size.
        tau: The Polyak step of the target networks after every gradient step.
        exploration_std: Gaussian noise on the actor's actions while collecting.
        gamma: The discount.
        critic_hidden: The critic's ReLU MLP sizes.
        distributional: A categorical critic over `atoms` returns in [v_min, v_max] (D4PG).
        atoms: The categorical critic's atoms.
        v_min: The lowest return it represents.
        v_max: The highest return it represents.
        n_step: Rewards summed per transition before bootstrapping.
        update_threads: Torch threads while learning; None: one per environment worker (they wait meanwhile).

    Raises:
        SettingError: A setting of the wrong type or out of range, or v_min not below v_max.

    Examples:
        >>> from rl.algos.ddpg import DDPGConfig
        >>> config = DDPGConfig(n_envs=4, warmup_steps=1000)
        >>> config.distributional, config.n_step, config.critic_hidden
        (False, 1, [256, 256])
        >>> DDPGConfig(v_min=1.0, v_max=0.0)
        Traceback (most recent call last):
        ...
        rl.algos.settings.SettingError: v_min: must be below v_max (0.0), got 1.0
    """

    n_envs: int = 1  # tonic trains off-policy with one environment
    workers: int | None = None  # environment processes; None: one per core up to n_envs (none for one), 0: in-process
    replay_size: int = 1_000_000
    batch_size: int = 100
    steps_between_updates: int = 50  # environment steps (all environments counted) between update blocks
    updates_per_step_block: int = 50  # gradient steps per block: one per environment step on average
    warmup_steps: int = 10_000  # uniform random actions, and no learning, for this many environment steps
    actor_lr: float = 1e-3
    critic_lr: float = 1e-3
    tau: float = 0.005  # Polyak step of the target networks after every gradient step
    exploration_std: float = 0.1  # Gaussian noise on the actor's actions while collecting
    gamma: float = 0.99
    critic_hidden: list[int] = field(default_factory=lambda: [256, 256])  # ReLU MLP
    distributional: bool = False  # True: a categorical critic over `atoms` returns in [v_min, v_max] (D4PG)
    atoms: int = 51
    v_min: float = -150.0
    v_max: float = 150.0
    n_step: int = 1  # rewards summed per transition before bootstrapping
    update_threads: int | None = None  # torch threads while learning; None: one per environment worker (they wait meanwhile)

    def __post_init__(self) -> None:
        check_settings(self, at_least={"n_envs": 1, "workers": 0, "replay_size": 1, "batch_size": 1, "steps_between_updates": 1,
                                       "updates_per_step_block": 0, "warmup_steps": 0, "exploration_std": 0, "gamma": 0,
                                       "critic_hidden": 1, "atoms": 2, "n_step": 1, "update_threads": 1},
                       above={"actor_lr": 0, "critic_lr": 0, "tau": 0}, at_most={"tau": 1, "gamma": 1})
        if not self.v_min < self.v_max:
            raise SettingError("v_min", f"must be below v_max ({self.v_max}), got {self.v_min}")


@dataclass
class D4PGConfig(DDPGConfig):
    """DDPG's settings with D4PG's categorical critic and 5-step returns, as tonic's D4PG.

    Every other field is `DDPGConfig`'s, with its default.

    Attributes:
        distributional: A categorical critic over `atoms` returns in [v_min, v_max]: True here.
        n_step: Rewards summed per transition before bootstrapping: 5 here.

    Raises:
        SettingError: A setting of the wrong type or out of range, or v_min not below v_max.

    Examples:
        >>> from rl.algos.ddpg import D4PGConfig
        >>> config = D4PGConfig(atoms=21)
        >>> config.distributional, config.n_step, config.atoms, (config.v_min, config.v_max)
        (True, 5, 21, (-150.0, 150.0))
    """

    distributional: bool = True
    n_step: int = 5


def categorical_projection(probs: torch.Tensor, returns: torch.Tensor, discounts: torch.Tensor,
                           support: torch.Tensor) -> torch.Tensor:
    """Project the distribution of returns + discounts * Z onto `support` (C51 / D4PG), for (B, K) probs.

    Each shifted atom, clipped to the support's range, splits its mass between its two neighbouring atoms
    in proportion to closeness, so mass beyond either edge lands on that edge. Two scatter-adds of (B, K)
    do it: ~17x faster on the CPU than the equivalent (B, K, K) triangular kernel.

    Args:
        probs: (B, K) probabilities over the support's atoms.
        returns: (B,) the n-step returns.
        discounts: (B,) the discounts of the bootstrapped distribution.
        support: (K,) evenly spaced atoms.

    Returns:
        (B, K) the projected probabilities.

    Examples:
        >>> import torch
        >>> from rl.algos.ddpg import categorical_projection
        >>> support = torch.linspace(-1.0, 1.0, 5)  # atoms -1, -0.5, 0, 0.5, 1
        >>> at_zero = torch.tensor([[0.0, 0.0, 1.0, 0.0, 0.0]])
        >>> categorical_projection(at_zero, torch.tensor([0.25]), torch.tensor([1.0]), support)  # between 0 and 0.5
        tensor([[0.0000, 0.0000, 0.5000, 0.5000, 0.0000]])
        >>> categorical_projection(at_zero, torch.tensor([5.0]), torch.tensor([0.5]), support)  # beyond the edge
        tensor([[0., 0., 0., 0., 1.]])
    """
    v_min, v_max, atoms = support[0], support[-1], support.numel()
    shifted = (returns[:, None] + discounts[:, None] * support).clamp(v_min, v_max)
    position = (shifted - v_min) / (v_max - v_min) * (atoms - 1)  # (B, K) fractional atom index
    lower = position.floor().clamp(max=atoms - 2)  # the last atom's mass goes to atoms-2 with weight 0 and atoms-1 with 1
    upper_share = position - lower
    index = lower.long()
    projected = torch.zeros_like(probs)
    projected.scatter_add_(1, index, probs * (1 - upper_share))
    projected.scatter_add_(1, index + 1, probs * upper_share)
    return projected


class ActionCritic(nn.Module):
    """Q(observations, actions) -> (B, outputs): one value (DDPG) or logits over return atoms (D4PG).

    It normalises its own observations, so the actor can read them raw.

    Args:
        obs_size: The observation's features.
        action_size: The actions' size.
        hidden: The ReLU MLP's hidden sizes.
        outputs: 1 (a value) or the number of atoms.

    Examples:
        >>> import torch
        >>> from rl.algos.ddpg import ActionCritic
        >>> _ = torch.manual_seed(0)
        >>> critic = ActionCritic(obs_size=16, action_size=3, hidden=[8], outputs=51)
        >>> critic(torch.zeros(2, 16), torch.zeros(2, 3)).shape
        torch.Size([2, 51])
    """

    def __init__(self, obs_size: int, action_size: int, hidden: list[int], outputs: int):
        super().__init__()
        self.normalizer = ObservationNormalizer(obs_size)
        self.net = MLP(obs_size + action_size, hidden, outputs, "relu")

    def forward(self, observations: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
        """Q(observations, actions): one value, or a distribution's logits for D4PG.

        Args:
            observations: (B, obs_size) raw observations.
            actions: (B, action_size) actions.

        Returns:
            (B, outputs).
        """
        return self.net(torch.cat([self.normalizer(observations), actions], -1))


class DDPG:
    """DDPG (or D4PG with `distributional`) for any deterministic actor; see `rl.algos.base.Algorithm`.

    The caller builds the actor; the critic is built here, initialised from `seed` alone (the global RNG
    is left as it was), and `seed` also seeds the environments, the exploration noise and the batches.
    Checkpoints hold the learner, its replay and the episodes in flight (the environments and the n-step
    window of unfinished transitions), so a resumed run continues exactly as an uninterrupted one.

    Args:
        actor: A deterministic module from raw observations to actions in [-1, 1] (a `CircuitActor`, a `MeanMLP`).
        spec: The environment.
        config: The hyperparameters; None: the class's `Config()`.
        seed: Seeds the critic, the environments, the exploration noise and the batches.
        device: Where the networks learn.

    Raises:
        ValueError: The warm-up is shorter than one n-step window of every environment.

    Examples:
        >>> import numpy as np
        >>> from rl.algos.ddpg import DDPG, DDPGConfig
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4)
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> config = DDPGConfig(workers=0, warmup_steps=2, steps_between_updates=2, updates_per_step_block=1, batch_size=2,
        ...                     replay_size=16, critic_hidden=[8])
        >>> algo = DDPG(actor, spec, config, seed=0)
        >>> sorted(algo.train(4)), algo.env_steps, algo.replay.size  # 2 random steps, then a gradient step every 2
        (['ddpg/actor_loss', 'ddpg/critic_loss', 'ddpg/q'], 4, 4)
        >>> algo.act(np.zeros((1, spec.obs_size), dtype=np.float32)).shape
        (1, 3)
        >>> algo.close()
    """

    Config: ClassVar[type[DDPGConfig]] = DDPGConfig  # the settings used when none are given

    def __init__(self, actor: nn.Module, spec: EnvSpec, config: DDPGConfig | None = None, seed: int = 0,
                 device: torch.device | str = "cpu"):
        config = self.Config() if config is None else config
        if config.warmup_steps < config.n_step * config.n_envs:
            raise ValueError(f"warmup_steps ({config.warmup_steps}) must cover n_step * n_envs "
                             f"({config.n_step * config.n_envs}) so the replay holds a transition at the first update")
        self.device = torch.device(device)
        self.actor, self.config = actor.to(self.device), config
        with torch.random.fork_rng(devices=[]):  # initialised on the CPU, then moved: the same critic on every device
            torch.manual_seed(seed)
            self.critic = ActionCritic(spec.obs_size, spec.action_size, config.critic_hidden,
                                       config.atoms if config.distributional else 1).to(self.device)
        # Targets share the online normalisers (as tonic's), so both read observations in the same units
        self.normalizers = list({id(m): m for net in (actor, self.critic) for m in net.modules()
                                 if isinstance(m, ObservationNormalizer)}.values())
        shared = {id(m): m for m in self.normalizers}
        self.target_actor = copy.deepcopy(actor, dict(shared))
        self.target_critic = copy.deepcopy(self.critic, dict(shared))
        for target in (self.target_actor, self.target_critic):
            target.requires_grad_(False)
        self.online_parameters = [*actor.parameters(), *self.critic.parameters()]  # Polyak-averaged into the targets
        self.target_parameters = [*self.target_actor.parameters(), *self.target_critic.parameters()]
        self.support = torch.linspace(config.v_min, config.v_max, config.atoms, device=self.device)
        self.actor_parameters = trainable(actor)
        self.actor_optimizer = adam(self.actor_parameters, config.actor_lr)
        self.critic_optimizer = adam(trainable(self.critic), config.critic_lr)
        self.generator = torch.Generator(device=self.device).manual_seed(seed)
        self.replay = Replay(config.replay_size, spec.obs_size, spec.action_size, self.device)
        self.action_size = spec.action_size
        self.env = VectorEnv(spec, config.n_envs, seed=seed, workers=config.workers)
        self.observations = self.env.reset()
        self.window: deque[Step] = deque(maxlen=config.n_step)
        self.env_steps = 0
        self.steps_per_round = config.n_envs  # one step of every environment
        self.blocks = 0  # update blocks done

    def train(self, steps: int) -> dict[str, float]:
        """Step the environments until at least `steps` more steps are taken, running each update block when due.

        The learner's metrics are averaged over this call's gradient steps; none during the warm-up.

        Args:
            steps: Environment steps to take at least.

        Returns:
            The mean actor and critic losses and Q, and the finished episodes' scores.
        """
        target = self.env_steps + steps
        updates: list[dict[str, torch.Tensor]] = []
        episodes = FinishedEpisodes(self.env.spec)
        while self.env_steps < target:
            self._interact(episodes)
            while self.blocks < self._blocks_due():
                self.blocks += 1
                with learner_threads(self.config.update_threads, self.env.workers):
                    updates.extend(self._update() for _ in range(self.config.updates_per_step_block))
        return epoch_metrics(updates, episodes)

    def _blocks_due(self) -> int:
        """The first block runs once the warm-up is over, then one every `steps_between_updates` steps."""
        cfg = self.config
        return 0 if self.env_steps < cfg.warmup_steps else (self.env_steps - cfg.warmup_steps) // cfg.steps_between_updates + 1

    def _interact(self, episodes: FinishedEpisodes) -> None:
        """One step of every environment; its transitions enter the n-step window, the oldest complete one the replay."""
        cfg = self.config
        obs = torch.from_numpy(self.observations).to(self.device)
        if self.env_steps < cfg.warmup_steps:
            actions = torch.rand((cfg.n_envs, self.action_size), generator=self.generator, device=self.device) * 2 - 1
        else:
            with torch.no_grad():
                mean = self.actor(obs)
            noise = torch.randn(mean.shape, generator=self.generator, dtype=mean.dtype, device=self.device)
            actions = (mean + cfg.exploration_std * noise).clamp(-1.0, 1.0)
        result = self.env.step(actions.cpu().numpy())
        self.window.append(Step(obs, actions, *(torch.from_numpy(a).to(self.device) for a in (
            result.rewards, result.next_observations, result.resets, result.terminations))))
        if len(self.window) == cfg.n_step:
            first = self.window[0]
            returns, next_observations, discounts = n_step_transition(
                torch.stack([s.rewards for s in self.window]), torch.stack([s.next_observations for s in self.window]),
                torch.stack([s.resets for s in self.window]), torch.stack([s.terminations for s in self.window]), cfg.gamma)
            self.replay.add(observations=first.observations, actions=first.actions, returns=returns,
                            next_observations=next_observations, discounts=discounts)
        for normalizer in self.normalizers:
            normalizer.update(obs)  # a tensor on the device: the statistics are updated where they live
        episodes.add(result)
        self.observations = result.observations
        self.env_steps += cfg.n_envs

    def _value(self, critic_out: torch.Tensor) -> torch.Tensor:
        """Q (B,) from the critic's output: the value itself, or the expectation over the atoms."""
        if self.config.distributional:
            return critic_out.softmax(-1) @ self.support
        return critic_out.squeeze(-1)

    def _update(self) -> dict[str, torch.Tensor]:
        """One critic step, one actor step and one Polyak step of the targets, on one replay batch."""
        cfg = self.config
        batch = self.replay.sample(cfg.batch_size, self.generator)
        obs, actions, returns, discounts = batch["observations"], batch["actions"], batch["returns"], batch["discounts"]
        with torch.no_grad():
            next_out = self.target_critic(batch["next_observations"], self.target_actor(batch["next_observations"]))
        out = self.critic(obs, actions)
        if cfg.distributional:
            target = categorical_projection(next_out.softmax(-1), returns, discounts, self.support)
            critic_loss = -(target * out.log_softmax(-1)).sum(-1).mean()
        else:
            critic_loss = (out.squeeze(-1) - (returns + discounts * next_out.squeeze(-1))).square().mean()
        gradient_step(self.critic_optimizer, self.critic, critic_loss)

        actor_loss = -self._value(self.critic(obs, self.actor(obs))).mean()
        self.actor_optimizer.zero_grad()
        actor_loss.backward(inputs=self.actor_parameters)  # the critic's gradients stay untouched
        self.actor_optimizer.step()

        with torch.no_grad():
            torch._foreach_lerp_(self.target_parameters, self.online_parameters, cfg.tau)
        return {"ddpg/actor_loss": actor_loss.detach(), "ddpg/critic_loss": critic_loss.detach(),
                "ddpg/q": self._value(out.detach()).mean()}  # tensors: read once per epoch, not once per update

    def act(self, observations: np.ndarray) -> np.ndarray:
        """The actor's action without exploration noise: deterministic, for tests and evaluation.

        Args:
            observations: (n, obs_size) observations.

        Returns:
            (n, action_size) actions.
        """
        return deterministic_actions(self.actor, observations, self.device)

    def state_dict(self) -> dict[str, Any]:
        """Networks, targets, optimisers, replay buffer, generator and environments, to resume exactly.

        Returns:
            Tensors and plain data by name.
        """
        return {"actor": self.actor.state_dict(), "critic": self.critic.state_dict(),
                "target_actor": self.target_actor.state_dict(), "target_critic": self.target_critic.state_dict(),
                "actor_optimizer": self.actor_optimizer.state_dict(), "critic_optimizer": self.critic_optimizer.state_dict(),
                "generator": self.generator.get_state(), "replay": self.replay.state_dict(),
                "env_steps": self.env_steps, "blocks": self.blocks, "env": self.env.state(),
                "window": [list(step) for step in self.window]}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Resume from a `state_dict`.

        Args:
            state: `state_dict`'s data, from a learner built with the same actor and settings.
        """
        self.actor.load_state_dict(state["actor"])
        self.critic.load_state_dict(state["critic"])
        self.target_actor.load_state_dict(state["target_actor"])
        self.target_critic.load_state_dict(state["target_critic"])
        self.actor_optimizer.load_state_dict(state["actor_optimizer"])
        self.critic_optimizer.load_state_dict(state["critic_optimizer"])
        self.generator.set_state(state["generator"])
        self.replay.load_state_dict(state["replay"])
        self.env_steps, self.blocks = state["env_steps"], state["blocks"]
        self.observations = self.env.load_state(state["env"])
        self.window.clear()
        self.window.extend(Step(*(t.to(self.device) for t in step)) for step in state["window"])

    def close(self) -> None:
        """Stop the environment workers."""
        self.env.close()


class D4PG(DDPG):
    """DDPG with a categorical critic and 5-step returns by default (D4PGConfig), as the seed trained with.

    Args:
        actor: A deterministic module from raw observations to actions in [-1, 1].
        spec: The environment.
        config: The hyperparameters; None: `D4PGConfig()`.
        seed: Seeds the critic, the environments, the exploration noise and the batches.
        device: Where the networks learn.

    Examples:
        >>> from rl.algos.ddpg import D4PG, D4PGConfig
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4)
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> config = D4PGConfig(workers=0, warmup_steps=5, steps_between_updates=2, updates_per_step_block=1, batch_size=2,
        ...                     replay_size=16, critic_hidden=[8], atoms=11)
        >>> algo = D4PG(actor, spec, config, seed=0)
        >>> sorted(algo.train(6)), algo.replay.size  # 5-step transitions: the first enters the replay at step 5
        (['ddpg/actor_loss', 'ddpg/critic_loss', 'ddpg/q'], 2)
        >>> algo.critic.net[-1].out_features  # logits over 11 return atoms
        11
        >>> algo.close()
    """

    Config = D4PGConfig
