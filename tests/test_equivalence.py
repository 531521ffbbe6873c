"""The compiled swimmer reproduces the seed's SwimmerModule: outputs and gradients, every ablation."""

import itertools

import pytest
import torch

from conftest import SWIMMER
from ncap_graph import compile_circuit, load_circuit, set_weights
from reference_swimmer import ReferenceActor, ReferenceSwimmer, our_name

CIRCUIT = load_circuit(SWIMMER)
ABLATIONS = list(itertools.product((True, False), repeat=3))  # sharing, sign constraints, constant init
MODULES = list(itertools.product((False, True), repeat=2))  # speed, turn


def _pair(n, sharing, constraints, constant, speed, turn, turn_joints=1, dtype=torch.float32):
    modules = [m for m, on in (("speed_control", speed), ("turn_control", turn)) if on]
    compiled = compile_circuit(
        CIRCUIT,
        joints=n,
        turn_joints=turn_joints,
        modules=modules,
        weight_sharing=sharing,
        sign_constraints=constraints,
        init="constant" if constant else "uniform",
        seed=n,
    )
    ours = compiled.module.to(dtype)
    ref = ReferenceSwimmer(n, turn_joints, sharing=sharing, constraints=constraints, speed=speed, turn=turn).to(dtype)
    return ours, ref


def _randomise(ours, ref, generator):
    """Random parameter values (about half of them of the wrong sign), copied into both by name."""
    values = {name: torch.randn(1, generator=generator, dtype=torch.float64) for name in ref.params}
    with torch.no_grad():
        for name, value in values.items():
            ref.params[name].copy_(value)
    set_weights(ours, {our_name(name): value for name, value in values.items()})


def _inputs(batch, n, speed, turn, generator, dtype):
    def uniform(low, high, *shape):
        return (low + (high - low) * torch.rand(*shape, generator=generator, dtype=torch.float64)).to(dtype)

    kwargs = {"timesteps": torch.randint(0, 1000, (batch, 1), generator=generator).to(dtype)}
    if speed:
        kwargs["speed_control"] = uniform(-0.2, 1.2, batch, 1)
    if turn:
        kwargs["right_control"] = uniform(-0.2, 1.2, batch, 1)
        kwargs["left_control"] = uniform(-0.2, 1.2, batch, 1)
    return uniform(-1, 1, batch, n), kwargs


def _grads(ours, ref):
    g_ours = dict(zip(ours.parameter_names, ours.theta.grad, strict=True))
    return {name: (0.0 if p.grad is None else p.grad.item(), g_ours[our_name(name)].item()) for name, p in ref.params.items()}


@pytest.mark.parametrize(("speed", "turn"), MODULES, ids=lambda v: "on" if v else "off")
@pytest.mark.parametrize(("sharing", "constraints", "constant"), ABLATIONS, ids=str)
def test_outputs_and_gradients_match_the_seed(sharing, constraints, constant, speed, turn):
    generator = torch.Generator().manual_seed(1234)
    for n in range(1, 13):
        ours, ref = _pair(n, sharing, constraints, constant, speed, turn)
        assert sorted(ours.parameter_names) == sorted(our_name(p) for p in ref.params)
        _randomise(ours, ref, generator)
        joint_pos, kwargs = _inputs(32, n, speed, turn, generator, torch.float32)
        out_ours, out_ref = ours(joint_pos, **kwargs), ref(joint_pos, **kwargs)
        assert out_ours.shape == out_ref.shape == (32, n)
        torch.testing.assert_close(out_ours, out_ref, rtol=0, atol=1e-6)
        out_ours.square().sum().backward()
        out_ref.square().sum().backward()
        for name, (g_ref, g_ours) in _grads(ours, ref).items():
            assert g_ours == pytest.approx(g_ref, rel=1e-5, abs=1e-5), (n, name)


@pytest.mark.parametrize("n", [1, 4, 11])
def test_float64_agrees_to_rounding_and_turn_joints_follow_the_option(n):
    generator = torch.Generator().manual_seed(n)
    ours, ref = _pair(n, False, True, True, True, True, turn_joints=3, dtype=torch.float64)
    _randomise(ours, ref, generator)
    joint_pos, kwargs = _inputs(64, n, True, True, generator, torch.float64)
    out_ours, out_ref = ours(joint_pos, **kwargs), ref(joint_pos, **kwargs)
    torch.testing.assert_close(out_ours, out_ref, rtol=0, atol=1e-12)
    out_ours.sum().backward()
    out_ref.sum().backward()
    for name, (g_ref, g_ours) in _grads(ours, ref).items():
        assert g_ours == pytest.approx(g_ref, abs=1e-10), name


def test_internal_timestep_counter_matches_the_seed_when_no_timesteps_are_given():
    ours, ref = _pair(5, True, True, True, False, False)
    joint_pos = torch.zeros(1, 5)
    for _ in range(130):  # more than two oscillator periods
        torch.testing.assert_close(ours(joint_pos), ref(joint_pos), rtol=0, atol=0)
    ours.reset()
    assert ours.timestep == 0


def test_seed_actor_runs_the_compiled_module_unchanged():
    ours, ref = _pair(5, True, True, True, False, False)
    generator = torch.Generator().manual_seed(0)
    observations = torch.rand(7, 3, 5 + 18 + 1, generator=generator) * 2 - 1  # joints, velocities, time
    actions_ours = ReferenceActor(ours, action_size=5)(observations)
    actions_ref = ReferenceActor(ref, action_size=5)(observations)
    assert actions_ours.shape == (7, 3, 5)
    torch.testing.assert_close(actions_ours, actions_ref, rtol=0, atol=1e-6)
