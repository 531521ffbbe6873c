import os
from pathlib import Path

import pytest
import torch

os.environ.setdefault("MUJOCO_GL", "egl")  # headless, before anything imports dm_control

ROOT = Path(__file__).resolve().parents[1]
SWIMMER = ROOT / "connectomes" / "swimmer.yaml"
SWEEP_BASE = f"""\
base:
  circuit: {SWIMMER}
  env: {{links: 4, time_limit: 0.3}}
  steps: 80
  epoch_steps: 40
  test_episodes: 2
"""  # a sweep file's base of tiny runs: 10-step episodes, two epochs


@pytest.fixture
def swimmer_path() -> Path:
    return SWIMMER


@pytest.fixture(autouse=True, scope="session")
def one_torch_thread():
    """Tests share 2 cores with environment workers: more intra-op threads only spin (and vary results)."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)
