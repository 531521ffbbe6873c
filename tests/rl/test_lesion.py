"""ncap-lesion: each parameter set to zero in turn, or each neuron silenced, scored on the same episodes; an MLP run
is refused."""

import copy
import csv

import numpy as np
import pytest
import yaml

from conftest import ROOT, SWIMMER
from ncap_graph import compile_circuit, compile_with_options, load_circuit_data, set_weights
from ncap_graph.compiler.lesions import lesion_targets, silencing
from ncap_graph.plumbing import run_cli
from rl.algos.base import deterministic_actions
from rl.checkpoints import load_policy
from rl.episodes import evaluate
from rl.lesion import lesion_main, lesion_rows
from rl.neuron_lesions import neuron_rows
from rl.policies import CircuitActor
from rl.trainer import RunConfig, train

TINY = {"links": 4, "time_limit": 1.5}


@pytest.fixture(scope="module")
def circuit_run(tmp_path_factory):
    config = RunConfig(algo="cmaes", circuit=str(SWIMMER), env=TINY, steps=50, epoch_steps=50, test_episodes=1,
                       algo_config={"population": 4, "episodes": 1, "workers": 0})
    return train(config, tmp_path_factory.mktemp("runs") / "circuit", progress=False).path


def test_each_parameter_is_lesioned_alone_and_the_intact_score_is_restored(circuit_run):
    rows = lesion_rows(circuit_run, episodes=1)
    names = [r["parameter"] for r in rows]
    assert names[0] == "(intact)" and names[1:] == ["bneuron_prop", "bneuron_osc", "muscle_ipsi", "muscle_contra"]
    by_name = {r["parameter"]: r for r in rows}
    # without the oscillator the body never starts: the whole score is lost; the parameters come back after each
    assert by_name["bneuron_osc"]["score"] < 0.1 * rows[0]["score"] and by_name["bneuron_osc"]["drop"] > 10
    assert all(r["drop"] == pytest.approx(rows[0]["score"] - r["score"]) for r in rows)
    assert lesion_rows(circuit_run, episodes=1)[0]["score"] == rows[0]["score"]


def test_the_cli_writes_the_table_and_figure(circuit_run, tmp_path, capsys):
    assert run_cli(lesion_main, [str(circuit_run), "--episodes", "1", "--out", str(tmp_path)]) == 0
    assert capsys.readouterr().out.startswith("intact ")
    with (tmp_path / "lesions.csv").open() as f:
        assert len(list(csv.DictReader(f))) == 5
    assert (tmp_path / "lesions.png").read_bytes()[:4] == b"\x89PNG"


def test_bad_input_exits_2(tmp_path, capsys):
    assert run_cli(lesion_main, [str(tmp_path), "--out", str(tmp_path)]) == 2
    assert "not a run directory" in capsys.readouterr().err


# ---- --neurons: each neuron silenced in turn, all lesions one batched population

MOTOR = ROOT / "connectomes" / "celegans_motor.yaml"


@pytest.fixture(scope="module")
def motor_run(tmp_path_factory):
    config = RunConfig(algo="cmaes", circuit=str(MOTOR), env=TINY, steps=50, epoch_steps=50, test_episodes=1,
                       algo_config={"population": 4, "episodes": 1, "workers": 0})
    return train(config, tmp_path_factory.mktemp("runs") / "motor", progress=False).path


def _without_cell(data: dict, cell: str) -> dict:
    """The circuit's YAML data with every contact of `cell` taken out (a synapse left with none, dropped)."""
    data = copy.deepcopy(data)
    kept = []
    for synapse in data["synapses"]:
        contacts = synapse.get("map", {}).get("contacts") if isinstance(synapse.get("map"), dict) else None
        if contacts is not None:
            synapse["map"]["contacts"] = [c for c in contacts if cell not in c[:2]]
            if not synapse["map"]["contacts"]:
                continue
        kept.append(synapse)
    data["synapses"] = kept
    return data


def _sequential_score(policy, data: dict, episodes: int, seed: int) -> float:
    """The run's trained weights on the circuit recompiled from `data`, scored by `evaluate` (torch, one weight set)."""
    compiled = compile_with_options(load_circuit_data(data, str(MOTOR)), policy.module.compiled.options)
    actor = CircuitActor(compiled, policy.spec)
    circuit = policy.module.circuit
    trained = dict(zip(circuit.parameter_names, circuit.theta.detach().tolist(), strict=True))
    set_weights(actor.circuit, {k: v for k, v in trained.items() if k in actor.circuit.parameter_names})
    return float(np.mean(evaluate(lambda obs: deterministic_actions(actor, obs, "cpu"), policy.spec, episodes, seed)))


def test_batched_neuron_lesions_score_as_the_circuit_recompiled_without_the_cell(motor_run):
    rows = neuron_rows(motor_run, episodes=2)
    by_name = {r["neuron"]: r for r in rows}
    policy = load_policy(motor_run)
    assert rows[0]["score"] == pytest.approx(float(np.mean(evaluate(policy.act, policy.spec, 2, 12345))), rel=1e-5)
    assert [r["neuron"] for r in rows[1:4]] == ["q_d[0]", "q_d[1]", "q_d[2]"]  # units without cells, then every cell
    assert len(rows) == 1 + 3 * 2 + 73 and by_name["AVBL"]["class"] == "AVB"
    data = yaml.safe_load(MOTOR.read_text())
    # AVBL: a unit of its own (cut whole: its tonic drive reaches no one); DD2, VB3, AS5: sharing a joint's unit (3 joints)
    for cell in ("AVBL", "DD2", "VB3", "AS5"):
        assert by_name[cell]["score"] == pytest.approx(_sequential_score(policy, _without_cell(data, cell), 2, 12345),
                                                       rel=1e-4, abs=1e-3), cell
    assert any(abs(r["drop"]) > 0.01 for r in rows[1:])


def test_a_neuron_without_cells_is_cut_whole_and_muscles_are_not_targets():
    compiled = compile_circuit(SWIMMER, joints=3, execution="dense")
    targets = lesion_targets(compiled.circuit, compiled.instance)
    assert [t.name for t in targets] == [f"{c}[{j}]" for c in ("q_d", "q_v", "b_d", "b_v") for j in range(3)]
    factors = silencing(compiled.circuit, compiled.instance, targets)
    neurons = compiled.instance.neurons
    cuts = []
    for row, target in zip(factors.synapses, targets, strict=True):  # every synapse out of it, and only those
        cuts.append({k for k, s in enumerate(compiled.instance.synapses) if neurons[s.pre].id == target.name})
        assert set(np.flatnonzero(row == 0)) == cuts[-1] and (row[list(set(range(len(row))) - cuts[-1])] == 1).all()
    assert sum(map(bool, cuts)) == 10  # the last joint's stretch reaches no B-neuron (map: previous)


def test_the_cli_writes_the_neuron_table_and_figure(motor_run, tmp_path, capsys):
    assert run_cli(lesion_main, [str(motor_run), "--neurons", "--episodes", "1", "--out", str(tmp_path)]) == 0
    assert capsys.readouterr().out.startswith("intact ")
    with (tmp_path / "neurons.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["neuron", "class", "score", "drop"] and rows[0]["neuron"] == "(intact)" and len(rows) == 80
    assert (tmp_path / "neurons.png").read_bytes()[:4] == b"\x89PNG" and not list(tmp_path.glob("lesions.*"))


MUSCLES_ONLY = """\
name: muscles_only
neurons:
  q: {role: input, per: joint, source: joint_angle}
  m: {role: hidden, per: joint, activation: graded}
  torque: {role: output, per: joint, activation: identity}
groups:
  gain: {sign: excitatory}
synapses:
  - {from: q, to: m, map: same, group: gain}
  - {from: m, to: torque, weight: 1}
"""


def test_neurons_of_an_mlp_a_circuit_without_neurons_or_a_bad_checkpoint_exit_2_writing_nothing(circuit_run, tmp_path,
                                                                                               capsys):
    ppo = {"segment": 20, "n_envs": 2, "workers": 0, "actor_epochs": 1, "critic_epochs": 1}
    mlp = train(RunConfig(algo="ppo", model="mlp", env={"links": 4, "time_limit": 0.3}, steps=20, epoch_steps=20,
                          test_episodes=1, algo_config=ppo), tmp_path / "mlp", progress=False).path
    (tmp_path / "muscles.yaml").write_text(MUSCLES_ONLY)
    muscles = train(RunConfig(algo="cmaes", circuit=str(tmp_path / "muscles.yaml"), env=TINY, steps=50, epoch_steps=50,
                              test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0}),
                    tmp_path / "muscles", progress=False).path
    out = tmp_path / "out"
    out.mkdir()
    for argv, message in (([str(mlp)], "an MLP has no neurons to lesion"),
                          ([str(muscles)], "muscles.yaml: neurons: the circuit has no neuron to silence"),
                          ([str(circuit_run), "--checkpoint", "7"], "checkpoint")):
        assert run_cli(lesion_main, [*argv, "--neurons", "--episodes", "1", "--out", str(out)]) == 2
        assert message in capsys.readouterr().err
    assert not list(out.iterdir())


@pytest.mark.slow
def test_every_neuron_of_the_whole_connectome_is_silenced_in_one_batched_rollout(tmp_path):
    config = RunConfig(algo="es", circuit=str(ROOT / "connectomes" / "celegans_cook2019.yaml"),
                       env={"links": 4, "time_limit": 0.6}, steps=1, epoch_steps=1, test_episodes=1,
                       algo_config={"population": 2, "episodes": 1, "workers": 0})
    run = train(config, tmp_path / "cook", progress=False).path
    rows = neuron_rows(run, episodes=1)
    assert len(rows) == 1 + 302 + 2 * 3 and len({r["neuron"] for r in rows}) == len(rows)  # every cell, and q_d, q_v
    policy = load_policy(run)
    assert rows[0]["score"] == pytest.approx(float(np.mean(evaluate(policy.act, policy.spec, 1, 12345))), rel=1e-4)
