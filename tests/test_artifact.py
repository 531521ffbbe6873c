"""The .ncap artifact: compile -> save -> load gives the same network, and loads without pickle."""

import pytest
import torch

from conftest import SWIMMER
from ncap_graph import CircuitError, compile_circuit, load_artifact, load_circuit, load_circuit_text, save_artifact


def test_round_trip_keeps_options_weights_and_outputs(tmp_path):
    compiled = compile_circuit(SWIMMER, joints=7, modules=["speed"], weight_sharing=False, init="uniform", seed=5)
    with torch.no_grad():
        compiled.module.theta.mul_(1.5)  # as if trained
    path = save_artifact(compiled, tmp_path / "swimmer7.ncap")
    raw = torch.load(path, weights_only=True)  # plain data only: no code runs on load
    assert raw["format"] == "ncap-artifact" and raw["options"]["joints"] == 7
    loaded = load_artifact(path)
    assert loaded.options == compiled.options
    assert loaded.circuit == compiled.circuit
    assert loaded.module.parameter_names == compiled.module.parameter_names
    joint_pos, speed, t = torch.rand(9, 7) * 2 - 1, torch.rand(9, 1), torch.randint(0, 500, (9, 1)).float()
    torch.testing.assert_close(
        loaded.module(joint_pos, speed_control=speed, timesteps=t),
        compiled.module(joint_pos, speed_control=speed, timesteps=t),
        rtol=0,
        atol=0,
    )


def test_saving_is_atomic_and_leaves_no_temporary_files(tmp_path):
    compiled = compile_circuit(SWIMMER, joints=3)
    save_artifact(compiled, tmp_path / "a.ncap")
    save_artifact(compiled, tmp_path / "a.ncap")  # overwrite in place
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.ncap"]


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"not a torch file", "not a readable .ncap artifact"),
        (None, "no such artifact file"),
    ],
)
def test_bad_artifacts_are_located_errors(tmp_path, content, message):
    path = tmp_path / "bad.ncap"
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(CircuitError, match=message) as info:
        load_artifact(path)
    assert str(info.value).startswith(str(path))


def test_foreign_torch_file_is_refused(tmp_path):
    path = tmp_path / "weights.pt"
    torch.save({"theta": torch.zeros(3)}, path)
    with pytest.raises(CircuitError, match="not an ncap-graph artifact"):
        load_artifact(path)


def test_spec_round_trips_through_yaml():
    circuit = load_circuit(SWIMMER)
    again = load_circuit_text(circuit.to_yaml())
    assert again == circuit
    assert [s.note for s in again.synapses] == [s.note for s in circuit.synapses]
