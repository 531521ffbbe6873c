from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SWIMMER = ROOT / "connectomes" / "swimmer.yaml"


@pytest.fixture
def swimmer_path() -> Path:
    return SWIMMER
