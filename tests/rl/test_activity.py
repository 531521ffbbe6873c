"""ncap-play --record saves every neuron instance's activation per step; ncap-plot-activity draws its kymograph."""

import numpy as np
import pytest
import torch
from PIL import Image
from test_play import train_tiny_run

from ncap_graph.plumbing import Location, run_cli
from rl.activity import ActivityRecorder, Recording, choose_panels, plot_activity_main
from rl.checkpoints import load_policy
from rl.play import play, play_main
from rl.trainer import RunConfig, train


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """A tiny circuit run and the npz of its first episode."""
    root = tmp_path_factory.mktemp("activity")
    run = train_tiny_run(root / "tiny")
    path = root / "activity.npz"
    assert run_cli(play_main, [str(run.path), "--record", str(path), "--episodes", "2"]) == 0
    return run, path


def test_the_recording_has_a_row_per_step_and_a_column_per_graph_instance(recorded):
    run, path = recorded
    graph = load_policy(run.path).module.compiled.graph
    data = np.load(path)
    assert list(data["names"]) == list(graph.nodes)  # relays (node@d) are not instances
    assert data["activity"].shape == (10, graph.number_of_nodes()) and data["activity"].dtype == np.float32
    assert data["actions"].shape == data["joint_angles"].shape == (10, 3) and data["rewards"].shape == (10,)
    for name, cls, joint, side in zip(data["names"], data["cls"], data["joint"], data["side"], strict=True):
        node = graph.nodes[name]
        assert (cls, joint, side) == (node["cls"], -1 if node["joint"] is None else node["joint"], node["side"] or "")
    assert int(data["links"]) == 4 and str(data["checkpoint"]) == "40"


def test_a_recorded_activation_is_the_compiled_module_run_on_the_recorded_observation(recorded):
    run, path = recorded
    recording = Recording.load(path)
    actor = load_policy(run.path).module
    step = 6
    with torch.no_grad():
        x0 = actor.encode(torch.as_tensor(recording.observations[step : step + 1]))
        layers = actor.circuit.run(x0, record=True)
    names = list(recording.names)
    layer = next(k for k, units in enumerate(actor.circuit.unit_names) if "b_v[1]" in units)
    expected = layers[layer][0, actor.circuit.unit_names[layer].index("b_v[1]")]
    assert recording.activity[step, names.index("b_v[1]")] == pytest.approx(float(expected), abs=1e-7)
    assert recording.activity[step, names.index("osc_d")] == float(x0[0, actor.circuit.input_names.index("osc_d")])
    torques = [names.index(f"torque[{j}]") for j in range(3)]
    np.testing.assert_array_equal(recording.activity[:, torques], recording.actions)
    np.testing.assert_array_equal(recording.joint_angles, recording.observations[:, :3])


def test_recording_does_not_change_the_episode(recorded):
    run, path = recorded
    policy = load_policy(run.path)
    recorder = ActivityRecorder(policy.module, policy.spec, Location(str(run.config_path)))
    seed = int(Recording.load(path).seed)
    assert play(policy.act, policy.spec, 2, seed, recorder=recorder) == play(policy.act, policy.spec, 2, seed)
    recording = recorder.recording(str(run.path), "40", seed)
    assert play(policy.act, policy.spec, 1, seed) == [pytest.approx(float(recording.rewards.sum()), abs=1e-5)]
    assert recording.steps == 10  # the first episode only
    np.testing.assert_array_equal(policy.act(recording.observations), recording.actions)


def test_recording_an_mlp_run_exits_2_and_writes_nothing(tmp_path, capsys):
    ppo = {"segment": 20, "n_envs": 2, "workers": 0, "actor_epochs": 1, "critic_epochs": 1}
    config = RunConfig(algo="ppo", model="mlp", env={"links": 4, "time_limit": 0.3}, steps=20, epoch_steps=20,
                       test_episodes=1, algo_config=ppo)
    run = train(config, tmp_path / "mlp", progress=False)
    assert run_cli(play_main, [str(run.path), "--record", str(tmp_path / "a.npz")]) == 2
    assert "--record needs a circuit policy" in capsys.readouterr().err
    assert not (tmp_path / "a.npz").exists()


def test_panels_come_from_the_recorded_classes_and_roles(recorded):
    panels = choose_panels(Recording.load(recorded[1]))
    assert [p.kind for p in panels] == ["lines", "traces"] + ["heatmap"] * 6
    assert [p.title.split(":")[0] for p in panels[2:]] == ["q_d", "q_v", "b_d", "b_v", "m_d", "m_v"]
    names = Recording.load(recorded[1]).names
    assert [names[k] for k in panels[0].columns] == ["osc_d", "osc_v"]
    assert [names[k] for k in panels[4].columns] == ["b_d[0]", "b_d[1]", "b_d[2]"]  # head first


def test_the_kymograph_is_a_png_of_the_expected_size(recorded, tmp_path):
    png = tmp_path / "wave.png"
    assert run_cli(plot_activity_main, [str(recorded[1]), "-o", str(png), "--steps", "2:9"]) == 0
    with Image.open(png) as image:
        assert image.format == "PNG" and image.size == (1000, 900)  # 10 in at 100 dpi; 2 line panels, 6 heatmaps
        assert np.asarray(image.convert("L")).std() > 10


def test_bad_input_exits_2_and_writes_nothing(recorded, tmp_path, capsys):
    png = tmp_path / "wave.png"
    text = tmp_path / "text.npz"
    text.write_text("not an npz")
    other = tmp_path / "other.npz"
    np.savez(other, activity=np.zeros((3, 2)))
    for source, message in ((tmp_path / "missing.npz", "no such file"), (text, "not an npz file"),
                            (other, "not an activity recording")):
        assert run_cli(plot_activity_main, [str(source), "-o", str(png)]) == 2
        assert message in capsys.readouterr().err
    for steps in ("5", "8:2", "0:11", "a:b"):
        assert run_cli(plot_activity_main, [str(recorded[1]), "-o", str(png), "--steps", steps]) == 2
        assert "--steps" in capsys.readouterr().err
    assert run_cli(plot_activity_main, [str(recorded[1]), "-o", str(tmp_path / "wave.svg")]) == 2
    assert not png.exists()


def test_a_stateful_circuit_records_its_state_from_rest(tmp_path):
    """The CPG swimmer's half-centres are recorded as their state v, replayed from rest as the actor stepped them."""
    from conftest import ROOT

    config = RunConfig(algo="cmaes", circuit=str(ROOT / "connectomes" / "swimmer_cpg.yaml"), env={"links": 4, "time_limit": 0.6},
                       steps=40, epoch_steps=40, test_episodes=1, algo_config={"population": 4, "episodes": 1, "workers": 0})
    run = train(config, tmp_path / "cpg", progress=False)
    path = tmp_path / "cpg.npz"
    assert run_cli(play_main, [str(run.path), "--record", str(path), "--episodes", "2"]) == 0
    recording = Recording.load(path)
    actor = load_policy(run.path).module
    circuit = actor.circuit
    state = circuit.initial_state(1)
    names = list(recording.names)
    for step, observation in enumerate(recording.observations):
        with torch.no_grad():
            _, state = circuit.step(actor.encode(torch.as_tensor(observation[None])), state)
        for k, neuron in enumerate(circuit.state_names):
            assert recording.activity[step, names.index(neuron)] == pytest.approx(float(state[0, k]), abs=1e-6)
    hco = recording.activity[:, names.index("hco_d")]
    assert hco.std() > 0.05  # it oscillates on its own
    panels = choose_panels(recording)
    assert "hco_d" in [str(recording.names[k]) for k in panels[0].columns]
