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

__all__ = ["ACTIVATIONS", "MLP", "Activation", "Critic", "DiagonalGaussian", "GaussianActor", "MeanMLP", "ObservationNormalizer"]

Activation = Literal["tanh", "relu"]  # an activation's name
ACTIVATIONS: dict[str, type[nn.Module]] = {"tanh": nn.Tanh, "relu": nn.ReLU}  # the module of each


class MLP(nn.Sequential):
    """Linear layers with an activation between them and none after the last, PyTorch's default init (as tonic).

    Args:
        in_size: The input's features.
        hidden: The hidden layers' sizes.
        out_size: The output's features.
        activation: 'tanh' or 'relu'.

    Examples:
        >>> import torch
        >>> from rl.networks import MLP
        >>> _ = torch.manual_seed(0)
        >>> mlp = MLP(4, [8, 8], 2)
        >>> [type(layer).__name__ for layer in mlp]
        ['Linear', 'Tanh', 'Linear', 'Tanh', 'Linear']
        >>> mlp(torch.zeros(3, 4)).shape
        torch.Size([3, 2])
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

    Examples:
        >>> import numpy as np
        >>> import torch
        >>> from rl.networks import ObservationNormalizer
        >>> normalizer = ObservationNormalizer(2)
        >>> normalizer.update(np.array([[1.0, 10.0], [3.0, 10.0]]))
        >>> normalizer.mean, normalizer.std  # the constant feature's std floored at 1e-2
        (tensor([ 2., 10.], dtype=torch.float64), tensor([1.0000, 0.0100], dtype=torch.float64))
        >>> normalizer(torch.tensor([[2.0, 10.0], [4.0, 11.0]]))  # clipped to ±5
        tensor([[0., 0.],
                [2., 5.]])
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
        """(observations - mean) / std, clipped to ±clip, in the observations' own dtype.

        Args:
            observations: (..., size) observations.

        Returns:
            The normalised observations, like `observations`.
        """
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
        """Merge a batch (n, size) of observations into the running statistics.

        Args:
            observations: (n, size) observations, an array or a tensor; an empty batch changes nothing.
        """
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

    Attributes:
        mean: The means (batch, actions).
        log_std: The log standard deviation per action (actions,).

    Examples:
        >>> import torch
        >>> from rl.networks import DiagonalGaussian
        >>> gaussian = DiagonalGaussian(torch.zeros(2, 3), torch.zeros(3))
        >>> gaussian.log_prob(torch.zeros(2, 3)), gaussian.entropy()
        (tensor([-2.7568, -2.7568]), tensor([4.2568, 4.2568]))
        >>> torch.distributions.Normal(torch.zeros(2, 3), 1.0).log_prob(torch.zeros(2, 3)).sum(-1)
        tensor([-2.7568, -2.7568])
    """

    mean: torch.Tensor
    log_std: torch.Tensor  # (actions,)

    @property
    def stddev(self) -> torch.Tensor:
        """The standard deviation per action, broadcast to the mean's shape."""
        return self.log_std.exp().expand_as(self.mean)

    def log_prob(self, actions: torch.Tensor) -> torch.Tensor:
        """`log p(actions)`, (batch,).

        Args:
            actions: (batch, actions) actions.

        Returns:
            Their log-densities, summed over the actions.
        """
        scale = self.log_std.exp()
        return (-((actions - self.mean) ** 2) / (2 * scale**2) - scale.log() - math.log(math.sqrt(2 * math.pi))).sum(-1)

    def entropy(self) -> torch.Tensor:
        """The entropy, (batch,).

        Returns:
            The entropy of each row's distribution, summed over the actions.
        """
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

    Examples:
        >>> import torch
        >>> from rl.networks import GaussianActor, MeanMLP
        >>> _ = torch.manual_seed(0)
        >>> actor = GaussianActor(MeanMLP(4, 2, hidden=(8,)), action_size=2, std=0.5)
        >>> observations = torch.zeros(3, 4)
        >>> actor(observations).shape, actor.distribution(observations).stddev
        (torch.Size([3, 2]), tensor([[0.5000, 0.5000],
                [0.5000, 0.5000],
                [0.5000, 0.5000]]))
        >>> actions = actor.sample(observations, torch.Generator().manual_seed(0))
        >>> actions.shape, [name for name, _ in actor.named_buffers()]  # a fixed std is a buffer
        (torch.Size([3, 2]), ['log_std'])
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
        """The deterministic (test) action: the distribution's mean.

        Args:
            observations: (batch, obs_size) observations.

        Returns:
            The mean actions (batch, action_size).
        """
        return self.mean(observations)

    def distribution(self, observations: torch.Tensor) -> DiagonalGaussian:
        """The action distribution for `observations`.

        Args:
            observations: (batch, obs_size) observations.

        Returns:
            The Gaussian around their mean actions.
        """
        return self.gaussian(self.mean(observations))

    def inputs(self, observations: torch.Tensor) -> torch.Tensor:
        """What the mean network reads of `observations` before any learnable weight.

        Once for many evaluations (PPO's epochs on one segment): its `inputs` where it splits its forward so (`from_inputs` the
        rest, as `MeanMLP` and the circuit actor do), else the observations themselves.

        Args:
            observations: (batch, obs_size) observations.

        Returns:
            The mean network's inputs, without gradient.
        """
        split = getattr(self.mean, "inputs", None)
        return observations if split is None else split(observations)

    def distribution_of(self, inputs: torch.Tensor) -> DiagonalGaussian:
        """`distribution` of the observations whose `inputs` these are.

        Args:
            inputs: `inputs`' output.

        Returns:
            The Gaussian around the mean actions.
        """
        return self.gaussian(getattr(self.mean, "from_inputs", self.mean)(inputs))

    def sample(self, observations: torch.Tensor, generator: torch.Generator | None = None) -> torch.Tensor:
        """Exploration actions drawn from `generator`, so a run's randomness is its own and can be checkpointed.

        Args:
            observations: (batch, obs_size) observations.
            generator: The noise's generator; None: torch's global one.

        Returns:
            The sampled actions (batch, action_size), not clipped.
        """
        return self.around(self.mean(observations), generator)

    def around(self, mean: torch.Tensor, generator: torch.Generator | None = None) -> torch.Tensor:
        """Exploration actions around given mean actions (a recurrent mean computed by its caller).

        Args:
            mean: The mean actions (batch, action_size).
            generator: The noise's generator; None: torch's global one.

        Returns:
            mean + std x standard normal noise.
        """
        noise = torch.randn(mean.shape, generator=generator, dtype=mean.dtype, device=mean.device)
        return mean + self.log_std.exp() * noise

    def gaussian(self, mean: torch.Tensor) -> DiagonalGaussian:
        """The action distribution around `mean`, with the actor's std.

        Args:
            mean: The mean actions (batch, action_size).

        Returns:
            The Gaussian.
        """
        return DiagonalGaussian(mean, self.log_std)


class MeanMLP(nn.Sequential):
    """Mean-action network for `GaussianActor`: normalise (with a normaliser), MLP, tanh (tonic's Gaussian head with a tanh loc).

    `inputs` then `from_inputs` is `forward` in two parts, as the critic's `inputs` then `value`.

    Args:
        obs_size: The observation's features.
        action_size: The actions' size.
        hidden: The hidden layers' sizes.
        activation: 'tanh' or 'relu'.
        normalizer: Normalises the observations first; None: they are read raw.

    Examples:
        >>> import torch
        >>> from rl.networks import MeanMLP, ObservationNormalizer
        >>> _ = torch.manual_seed(0)
        >>> mean = MeanMLP(4, 2, hidden=(8,), normalizer=ObservationNormalizer(4))
        >>> [type(layer).__name__ for layer in mean]
        ['ObservationNormalizer', 'MLP', 'Tanh']
        >>> observations = torch.zeros(3, 4)
        >>> torch.equal(mean.from_inputs(mean.inputs(observations)), mean(observations))
        True
    """

    def __init__(self, obs_size: int, action_size: int, hidden: Sequence[int] = (64, 64), activation: Activation = "tanh",
                 normalizer: ObservationNormalizer | None = None):
        layers = [] if normalizer is None else [normalizer]
        super().__init__(*layers, MLP(obs_size, hidden, action_size, activation), nn.Tanh())

    def inputs(self, observations: torch.Tensor) -> torch.Tensor:
        """The observations normalised (when there is a normaliser), without gradient.

        Args:
            observations: (batch, obs_size) observations.

        Returns:
            What the MLP reads.
        """
        if len(self) == 2:
            return observations
        with torch.no_grad():
            return self[0](observations)

    def from_inputs(self, inputs: torch.Tensor) -> torch.Tensor:
        """The mean action from normalised inputs (`inputs`' output).

        Args:
            inputs: `inputs`' output.

        Returns:
            The mean actions (batch, action_size), in [-1, 1].
        """
        return self[-1](self[-2](inputs))


class Critic(nn.Module):
    """State-value function V(observations) -> (batch,) on normalised observations.

    `inputs` then `value` is `forward` in two parts, so a learner fitting it for many epochs on one batch normalises
    that batch once.

    Args:
        obs_size: The observation's features.
        hidden: The hidden layers' sizes.
        activation: 'tanh' or 'relu'.
        normalizer: Normalises the observations first; None: they are read raw.

    Examples:
        >>> import torch
        >>> from rl.networks import Critic, ObservationNormalizer
        >>> _ = torch.manual_seed(0)
        >>> critic = Critic(4, hidden=(8,), normalizer=ObservationNormalizer(4))
        >>> observations = torch.zeros(3, 4)
        >>> critic(observations).shape, torch.equal(critic.value(critic.inputs(observations)), critic(observations))
        (torch.Size([3]), True)
    """

    def __init__(self, obs_size: int, hidden: Sequence[int] = (64, 64), activation: Activation = "tanh",
                 normalizer: ObservationNormalizer | None = None):
        super().__init__()
        layers = [] if normalizer is None else [normalizer]
        self.net = nn.Sequential(*layers, MLP(obs_size, hidden, 1, activation))

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        """V(observations), (batch,).

        Args:
            observations: (batch, obs_size) observations.

        Returns:
            The values (batch,).
        """
        return self.value(self.inputs(observations))

    def inputs(self, observations: torch.Tensor) -> torch.Tensor:
        """The observations as the network reads them: normalised (when it has a normaliser), without gradient.

        Args:
            observations: (batch, obs_size) observations.

        Returns:
            What the MLP reads.
        """
        with torch.no_grad():
            return self.net[:-1](observations)

    def value(self, inputs: torch.Tensor) -> torch.Tensor:
        """V from normalised inputs (`inputs`' output), (batch,).

        Args:
            inputs: `inputs`' output.

        Returns:
            The values (batch,).
        """
        return self.net[-1](inputs).squeeze(-1)
