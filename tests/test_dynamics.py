"""Circuits with time: random valid circuits (leaky neurons, recurrence, delays, gap junctions) compile to modules that
agree with the per-neuron interpreter over 50 control steps; random invalid ones get located errors."""

from __future__ import annotations

import copy
import dataclasses
import warnings

import numpy as np
import pytest
import torch
import yaml
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from ncap_graph import CircuitError, CircuitWarning, compile_circuit, embed_mlp, load_circuit, load_circuit_text
from ncap_graph.compiler.population import NumpyPopulation
from ncap_graph.compiler.sparse import use_sparse
from reference_interpreter import interpret

ACTIVATIONS = ["identity", "relu", "graded", "tanh", "sigmoid"]
# Constants exact in float32, so the float64 module and interpreter see the same values even where a fast
# explicit Euler step makes the circuit diverge.
GROUPS = {"exc": {"sign": "excitatory", "init": 0.75}, "inh": {"sign": "inhibitory", "init": -0.625},
          "free": {"sign": "unsigned", "init": 0.375}, "tau_g": {"sign": "positive", "init": 0.0625},
          "gap_g": {"sign": "positive", "init": 0.25}}


def _maps(pre_per: bool, post_per: bool, same_class: bool) -> list:
    if pre_per and post_per:
        return ["previous", "next"] + ([] if same_class else ["same", "all", {"pairs": [[0, -1]]}])
    if post_per:
        return ["all", "head", {"first": 2}]
    if pre_per:
        return ["all", {"first": 2}]
    return ["all"]


@st.composite
def circuits(draw) -> dict:
    """A valid circuit as YAML data: an input class, hidden classes, an output class; forward synapses from every
    class's predecessor, extra synapses anywhere that a stateful pre neuron or a delay makes legal, gap junctions."""
    n_hidden = draw(st.integers(1, 4))
    names = ["q", *(f"h{k}" for k in range(n_hidden)), "out"]
    neurons: dict = {"q": {"role": "input", "per": "joint", "source": "joint_angle"}}
    if draw(st.booleans()):
        neurons["c"] = {"role": "input", "source": "control", "signal": "c"}
    stateful = {}
    for name in names[1:]:
        body: dict = {"role": "output" if name == "out" else "hidden", "activation": draw(st.sampled_from(ACTIVATIONS))}
        if draw(st.booleans()):
            body["per"] = "joint"
        stateful[name] = draw(st.booleans())
        if stateful[name]:
            body["tau"] = draw(st.sampled_from([0.015625, 0.0625, 0.25, "tau_g"]))
            body["rest"] = draw(st.sampled_from([0.0, 0.25, -0.375]))
        elif draw(st.booleans()):
            body["bias"] = draw(st.sampled_from([0.25, -0.5]))
        if name != "out" and draw(st.booleans()):  # cells from data: binned to joints, or one unit each
            cells = [f"{name}c{k}" for k in range(draw(st.integers(1, 3)))]
            positions = st.sampled_from([0.0, 0.2, 0.5, 0.75, 1.0])
            body["cells"] = {c: draw(positions) for c in cells} if body.get("per") else cells
        neurons[name] = body
    per = {n: neurons[n].get("per") == "joint" for n in neurons}
    cells = {n: list(neurons[n].get("cells", ())) for n in neurons}

    def contacts(pre: str, post: str, electrical: bool = False) -> list:
        """Some of the cell pairs, each with a synapse count; a gap junction's once and between two cells."""
        pairs = [(a, b) for a in cells[pre] for b in cells[post] if not electrical or a < b]
        chosen = draw(st.lists(st.sampled_from(pairs), min_size=1, max_size=4, unique=True)) if pairs else []
        return [[a, b, draw(st.sampled_from([1, 2, 5]))] for a, b in chosen]

    def weight() -> dict:
        if draw(st.booleans()):
            return {"weight": draw(st.sampled_from([0.75, -0.5, 1.25, -1.125]))}
        return {"group": draw(st.sampled_from(["exc", "inh", "free"]))}

    synapses, seen = [], set()

    def add(pre: str, post: str, covering: bool = False, **extra) -> None:
        """A synapse; a `covering` one reaches every instance of `post`."""
        if (pre, post) in seen:
            return
        seen.add((pre, post))
        maps = ["same" if per[pre] and per[post] else "all"] if covering else _maps(per[pre], per[post], pre == post)
        found = contacts(pre, post) if not covering and cells[pre] and cells[post] else []
        index_map = draw(st.sampled_from(maps + ([{"contacts": found}] if found else [])))
        synapses.append({"from": pre, "to": post, "map": index_map, **weight(), **extra})

    for k in range(1, len(names)):  # a chain from the input: every class is reached
        add(names[draw(st.integers(0, k - 1))], names[k], True, **({"delay": 1} if draw(st.integers(0, 4)) == 0 else {}))
    if "c" in neurons:
        add("c", names[draw(st.integers(1, len(names) - 1))])
    for _ in range(draw(st.integers(0, 4))):  # recurrence: backwards or onto itself, through a state or a delay
        pre, post = draw(st.sampled_from(names[1:])), draw(st.sampled_from(names[1:]))
        if names.index(pre) < names.index(post):
            add(pre, post)
        elif stateful[pre]:
            add(pre, post, **({"delay": 2} if draw(st.booleans()) else {}))
        else:
            add(pre, post, delay=draw(st.integers(1, 2)))
    with_cells = [n for n in names[1:] if cells[n]]
    for _ in range(draw(st.integers(0, 3)) if with_cells else 0):  # synapse counts from data
        pre, post = draw(st.sampled_from(with_cells)), draw(st.sampled_from(with_cells))
        if (pre, post) not in seen and (names.index(pre) < names.index(post) or stateful[pre]):
            seen.add((pre, post))
            synapses.append({"from": pre, "to": post, "map": {"contacts": contacts(pre, post)}, **weight()})
    coupled = [n for n in names[1:] if stateful[n]]
    for _ in range(draw(st.integers(0, 3)) if coupled else 0):
        a, b = sorted((draw(st.sampled_from(coupled)), draw(st.sampled_from(coupled))))
        if ("gap", a, b) in seen or (a == b and not per[a]):
            continue
        seen.add(("gap", a, b))
        found = contacts(a, b, electrical=True) if cells[a] and cells[b] else []
        index_map = draw(st.sampled_from(_maps(per[a], per[b], a == b) + ([{"contacts": found}] if found else [])))
        conductance = {"group": "gap_g"} if draw(st.booleans()) else {"weight": draw(st.sampled_from([0.0, 0.25, 0.875]))}
        synapses.append({"from": a, "to": b, "kind": "electrical", "map": index_map, **conductance})
    integration = {"substeps": draw(st.integers(1, 3)), "method": draw(st.sampled_from(["exponential", "euler"]))}
    return {"name": "random", "integration": integration, "neurons": neurons, "groups": GROUPS, "synapses": synapses}


def _load(data: dict):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)  # unused groups and inputs are fine here
        return load_circuit_text(yaml.safe_dump(data, sort_keys=False), "random.yaml")


def _compile(circuit, joints: int, **options):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CircuitWarning)  # a fast euler step may be flagged unstable
        return compile_circuit(circuit, joints=joints, **options)


@settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(data=circuits(), joints=st.integers(1, 4), sharing=st.booleans(), seed=st.integers(0, 2**16),
       execution=st.sampled_from(["dense", "sparse"]), grad=st.booleans())
def test_random_circuits_match_the_interpreter_over_50_steps(data, joints, sharing, seed, execution, grad):
    """Dense (masked) and CSR execution alike, with autograd (layer 0 in pieces) and without (layer 0 in one buffer
    for CSR, the substeps but the last in kept buffers); a population of parameter vectors (dense only) too, in
    torch and in numpy."""
    compiled = _compile(_load(data), joints, weight_sharing=sharing, init="uniform", seed=seed, execution=execution)
    # an unstable step amplifies the last bit of every sum: the two orders of summation then part exponentially
    assume(not any("may be unstable" in w for w in compiled.warnings))
    module = compiled.module.double()
    rng = np.random.default_rng(seed)
    x0 = rng.uniform(-1, 1, (50, 3, len(module.input_names)))
    state = module.initial_state(3)
    outputs = []
    with torch.set_grad_enabled(grad):
        for x in torch.from_numpy(x0):
            y, state = module.step(x, state)
            outputs.append(y.detach().numpy())
    expected = interpret(compiled, x0)
    np.testing.assert_allclose(np.array(outputs), expected, rtol=1e-9, atol=1e-12)
    if execution == "sparse":
        return
    # a population: every sample its own parameters, in one batch
    theta = rng.uniform(-1, 1, (3, len(module.parameter_names)))
    state = module.initial_state(3)
    population = []
    with torch.no_grad():
        for x in torch.from_numpy(x0[:10]):
            y, state = module.step(x, state, theta=torch.from_numpy(theta))
            population.append(y.numpy())
    expected = interpret(compiled, x0[:10], theta)
    np.testing.assert_allclose(np.array(population), expected, rtol=1e-9, atol=1e-12)
    in_numpy = NumpyPopulation(module, torch.from_numpy(theta))  # the same population, stepped in numpy
    np.testing.assert_allclose(np.array([in_numpy.step(x) for x in x0[:10]]), expected, rtol=1e-9, atol=1e-12)


# Corruptions of a valid circuit, each with the error it must raise.
def _memoryless_cycle(data: dict) -> dict:
    memoryless = [n for n, b in data["neurons"].items() if b["role"] != "input" and "tau" not in b]
    if not memoryless:
        data["neurons"]["out"].pop("tau"), data["neurons"]["out"].pop("rest")
        memoryless = ["out"]
        data["synapses"] = [s for s in data["synapses"] if s.get("kind") != "electrical" or "out" not in (s["from"], s["to"])]
    name = memoryless[0]
    data["synapses"] = [s for s in data["synapses"] if s["from"] != name or s["to"] != name]
    data["synapses"].append({"from": name, "to": name, "map": "same" if data["neurons"][name].get("per") else "all",
                             "weight": 0.5})
    return data


def _gap_onto_memoryless(data: dict) -> dict:
    data["neurons"]["zz"] = {"role": "hidden", "activation": "relu"}
    data["synapses"] += [{"from": "q", "to": "zz", "map": "all", "weight": 1.0},
                         {"from": "zz", "to": "out", "map": "all", "weight": 1.0},
                         {"from": "zz", "to": "zz", "kind": "electrical", "map": "all", "weight": 0.1}]
    return data


def _set_tau(value):
    def corrupt(data: dict) -> dict:
        data["neurons"]["out"]["tau"] = value
        data["neurons"]["out"].pop("bias", None)
        return data
    return corrupt


def _electrical(**extra):
    def corrupt(data: dict) -> dict:
        data["neurons"]["out"].update(tau=0.1, per="joint")
        data["neurons"]["out"].pop("bias", None)
        data["synapses"] = [s for s in data["synapses"] if "out" not in (s["from"], s["to"])] + [
            {"from": "q", "to": "out", "weight": 1.0},
            {"from": "out", "to": "out", "kind": "electrical", "map": "next", "weight": 0.1, **extra}]
        return data
    return corrupt


CORRUPTIONS = {
    "memoryless cycle": (_memoryless_cycle, "cycle of memoryless neurons"),
    "gap junction onto a memoryless neuron": (_gap_onto_memoryless, "memoryless"),
    "negative tau": (_set_tau(-0.1), "positive time constant"),
    "zero tau": (_set_tau(0), "positive time constant"),
    "tau from a signed group": (_set_tau("exc"), "must be positive"),
    "negative conductance": (_electrical(weight=-0.2), "conductance must be >= 0"),
    "delayed gap junction": (_electrical(delay=1), "takes no 'delay'"),
    "signed gap junction": (_electrical(sign="excitatory"), "takes no 'sign'"),
}


@settings(max_examples=40, deadline=None, derandomize=True)
@given(data=circuits(), corruption=st.sampled_from(sorted(CORRUPTIONS)))
def test_random_invalid_circuits_get_located_errors(data, corruption):
    corrupt, message = CORRUPTIONS[corruption]
    with pytest.raises(CircuitError, match=message) as error:
        _load(corrupt(data))
    assert error.value.location.file == "random.yaml" and error.value.location.line is not None


LEAKY = """
name: leaky
integration: {timestep: 0.1, substeps: SUBSTEPS, method: METHOD}
neurons:
  x: {role: input, source: control, signal: x}
  v: {role: output, activation: identity, tau: 0.5, rest: 0.25}
synapses:
  - {from: x, to: v, weight: 1}
"""


def test_the_whole_connectome_population_in_numpy_steps_as_the_module_does():
    """Its layers and gap junctions are large and sparse: the numpy population keeps them as entries (one shared
    pattern, each member's values; the gap junctions inside the last layer's product), and steps every member, two
    episodes each, as the module's per-sample path does."""
    compiled = compile_circuit("celegans_cook2019", joints=5, execution="dense")
    module = compiled.module.double()
    assert all(use_sparse("auto", *layer.shape, layer.density) for layer in compiled.plan.layers)  # the entries' path
    rng = np.random.default_rng(0)
    theta = torch.from_numpy(module.theta.detach().numpy() * rng.uniform(0.5, 1.5, (3, module.theta.numel())))
    x0 = rng.uniform(-1, 1, (20, 6, len(module.input_names)))
    state, expected = module.initial_state(6), []
    with torch.no_grad():
        for x in torch.from_numpy(x0):
            y, state = module.step(x, state, theta=theta.repeat_interleave(2, 0))
            expected.append(y.numpy())
    in_numpy = NumpyPopulation(module, theta, repeats=2)
    assert in_numpy._merged  # the gap junctions' product joins the last layer's: drive + update @ v in one
    np.testing.assert_allclose(np.array([in_numpy.step(x) for x in x0]), np.array(expected), rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("method", ["exponential", "euler"])
def test_a_leaky_neuron_relaxes_to_rest_plus_input_as_its_method_says(method):
    """v(t) for a constant input: exactly rest + x + (v0 - rest - x) e^(-t/tau) (exponential Euler), or (1 - dt/tau)^n."""
    module = compile_circuit(load_circuit_text(LEAKY.replace("SUBSTEPS", "4").replace("METHOD", method)), joints=1).module
    state = module.initial_state(1).double()
    module = module.double()
    outputs = []
    for _ in range(10):
        y, state = module.step(torch.ones(1, 1, dtype=torch.float64), state)
        outputs.append(float(y.detach()))
    decay = np.exp(-0.025 / 0.5) if method == "exponential" else 1 - 0.025 / 0.5
    # the output is f(v) at the start of the last substep: after 4 k - 1 substeps
    expected = [1.25 - decay ** (4 * k - 1) for k in range(1, 11)]
    np.testing.assert_allclose(outputs, expected, rtol=1e-12)
    assert float(state[0, 0].detach()) == pytest.approx(1.25 - decay**40, rel=1e-12)


def test_gap_junctions_pull_states_together_symmetrically():
    text = """
name: pair
neurons:
  x: {role: input, source: control, signal: x}
  a: {role: hidden, tau: 0.1}
  b: {role: output, tau: 0.1}
synapses:
  - {from: x, to: a, weight: 1}
  - {from: a, to: b, kind: electrical, weight: 0.5}
"""
    module = compile_circuit(load_circuit_text(text), joints=1).module.double()
    state = module.initial_state(1)
    for _ in range(200):
        _, state = module.step(torch.ones(1, 1, dtype=torch.float64), state)
    a, b = state[0].tolist()
    # steady state: a = 1 + 0.5 (b - a), b = 0.5 (a - b): a = 0.75, b = 0.25
    assert a == pytest.approx(0.75, abs=1e-9) and b == pytest.approx(0.25, abs=1e-9)


def test_forward_keeps_its_state_like_the_seed_and_reset_clears_it():
    module = compile_circuit(load_circuit_text(LEAKY.replace("SUBSTEPS", "1").replace("METHOD", "exponential")),
                             joints=1).module
    x = torch.ones(2, 1)
    first = [module.run(x).clone() for _ in range(3)]
    assert not torch.equal(first[0], first[2])  # it integrates
    with pytest.raises(ValueError, match="call reset"):
        module.run(torch.ones(3, 1))
    module.reset()
    assert torch.equal(module.run(x), first[0])
    state = module.initial_state(2)
    for expected in first:
        y, state = module.step(x, state)
        assert torch.equal(y, expected)


def test_drives_held_over_a_control_step_run_the_layers_on_its_first_and_last_substep_only():
    """swimmer_fast's B-neurons read only stretch and the oscillator, so their drives are the same on every substep: its
    10 substeps run the layers twice a control step, not 10 times, and give the same outputs and states bit for bit,
    with and without autograd and for a population, in torch and in numpy. The CPG swimmer's half-centres read each
    other: every substep."""
    module = compile_circuit(load_circuit("swimmer_fast"), joints=5).module
    assert module.step_layout.held_drive and module.step_layout.substeps == 10
    assert not compile_circuit(load_circuit("swimmer_cpg"), joints=5).module.step_layout.held_drive
    every = copy.deepcopy(module)
    every.step_layout = dataclasses.replace(every.step_layout, held_drive=False)
    feeds = {id(module): 0, id(every): 0}
    for m in (module, every):
        def counted(*args, m=m, feed=m._feed, **kwargs):
            feeds[id(m)] += 1
            return feed(*args, **kwargs)
        m._feed = counted
    generator = torch.Generator().manual_seed(0)
    x = torch.rand(30, 4, len(module.input_names), generator=generator) * 2 - 1
    theta = torch.rand(4, len(module.parameter_names), generator=generator)
    for grad, population in ((False, False), (True, False), (False, True)):
        results = []
        for m in (module, every):
            feeds[id(m)] = 0
            state, outputs = m.initial_state(4), []
            with torch.set_grad_enabled(grad):
                for step in x:
                    y, state = m.step(step, state, theta=theta if population else None)
                    outputs.append(y)
            results.append((torch.stack(outputs), state))
        assert (feeds[id(module)], feeds[id(every)]) == (2 * 30, 10 * 30)
        assert torch.equal(results[0][0], results[1][0]) and torch.equal(results[0][1], results[1][1])
        if grad:
            (held,) = torch.autograd.grad(results[0][0].square().sum(), module.theta)
            (each,) = torch.autograd.grad(results[1][0].square().sum(), every.theta)
            torch.testing.assert_close(held, each, rtol=1e-6, atol=0)
    in_numpy = [NumpyPopulation(m, theta) for m in (module, every)]  # what the search methods step
    for step in x.numpy():
        held, each = (p.step(step) for p in in_numpy)
        np.testing.assert_array_equal(held, each)


def test_a_stability_warning_names_the_neuron_class():
    text = LEAKY.replace("SUBSTEPS", "1").replace("METHOD", "euler").replace("tau: 0.5", "tau: 0.04")
    (message,) = compile_circuit(load_circuit_text(text, "leaky.yaml"), joints=1).warnings
    assert message.startswith("leaky.yaml:6: neurons.v: the integration step may be unstable")
    assert "dt / tau = 2.5" in message and "substeps" in message
    assert compile_circuit(load_circuit_text(text.replace("euler", "exponential"), "leaky.yaml"), joints=1).warnings == []
    # dt / tau = 0.06 is stable alone; a conductance of 20 makes the explicit step diverge, never the exponential one
    gap = LEAKY.replace("SUBSTEPS", "1").replace("tau: 0.5", "tau: 0.5}\n  w: {role: hidden, tau: 0.5").replace(
        "  - {from: x, to: v, weight: 1}", "  - {from: x, to: v, weight: 1}\n  - {from: v, to: w, kind: electrical, weight: 20}")
    coupled = compile_circuit(load_circuit_text(gap.replace("METHOD", "euler"), "leaky.yaml"), joints=1).warnings
    assert [m.split(": ")[1] for m in coupled] == ["neurons.v", "neurons.w"] and all("gap conductance 20" in m for m in coupled)
    exponential = compile_circuit(load_circuit_text(gap.replace("METHOD", "exponential"), "leaky.yaml"), joints=1)
    assert exponential.warnings == []
    state = exponential.module.initial_state(1)
    for _ in range(200):
        _, state = exponential.module.step(torch.ones(1, 1), state)
    assert state.abs().max() <= 1.25  # v and w settle between 0 and v's rest + input


def test_gradients_flow_through_time_into_tau_and_conductances():
    text = """
name: learn
integration: {substeps: 2}
neurons:
  x: {role: input, source: control, signal: x}
  a: {role: hidden, activation: tanh, tau: tau_a}
  b: {role: output, tau: 0.2}
groups:
  tau_a: {sign: positive, init: 0.1}
  g: {sign: positive, init: 0.2}
  w: {sign: excitatory}
synapses:
  - {from: x, to: a, group: w}
  - {from: a, to: b, kind: electrical, group: g}
  - {from: b, to: a, weight: -0.5}
"""
    module = compile_circuit(load_circuit_text(text), joints=1).module.double()
    state = module.initial_state(4)
    total = 0
    for t in range(20):
        y, state = module.step(torch.full((4, 1), float(t % 5) / 5, dtype=torch.float64), state)
        total = total + y.sum()
    (grad,) = torch.autograd.grad(total, module.theta)
    assert module.parameter_names == ["tau_a", "g", "w"] and torch.all(grad != 0)
    eps = 1e-6
    for k in range(3):  # against finite differences of the whole 20-step unroll
        def unrolled(delta: float, k: int = k) -> float:
            with torch.no_grad():
                theta = module.theta.detach().clone()
                theta[k] += delta
                s, out = module.initial_state(4), 0.0
                for t in range(20):
                    y, s = module.step(torch.full((4, 1), float(t % 5) / 5, dtype=torch.float64), s,
                                       theta=theta.expand(4, -1))
                    out += float(y.sum())
            return out
        assert float(grad[k]) == pytest.approx((unrolled(eps) - unrolled(-eps)) / (2 * eps), rel=1e-5)


def test_embed_mlp_refuses_a_stateful_circuit():
    compiled = compile_circuit(load_circuit_text(LEAKY.replace("SUBSTEPS", "1").replace("METHOD", "euler")), joints=1)
    with pytest.raises(ValueError, match="stateful"):
        embed_mlp(compiled)


def test_stateful_round_trip_through_yaml():
    circuit = load_circuit_text(yaml.safe_dump({
        "name": "rt", "integration": {"timestep": 0.02, "substeps": 3, "method": "euler"},
        "neurons": {"q": {"role": "input", "per": "joint", "source": "joint_angle"},
                    "a": {"role": "hidden", "per": "joint", "activation": "relu", "tau": "tau_g", "rest": 0.1},
                    "out": {"role": "output", "per": "joint", "tau": 0.2}},
        "groups": {name: GROUPS[name] for name in ("exc", "tau_g", "gap_g")},
        "synapses": [{"from": "q", "to": "a", "weight": 1.0}, {"from": "a", "to": "out", "group": "exc", "delay": 2},
                     {"from": "a", "to": "a", "kind": "electrical", "map": "next", "group": "gap_g"}]}))
    again = load_circuit_text(circuit.to_yaml())
    assert again == circuit and again.integration.substeps == 3 and again.synapses[1].delay == 2


def test_a_stateful_circuit_round_trips_through_an_artifact_and_the_summary_shows_its_state(tmp_path):
    from ncap_graph import load_artifact, save_artifact
    from ncap_graph.compiler.summary import summary

    compiled = _compile(load_circuit_text(LEAKY.replace("SUBSTEPS", "3").replace("METHOD", "euler")), 1)
    again = load_artifact(save_artifact(compiled, tmp_path / "leaky.ncap"))
    x = torch.rand(4, 1)
    state, state_again = compiled.module.initial_state(4), again.module.initial_state(4)
    for _ in range(5):
        (y, state), (y_again, state_again) = compiled.module.step(x, state), again.module.step(x, state_again)
        assert torch.equal(y, y_again) and torch.equal(state, state_again)
    text = summary(compiled)
    assert "state  1 leaky neurons + 0 x 0 delayed values = 1 per sample" in text
    assert "euler Euler, 3 substeps of 0.0333333 s per 0.1 s control step" in text and "MLP embedding  none" in text
