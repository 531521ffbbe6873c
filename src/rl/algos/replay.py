"""Off-policy experience: n-step transitions from batched environment steps, and the replay buffer that holds them.

Every step's transitions wait in an n-step window; once a window holds n steps its oldest becomes one replay
transition (`n_step_transition`), stored as a row of `Replay`'s preallocated ring and sampled uniformly.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
import torch

__all__ = ["Replay", "n_step_transition"]


class Step(NamedTuple):
    """One batched environment step, (n_envs, ...) tensors."""

    observations: torch.Tensor
    actions: torch.Tensor
    rewards: torch.Tensor
    next_observations: torch.Tensor  # before any reset
    resets: torch.Tensor  # bool: an episode ended with this step
    terminations: torch.Tensor  # bool: a true terminal state, nothing to bootstrap from


def n_step_transition(rewards: torch.Tensor, next_observations: torch.Tensor, resets: torch.Tensor,
                      terminations: torch.Tensor, gamma: float) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The n-step transition starting at the first of n consecutive steps, for (n, N) tensors.

    Rewards are summed (discounted) up to and including the first episode end, if any; the returned
    observations (N, obs) are those reached at that last step, before any reset, and the discounts (N,) are
    gamma^steps, zero where that step was a true termination. So time limits bootstrap and terminations do not.

    Args:
        rewards: (n, N) rewards of n consecutive steps of N environments.
        next_observations: (n, N, obs) observations each step reached, before any reset.
        resets: (n, N) bool: an episode ended with the step.
        terminations: (n, N) bool: it ended in a true terminal state.
        gamma: The discount.

    Returns:
        (returns (N,), the observations to bootstrap from (N, obs), discounts (N,)).

    Examples:
        >>> import torch
        >>> from rl.algos.replay import n_step_transition
        >>> rewards = torch.ones(3, 2)
        >>> resets = torch.tensor([[False, False], [False, True], [False, False]])  # environment 1 ends at step 1
        >>> next_observations = torch.arange(6.0).reshape(3, 2, 1)
        >>> n_step_transition(rewards, next_observations, resets, torch.zeros(3, 2, dtype=torch.bool), gamma=0.5)
        (tensor([1.7500, 1.5000]), tensor([[4.],
                [3.]]), tensor([0.1250, 0.2500]))
    """
    n = rewards.shape[0]
    ended_before = (resets.cumsum(0) - resets.long()) > 0  # a step after an episode end belongs to the next one
    powers = gamma ** torch.arange(n, dtype=rewards.dtype, device=rewards.device)
    returns = (powers[:, None] * rewards * ~ended_before).sum(0)
    last = torch.where(resets.any(0), resets.float().argmax(0), n - 1)  # argmax: the first end
    envs = torch.arange(rewards.shape[1], device=rewards.device)
    discounts = gamma ** (last + 1).to(rewards.dtype) * ~terminations[last, envs]
    return returns, next_observations[last, envs], discounts


class Replay:
    """A replay buffer: transitions as the rows of one preallocated tensor used as a ring.

    Sampled uniformly with the learner's generator (on its device): one gather a batch, the fields column views of it.

    Args:
        capacity: The transitions it holds; the oldest are overwritten beyond.
        obs_size: The observation's features.
        action_size: The actions' size.
        device: Where the rows live.

    Examples:
        >>> import torch
        >>> from rl.algos.replay import Replay
        >>> replay = Replay(4, obs_size=2, action_size=1)
        >>> for returns in ([1.0, 2.0, 3.0], [4.0, 5.0]):  # five transitions: the fifth overwrites the first
        ...     n = len(returns)
        ...     replay.add(observations=torch.zeros(n, 2), actions=torch.ones(n, 1), returns=torch.tensor(returns),
        ...                next_observations=torch.ones(n, 2), discounts=torch.full((n,), 0.99))
        >>> replay.size, replay.position
        (4, 1)
        >>> batch = replay.sample(3, torch.Generator().manual_seed(0))
        >>> batch["observations"].shape, batch["returns"]
        (torch.Size([3, 2]), tensor([5., 4., 2.]))
    """

    SCALARS = ("returns", "discounts")  # one number per transition: (B,) when sampled

    def __init__(self, capacity: int, obs_size: int, action_size: int, device: torch.device | str = "cpu"):
        self.capacity, self.position, self.size, self.device = capacity, 0, 0, torch.device(device)
        widths = {"observations": obs_size, "actions": action_size, "returns": 1, "next_observations": obs_size, "discounts": 1}
        ends = np.cumsum(list(widths.values())).tolist()
        self.columns = {name: slice(end - width, end) for (name, width), end in zip(widths.items(), ends, strict=True)}
        self.rows = torch.zeros(capacity, ends[-1], device=self.device)

    def add(self, **fields: torch.Tensor) -> None:
        """Write a batch of transitions over the oldest ones once full.

        Args:
            **fields: `observations`, `actions`, `returns`, `next_observations`, `discounts`, one row per transition.
        """
        rows = torch.cat([fields[name].reshape(len(fields["returns"]), -1) for name in self.columns], 1)
        index = (self.position + torch.arange(len(rows), device=self.device)) % self.capacity
        self.rows[index] = rows
        self.position = (self.position + len(rows)) % self.capacity
        self.size = min(self.size + len(rows), self.capacity)

    def sample(self, batch_size: int, generator: torch.Generator) -> dict[str, torch.Tensor]:
        """`batch_size` transitions drawn uniformly, as named columns.

        Args:
            batch_size: Transitions to draw (with replacement).
            generator: The learner's generator, on the replay's device.

        Returns:
            The fields by name, (batch_size, width) or (batch_size,) for `returns` and `discounts`.
        """
        batch = self.rows[torch.randint(self.size, (batch_size,), generator=generator, device=self.device)]
        return self._fields(batch)

    def _fields(self, rows: torch.Tensor) -> dict[str, torch.Tensor]:
        fields = {name: rows[:, columns] for name, columns in self.columns.items()}
        return fields | {name: fields[name].squeeze(1) for name in self.SCALARS}

    def state_dict(self) -> dict[str, Any]:
        """The filled rows only, field by field, cloned: saving a view would write the whole preallocated storage.

        Returns:
            `position`, `size` and each field's filled rows.
        """
        return {"position": self.position, "size": self.size,
                **{name: field.clone() for name, field in self._fields(self.rows[: self.size]).items()}}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Refill the buffer from a `state_dict`.

        Args:
            state: `state_dict`'s data, from a replay of the same widths (and capacity).
        """
        self.position, self.size = state["position"], state["size"]
        for name, columns in self.columns.items():
            self.rows[: self.size, columns] = state[name].reshape(self.size, -1)
