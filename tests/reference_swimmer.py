"""The seed notebook's SwimmerModule equations (section 3.1), written out plainly as the reference.

A loop over joints with one scalar parameter per name, exactly as the seed computes it; the
compiled circuit must agree with it. Parameter names follow the seed ('bneuron_prop' when shared,
'bneuron_d_prop_3' when not).
"""

from __future__ import annotations

import math

import torch
from torch import nn


def _excitatory(w):
    return w.clamp(min=0)


def _inhibitory(w):
    return w.clamp(max=0)


def _unsigned(w):
    return w


class ReferenceSwimmer(nn.Module):
    def __init__(self, n_joints, n_turn_joints=1, oscillator_period=60, sharing=True, constraints=True, speed=False, turn=False):
        super().__init__()
        self.n_joints, self.n_turn_joints, self.period = n_joints, n_turn_joints, oscillator_period
        self.sharing, self.speed, self.turn = sharing, speed, turn
        self.exc = _excitatory if constraints else _unsigned
        self.inh = _inhibitory if constraints else _unsigned
        self.timestep = 0
        names = []
        if sharing:
            names = ["bneuron_prop"] + ["bneuron_speed"] * speed + ["bneuron_turn"] * turn
            names += ["bneuron_osc", "muscle_ipsi", "muscle_contra"]
        else:
            for i in range(n_joints):
                if i > 0:
                    names += [f"bneuron_d_prop_{i}", f"bneuron_v_prop_{i}"]
                if speed:
                    names += [f"bneuron_d_speed_{i}", f"bneuron_v_speed_{i}"]
                if turn and i < n_turn_joints:
                    names += [f"bneuron_d_turn_{i}", f"bneuron_v_turn_{i}"]
                if i == 0:
                    names += [f"bneuron_d_osc_{i}", f"bneuron_v_osc_{i}"]
                names += [f"muscle_d_d_{i}", f"muscle_d_v_{i}", f"muscle_v_v_{i}", f"muscle_v_d_{i}"]
        self.params = nn.ParameterDict({n: nn.Parameter(torch.ones(1)) for n in names})

    def p(self, unshared, shared):
        return self.params[shared if self.sharing else unshared]

    def forward(self, joint_pos, right_control=None, left_control=None, speed_control=None, timesteps=None):
        exc, inh, p = self.exc, self.inh, self.p
        q_d = joint_pos.clamp(min=0, max=1)
        q_v = joint_pos.clamp(min=-1, max=0).neg()
        if self.speed:
            speed_control = 1 - speed_control.clamp(min=0, max=1)
        torques = []
        for i in range(self.n_joints):
            b_d = b_v = torch.zeros_like(joint_pos[..., 0, None])
            if i > 0:
                b_d = b_d + q_d[..., i - 1, None] * exc(p(f"bneuron_d_prop_{i}", "bneuron_prop"))
                b_v = b_v + q_v[..., i - 1, None] * exc(p(f"bneuron_v_prop_{i}", "bneuron_prop"))
            if self.speed:
                b_d = b_d + speed_control * inh(p(f"bneuron_d_speed_{i}", "bneuron_speed"))
                b_v = b_v + speed_control * inh(p(f"bneuron_v_speed_{i}", "bneuron_speed"))
            if self.turn and i < self.n_turn_joints:
                b_d = b_d + right_control.clamp(min=0, max=1) * exc(p(f"bneuron_d_turn_{i}", "bneuron_turn"))
                b_v = b_v + left_control.clamp(min=0, max=1) * exc(p(f"bneuron_v_turn_{i}", "bneuron_turn"))
            if i == 0:
                if timesteps is not None:
                    phase = timesteps.round().remainder(self.period)
                    mask = phase < self.period // 2
                    o_d = torch.zeros_like(timesteps)
                    o_v = torch.zeros_like(timesteps)
                    o_d[mask] = 1.0
                    o_v[~mask] = 1.0
                else:
                    first_half = self.timestep % self.period < self.period // 2
                    o_d, o_v = (1.0, 0.0) if first_half else (0.0, 1.0)
                b_d = b_d + o_d * exc(p(f"bneuron_d_osc_{i}", "bneuron_osc"))
                b_v = b_v + o_v * exc(p(f"bneuron_v_osc_{i}", "bneuron_osc"))
            b_d, b_v = b_d.clamp(0, 1), b_v.clamp(0, 1)
            m_d = (b_d * exc(p(f"muscle_d_d_{i}", "muscle_ipsi")) + b_v * inh(p(f"muscle_d_v_{i}", "muscle_contra"))).clamp(0, 1)
            m_v = (b_v * exc(p(f"muscle_v_v_{i}", "muscle_ipsi")) + b_d * inh(p(f"muscle_v_d_{i}", "muscle_contra"))).clamp(0, 1)
            torques.append(m_d - m_v)
        self.timestep += 1
        return torch.cat(torques, -1)


class ReferenceActor(nn.Module):
    """The seed's SwimmerActor forward: observations -> normalised joints and timestep -> swimmer."""

    def __init__(self, swimmer, action_size, timestep_transform=(-1, 1, 0, 1000)):
        super().__init__()
        self.swimmer, self.action_size, self.timestep_transform = swimmer, action_size, timestep_transform

    def forward(self, observations):
        joint_pos = observations[..., : self.action_size]
        timesteps = observations[..., -1, None]
        joint_limit = 2 * math.pi / (self.action_size + 1)
        joint_pos = torch.clamp(joint_pos / joint_limit, min=-1, max=1)
        low_in, high_in, low_out, high_out = self.timestep_transform
        timesteps = (timesteps - low_in) / (high_in - low_in) * (high_out - low_out) + low_out
        return self.swimmer(joint_pos, timesteps=timesteps, right_control=None, left_control=None, speed_control=None)


def our_name(seed_name: str) -> str:
    """The compiled circuit's name for a seed parameter name ('muscle_d_v_3' -> 'muscle_contra/b_v[3]->m_d[3]')."""
    if not seed_name[-1].isdigit():
        return seed_name
    stem, joint = seed_name.rsplit("_", 1)
    i = int(joint)
    if stem.startswith("bneuron"):
        _, side, kind = stem.split("_")
        pre = {"prop": f"q_{side}[{i - 1}]", "speed": "brake", "turn": f"turn_{side}", "osc": f"osc_{side}"}[kind]
        return f"bneuron_{kind}/{pre}->b_{side}[{i}]"
    _, post, pre = stem.split("_")
    group = "muscle_ipsi" if post == pre else "muscle_contra"
    return f"{group}/b_{pre}[{i}]->m_{post}[{i}]"
