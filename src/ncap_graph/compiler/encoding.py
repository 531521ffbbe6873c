"""The input layer, defined once for torch and numpy: joint angles, oscillators and control signals.

Layer 0 holds, in the plan's order, every per-joint input class's copy of the joint angles (B, n_joints), then
each oscillator's square wave (on in the first half of its period for a dorsal phase, the second for a ventral
one, at step t rounded), then each control signal the circuit reads (B, 1).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from .plan import Plan

__all__ = ["InputLayout"]


@dataclass(frozen=True)
class InputLayout:
    """What the input layer holds, and in what order: the joint angles, the oscillators and the control signals.

    Attributes:
        n_joints: The body's joints.
        joint_classes: The per-joint input classes: each holds a copy of the joint angles.
        oscillators: Per oscillator input: (period, half period, dorsal), in control steps.
        signals: The control signals the circuit reads, in input order.

    Examples:
        >>> import ncap_graph as ng
        >>> from ncap_graph.compiler.encoding import InputLayout
        >>> layout = InputLayout.from_plan(ng.compile_circuit("swimmer_navigate", joints=2).plan)
        >>> layout.oscillators, layout.signals
        (((60.0, 30.0, True), (60.0, 30.0, False)), ('target_x', 'target_y'))
    """

    n_joints: int
    joint_classes: int  # per-joint input classes: each reads the joint angles
    oscillators: tuple[tuple[float, float, bool], ...]  # (period, half period, dorsal) per oscillator input
    signals: tuple[str, ...]  # control signals, in input order

    @classmethod
    def from_plan(cls, plan: Plan) -> InputLayout:
        """The layout of the plan's inputs.

        Args:
            plan: The layered plan (`make_plan`).

        Returns:
            What its input layer holds.
        """
        joint_inputs = [i for i in plan.inputs if i.kind == "joint_angle"]
        n_joints = 1 + max((i.joint for i in joint_inputs), default=-1)
        oscillators = tuple((float(o.period), float(o.period // 2), o.phase == "dorsal")
                            for o in plan.inputs if o.kind == "oscillator")
        return cls(n_joints, len(joint_inputs) // max(n_joints, 1), oscillators,
                   tuple(i.signal for i in plan.inputs if i.kind == "control"))

    def encode_torch(self, joint_pos: torch.Tensor, timesteps: torch.Tensor | int, controls: Mapping[str, Any],
                     dtype: torch.dtype) -> torch.Tensor:
        """(B, n_inputs) from joint angles (..., n_joints) and the step: one index for all, or one per row (..., 1).

        Args:
            joint_pos: Joint angles over their limits, in [-1, 1], shape (..., n_joints).
            timesteps: The control step: one index for every row, or one per row (..., 1) (rounded).
            controls: Each control signal the circuit reads, by name, shape (..., 1).
            dtype: The input layer's dtype.

        Returns:
            The input layer, one row per sample, in the plan's input order.

        Raises:
            ValueError: `joint_pos` has another number of joints, or a control signal the circuit reads is missing.

        Examples:
            >>> import torch
            >>> import ncap_graph as ng
            >>> from ncap_graph.compiler.encoding import InputLayout
            >>> layout = InputLayout.from_plan(ng.compile_circuit("swimmer_navigate", joints=2).plan)
            >>> controls = {"target_x": torch.ones(1, 1), "target_y": torch.zeros(1, 1)}
            >>> layout.encode_torch(torch.tensor([[0.5, -0.5]]), 30, controls, torch.float32)  # step 30: the ventral half
            tensor([[ 0.5000, -0.5000,  0.0000,  1.0000,  1.0000,  0.0000]])
        """
        if joint_pos.shape[-1] != self.n_joints:
            raise ValueError(f"joint_pos has {joint_pos.shape[-1]} joints; this circuit was compiled for {self.n_joints}")
        q = _torch_rows(joint_pos, self.n_joints, dtype)
        t = None
        if self.oscillators:
            t = (torch.full((q.shape[0], 1), float(timesteps), dtype=dtype, device=q.device) if isinstance(timesteps, int)
                 else _torch_rows(timesteps, 1, dtype).round())
        return self._encode(_TORCH, q, t, controls, dtype)

    def encode_numpy(self, joint_pos: np.ndarray, timesteps: np.ndarray, controls: Mapping[str, Any],
                     dtype: np.dtype) -> np.ndarray:
        """`encode_torch` in numpy: joint angles (B, n_joints), step indices (B, 1), controls (B, 1), of `dtype`.

        Args:
            joint_pos: Joint angles over their limits, shape (B, n_joints).
            timesteps: Each row's control step, shape (B, 1).
            controls: Each control signal the circuit reads, by name, shape (B, 1).
            dtype: The input layer's dtype.

        Returns:
            The input layer (B, n_inputs).

        Raises:
            ValueError: A control signal the circuit reads is missing.

        Examples:
            >>> import numpy as np
            >>> import ncap_graph as ng
            >>> from ncap_graph.compiler.encoding import InputLayout
            >>> layout = InputLayout.from_plan(ng.compile_circuit("swimmer", joints=2).plan)
            >>> layout.encode_numpy(np.zeros((2, 2)), np.array([[0], [30]]), {}, np.dtype(np.float32))
            array([[0., 0., 1., 0.],
                   [0., 0., 0., 1.]], dtype=float32)
        """
        return self._encode(_NUMPY, joint_pos, np.round(timesteps) if self.oscillators else None, controls, dtype)

    def _encode(self, xp: _Torch | _Numpy, q, t, controls: Mapping[str, Any], dtype):
        pieces = [q] * self.joint_classes
        first_half: dict[float, Any] = {}
        for period, half, dorsal in self.oscillators:
            if period not in first_half:
                first_half[period] = xp.cast(xp.remainder(t, period, dtype) < half, dtype)
            pieces.append(first_half[period] if dorsal else 1.0 - first_half[period])
        for signal in self.signals:
            value = controls.get(signal)
            if value is None:
                raise ValueError(f"this circuit reads the control signal '{signal}'; pass it (shape (..., 1))")
            pieces.append(xp.column(value, dtype))
        return xp.concat(pieces, dtype)


def _torch_rows(x: torch.Tensor, width: int, dtype: torch.dtype) -> torch.Tensor:
    """`x` as (rows, width) of `dtype`; x itself where it already is (a rollout's every step: no dispatch)."""
    if x.dim() != 2 or x.shape[1] != width:
        x = x.reshape(-1, width)
    return x if x.dtype == dtype else x.to(dtype)


class _Torch:
    @staticmethod
    def remainder(t, period: float, dtype):  # noqa: ARG004 - a Python float keeps t's dtype
        return torch.remainder(t, period)

    @staticmethod
    def cast(x, dtype):
        return x.to(dtype)

    @staticmethod
    def column(x, dtype):
        return x.reshape(-1, 1).to(dtype)

    @staticmethod
    def concat(pieces, dtype):  # noqa: ARG004
        return torch.cat(pieces, dim=-1) if len(pieces) > 1 else pieces[0]


class _Numpy:
    @staticmethod
    def remainder(t, period: float, dtype):
        return np.remainder(t, dtype.type(period))  # a numpy scalar of t's dtype: no float64 upcast

    @staticmethod
    def cast(x, dtype):
        return x.astype(dtype)

    @staticmethod
    def column(x, dtype):
        return np.asarray(x, dtype=dtype).reshape(-1, 1)

    @staticmethod
    def concat(pieces, dtype):
        return np.concatenate(pieces, axis=1, dtype=dtype)


_TORCH, _NUMPY = _Torch(), _Numpy()
