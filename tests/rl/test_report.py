"""ncap-report: a study's page (Markdown and HTML), its figures, paired effects and confidence intervals."""

import re

import pytest
from matplotlib.image import imread

from conftest import SWEEP_BASE
from ncap_graph.plumbing import run_cli
from rl.report import report_main
from rl.study import Estimate, Study, effects
from rl.sweep import read_summary, sweep_main

SWEEP = """\
name: tiny
description: search algorithms with and without sign constraints
""" + SWEEP_BASE + """\
  algo_config: {population: 4}
grid:
  algo: [cmaes, es]
  compile.sign_constraints: [true, false]
seeds: 2
evaluate: {links: [4, 5], viscosity: [0.0], episodes: 1}
"""


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    folder = tmp_path_factory.mktemp("report")
    (folder / "tiny.yaml").write_text(SWEEP)
    assert run_cli(sweep_main, [str(folder / "tiny.yaml"), "--out", str(folder / "study")]) == 0
    assert run_cli(report_main, [str(folder / "study")]) == 0
    return folder / "study"


def test_the_report_writes_a_page_with_its_figures(study):
    page = (study / "report.md").read_text()
    for figure in ("curves-cmaes.png", "curves-es.png", "scores.png"):
        assert f"]({figure})" in page
        assert imread(study / figure).shape[1] == 770  # 7 inches at 110 dpi
    assert page.startswith("# Study: tiny\n\nsearch algorithms with and without sign constraints")
    assert "8 runs (8 done), 80 environment steps each, seeds per group: 2." in page
    for group in ("cmaes, sign constraints", "cmaes, no sign constraints", "es, no sign constraints"):
        assert re.search(rf"^\| {re.escape(group)} \| 2/2 \| 4 \|", page, re.MULTILINE)
    html = (study / "report.html").read_text()
    assert '<img src="scores.png"' in html
    assert html.count("<table>") == len(re.findall(r"^\|(---\|)+$", page, re.MULTILINE)) >= 2  # the same tables


def test_the_score_table_holds_means_and_95_percent_intervals(study):
    rows = [r for r in read_summary(study) if r["group"] == "cmaes, sign constraints"]
    expected = Estimate.of([float(r["final_score"]) for r in rows]).text()
    page = (study / "report.md").read_text()
    line = next(line for line in page.splitlines() if line.startswith("| cmaes, sign constraints |"))
    assert f"| {expected} |" in line and " ± " in expected


def test_effects_pair_runs_that_differ_only_in_one_axis(study):
    summary = Study.read(study)
    (signs,) = [e for e in effects(summary, "algo") if e["axis"] == "compile.sign_constraints" and e["algo"] == "es"]
    assert signs["change"] == "True → False" and signs["pairs"] == "2"
    by = {(r["algo"], r["compile.sign_constraints"], r["seed"]): float(r["final_score"]) for r in summary.done}
    differences = [by["es", "False", seed] - by["es", "True", seed] for seed in ("0", "1")]
    assert signs["Δ final score"] == Estimate.of(differences).text(signed=True)
    assert set(signs) == {"algo", "axis", "change", "pairs", "Δ score at step 0", "Δ final score", "Δ gain (final − step 0)",
                          "Δ AUC"}
    assert "## Effects" in (study / "report.md").read_text()


def test_a_95_percent_interval_is_the_t_interval():
    estimate = Estimate.of([1.0, 2.0, 3.0])
    assert estimate.mean == 2.0 and estimate.half_width == pytest.approx(4.3027 / 3**0.5, rel=1e-4)
    assert Estimate.of([5.0]).text() == "5.0" and Estimate.of([]).text() == ""


def test_the_report_shows_the_transfer_heatmap_and_its_table(study):
    page = (study / "report.md").read_text()
    assert "## Transfer" in page and "](transfer.png)" in page
    assert re.search(r"^\| cmaes, sign constraints \| 5 \| \d", page, re.MULTILINE)


def test_bad_input_exits_2(study, tmp_path, capsys):
    assert run_cli(report_main, [str(tmp_path)]) == 2
    assert "not a study directory (summary.csv is missing)" in capsys.readouterr().err
    assert run_cli(report_main, [str(study), "--split", "algoo"]) == 2
    assert "no axis column 'algoo' (did you mean 'algo'?)" in capsys.readouterr().err
