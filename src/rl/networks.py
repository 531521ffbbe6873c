"""The plain networks PPO trains: MLPs, a running observation normaliser, a Gaussian actor and a critic.

The Gaussian actor wraps any module mapping raw observations to mean actions, an MLP here or a compiled
circuit from `rl.policies`. Circuits read raw joint angles and the time feature, so observations are
normalised inside the MLP actor and the critic only, never by the algorithm for everyone.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import Literal, NamedTuple

import numpy as np
import torch
from torch import nn

Activation = Literal["tanh", "relu"]
ACTIVATIONS: dict[str, type[nn.Module]] = {"tanh": nn.Tanh, "relu": nn.ReLU}


class MLP(nn.Sequential):
    """Linear layers with an activation between them and none after the last, PyTorch's default init (as tonic).

    Args:
        in_size: The input's features.
        hidden: The hidden layers' sizes.
        out_size: The output's features.
        activation: 'tanh' or 'relu'.
    """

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

    Args:
        size: The observation's features.
        clip: Normalised values are clipped to [-clip, clip].
    """

    def __init__(self, size: int, clip: float = 5.0):
        super().__init__()
        self.clip = clip
        self.register_buffer("count", torch.zeros((), dtype=torch.float64))
        self.register_buffer("mean", torch.zeros(size, dtype=torch.float64))
        self.register_buffer("var", torch.ones(size, dtype=torch.float64))

    @property
    def std(self) -> torch.Tensor:
        """The running standard deviation, floored at 1e-2."""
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


class DiagonalGaussian(NamedTuple):
    """Independent Gaussians around `mean` (batch, actions) with one std per action, densities summed over actions.

    torch.distributions.Normal's log-density and entropy with the same float operations (the same values, bit for
    bit), without its argument checks and with the std's log taken per action rather than over the batch: PPO
    evaluates it up to 80 times a segment (circuit PPO: 178 -> 143 ms of actor epochs per 4096-step segment).
    """

    mean: torch.Tensor
    log_std: torch.Tensor  # (actions,)

    @property
    def stddev(self) -> torch.Tensor:
        """The standard deviation per action, broadcast to the mean's shape."""
        return self.log_std.exp().expand_as(self.mean)

    def log_prob(self, actions: torch.Tensor) -> torch.Tensor:
        """`log p(actions)`, (batch,)."""
        scale = self.log_std.exp()
        return (-((actions - self.mean) ** 2) / (2 * scale**2) - scale.log() - math.log(math.sqrt(2 * math.pi))).sum(-1)

    def entropy(self) -> torch.Tensor:
        """(batch,)."""
        per_action = 0.5 + 0.5 * math.log(2 * math.pi) + self.log_std.exp().log()
        return per_action.expand_as(self.mean).sum(-1)


class GaussianActor(nn.Module):
    """A diagonal Gaussian around `mean(observations)`; the std is a fixed buffer or a learnt parameter.

    Either way it is stored as `log_std`, so checkpoints of both kinds have the same keys.

    Args:
        mean: The mean-action network (`MeanMLP`, or a `CircuitActor`).
        action_size: The actions' size.
        std: The initial (or fixed) standard deviation.
        learnable_std: Learn the std.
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

    def distribution(self, observations: torch.Tensor) -> DiagonalGaussian:
        """The action distribution for `observations`."""
        return self.gaussian(self.mean(observations))

    def inputs(self, observations: torch.Tensor) -> torch.Tensor:
        """What the mean network reads of `observations` before any learnable weight.

        Once for many evaluations (PPO's epochs on one segment): its `inputs` where it splits its forward so (`from_inputs` the
        rest, as `MeanMLP` and the circuit actor do), else the observations themselves.
        """
        split = getattr(self.mean, "inputs", None)
        return observations if split is None else split(observations)

    def distribution_of(self, inputs: torch.Tensor) -> DiagonalGaussian:
        """`distribution` of the observations whose `inputs` these are."""
        return self.gaussian(getattr(self.mean, "from_inputs", self.mean)(inputs))

    def sample(self, observations: torch.Tensor, generator: torch.Generator | None = None) -> torch.Tensor:
        """Exploration actions drawn from `generator`, so a run's randomness is its own and can be checkpointed."""
        return self.around(self.mean(observations), generator)

    def around(self, mean: torch.Tensor, generator: torch.Generator | None = None) -> torch.Tensor:
        """Exploration actions around given mean actions (a recurrent mean computed by its caller)."""
        noise = torch.randn(mean.shape, generator=generator, dtype=mean.dtype, device=mean.device)
        return mean + self.log_std.exp() * noise

    def gaussian(self, mean: torch.Tensor) -> DiagonalGaussian:
        """The action distribution around `mean`, with the actor's std."""
        return DiagonalGaussian(mean, self.log_std)


class MeanMLP(nn.Sequential):
    """Mean-action network for `GaussianActor`: normalise (with a normaliser), MLP, tanh (tonic's Gaussian head with a tanh loc).

    `inputs` then `from_inputs` is `forward` in two parts, as the critic's `inputs` then `value`.
    """

    def __init__(self, obs_size: int, action_size: int, hidden: Sequence[int] = (64, 64), activation: Activation = "tanh",
                 normalizer: ObservationNormalizer | None = None):
        layers = [] if normalizer is None else [normalizer]
        super().__init__(*layers, MLP(obs_size, hidden, action_size, activation), nn.Tanh())

    def inputs(self, observations: torch.Tensor) -> torch.Tensor:
        """The observations normalised (when there is a normaliser), without gradient."""
        if len(self) == 2:
            return observations
        with torch.no_grad():
            return self[0](observations)

    def from_inputs(self, inputs: torch.Tensor) -> torch.Tensor:
        """The mean action from normalised inputs (`inputs`' output)."""
        return self[-1](self[-2](inputs))


class Critic(nn.Module):
    """State-value function V(observations) -> (batch,) on normalised observations.

    `inputs` then `value` is `forward` in two parts, so a learner fitting it for many epochs on one batch normalises
    that batch once.
    """

    def __init__(self, obs_size: int, hidden: Sequence[int] = (64, 64), activation: Activation = "tanh",
                 normalizer: ObservationNormalizer | None = None):
        super().__init__()
        layers = [] if normalizer is None else [normalizer]
        self.net = nn.Sequential(*layers, MLP(obs_size, hidden, 1, activation))

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        """V(observations), (batch,)."""
        return self.value(self.inputs(observations))

    def inputs(self, observations: torch.Tensor) -> torch.Tensor:
        """The observations as the network reads them: normalised (when it has a normaliser), without gradient."""
        with torch.no_grad():
            return self.net[:-1](observations)

    def value(self, inputs: torch.Tensor) -> torch.Tensor:
        """V from normalised inputs (`inputs`' output), (batch,)."""
        return self.net[-1](inputs).squeeze(-1)
