"""The plain networks PPO trains: MLPs, a running observation normaliser, a Gaussian actor and a critic.

The Gaussian actor wraps any module mapping raw observations to mean actions, an MLP here or a compiled
circuit from `rl.policies`. Circuits read raw joint angles and the time feature, so observations are
normalised inside the MLP actor and the critic only, never by the algorithm for everyone.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import Literal

import numpy as np
import torch
from torch import nn

Activation = Literal["tanh", "relu"]
ACTIVATIONS: dict[str, type[nn.Module]] = {"tanh": nn.Tanh, "relu": nn.ReLU}


class MLP(nn.Sequential):
    """Linear layers with an activation between them and none after the last, PyTorch's default init (as tonic)."""

    def __init__(self, in_size: int, hidden: Sequence[int], out_size: int, activation: Activation = "tanh"):
        sizes = [in_size, *hidden, out_size]
        layers: list[nn.Module] = []
        for i, (n_in, n_out) in enumerate(itertools.pairwise(sizes)):
            layers.append(nn.Linear(n_in, n_out))
            if i < len(sizes) - 2:
                layers.append(ACTIVATIONS[activation]())
        super().__init__(*layers)


class ObservationNormalizer(nn.Module):
    """Running mean and variance of every observation seen, used to centre and scale network inputs.

    Statistics accumulate in float64 with Chan et al.'s parallel update, so merging a whole segment at once
    gives the same result as merging observation by observation. They live in buffers, so they travel with
    the state dict of every module that holds this normaliser. The std is floored at 1e-2 (as tonic's MeanStd),
    so a nearly constant feature is not blown up.
    """

    def __init__(self, size: int, clip: float = 5.0):
        super().__init__()
        self.clip = clip
        self.register_buffer("count", torch.zeros((), dtype=torch.float64))
        self.register_buffer("mean", torch.zeros(size, dtype=torch.float64))
        self.register_buffer("var", torch.ones(size, dtype=torch.float64))

    @property
    def std(self) -> torch.Tensor:
        return self.var.sqrt().clamp_min(1e-2)

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        """(observations - mean) / std, clipped to ±clip, in the observations' own dtype."""
        mean, std = self._statistics(observations.dtype)
        return ((observations - mean) / std).clamp(-self.clip, self.clip)

    def _statistics(self, dtype: torch.dtype) -> tuple[torch.Tensor, torch.Tensor]:
        """Mean and std in `dtype`, converted again only once the float64 statistics have changed.

        A learner normalises several batches between two updates (D4PG: three per gradient step).
        The cache is keyed by the buffers themselves and their versions, which every in-place change
        (update, load_state_dict) bumps and copies keep.
        """
        mean, var, versions = self.mean, self.var, (self.mean._version, self.var._version)
        cached = self.__dict__.get("_cached")
        if cached is None or cached[:2] != (dtype, versions) or cached[2] is not mean or cached[3] is not var:
            cached = self._cached = (dtype, versions, mean, var, mean.to(dtype), self.std.to(dtype))
        return cached[4], cached[5]

    normalize = forward

    def update(self, observations: np.ndarray) -> None:
        """Merge a batch (n, size) of observations into the running statistics."""
        batch = torch.as_tensor(observations, dtype=torch.float64).reshape(-1, self.mean.numel())
        n = batch.shape[0]
        if n == 0:
            return
        batch_mean, batch_var = batch.mean(0), batch.var(0, correction=0)
        total = self.count + n
        delta = batch_mean - self.mean
        m2 = self.var * self.count + batch_var * n + delta.square() * self.count * n / total
        self.mean += delta * n / total
        self.var.copy_(m2 / total)
        self.count.copy_(total)


class GaussianActor(nn.Module):
    """A diagonal Gaussian around `mean(observations)`; the std is a fixed buffer or a learnt parameter.

    Either way it is stored as `log_std`, so checkpoints of both kinds have the same keys.
    """

    def __init__(self, mean: nn.Module, action_size: int, std: float = 0.1, learnable_std: bool = False):
        super().__init__()
        self.mean = mean
        log_std = torch.full((action_size,), math.log(std))
        if learnable_std:
            self.log_std = nn.Parameter(log_std)
        else:
            self.register_buffer("log_std", log_std)

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        """The deterministic (test) action: the distribution's mean."""
        return self.mean(observations)

    def distribution(self, observations: torch.Tensor) -> torch.distributions.Normal:
        return self.gaussian(self.mean(observations))

    def sample(self, observations: torch.Tensor, generator: torch.Generator | None = None) -> torch.Tensor:
        """Exploration actions drawn from `generator`, so a run's randomness is its own and can be checkpointed."""
        return self.around(self.mean(observations), generator)

    def around(self, mean: torch.Tensor, generator: torch.Generator | None = None) -> torch.Tensor:
        """Exploration actions around given mean actions (a recurrent mean computed by its caller)."""
        noise = torch.randn(mean.shape, generator=generator, dtype=mean.dtype, device=mean.device)
        return mean + self.log_std.exp() * noise

    def gaussian(self, mean: torch.Tensor) -> torch.distributions.Normal:
        return torch.distributions.Normal(mean, self.log_std.exp().expand_as(mean))


def mlp_actor(obs_size: int, action_size: int, hidden: Sequence[int] = (64, 64), activation: Activation = "tanh",
              normalizer: ObservationNormalizer | None = None) -> nn.Sequential:
    """Mean-action network for `GaussianActor`: normalise, MLP, tanh (tonic's Gaussian head with a tanh loc)."""
    layers = [] if normalizer is None else [normalizer]
    return nn.Sequential(*layers, MLP(obs_size, hidden, action_size, activation), nn.Tanh())


class Critic(nn.Module):
    """State-value function V(observations) -> (batch,) on normalised observations."""

    def __init__(self, obs_size: int, hidden: Sequence[int] = (64, 64), activation: Activation = "tanh",
                 normalizer: ObservationNormalizer | None = None):
        super().__init__()
        layers = [] if normalizer is None else [normalizer]
        self.net = nn.Sequential(*layers, MLP(obs_size, hidden, 1, activation))

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        return self.net(observations).squeeze(-1)
