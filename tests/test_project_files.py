"""The project's own files: licence, citation and changelog agree with the package."""

from pathlib import Path

import tomllib
import yaml

ROOT = Path(__file__).resolve().parent.parent


def test_the_licence_citation_and_changelog_agree_with_the_package():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["license"] == "MIT" and (ROOT / "LICENSE").read_text().startswith("MIT License")
    citation = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert citation["cff-version"] == "1.2.0" and citation["license"] == project["license"]
    assert citation["version"] == project["version"] and citation["authors"] and citation["message"]
    titles = {r["title"] for r in citation["references"]}
    assert "Neural Circuit Architectural Priors for Embodied Control" in titles
    assert all(r.get("doi") or r.get("identifiers") or r.get("url") for r in citation["references"])
    changelog = (ROOT / "CHANGELOG.md").read_text()
    assert changelog.startswith("# Changelog") and "## Unreleased" in changelog
