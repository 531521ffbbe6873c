"""ncap-plot: learning curves grouped over seeds, labelled by what differs; bad input exits 2."""

import pytest
from matplotlib.image import imread

from conftest import SWIMMER
from ncap_graph.plumbing import run_cli
from rl.plot import figure, group_runs, plot_main, png_bytes
from rl.trainer import RunConfig, train


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("runs")
    out = []
    for sigma in (0.1, 0.3):
        for seed in (0, 1):
            settings = {"population": 4, "episodes": 1, "workers": 0, "sigma": sigma}
            config = RunConfig(algo="cmaes", circuit=str(SWIMMER), env={"links": 4, "time_limit": 0.3}, steps=80, epoch_steps=40,
                               seed=seed, test_episodes=1, algo_config=settings, compile={"seed": seed})  # as sweeps seed
            out.append(train(config, root / f"s{sigma}-{seed}", progress=False).path)
    return out


def test_runs_that_differ_only_in_seed_form_one_group(runs):
    groups = group_runs(runs)
    assert sorted(groups) == ["sigma=0.1", "sigma=0.3"]
    assert all(len(members) == 2 for members in groups.values())


def test_plot_writes_a_png(runs, tmp_path):
    out = tmp_path / "curves.png"
    assert run_cli(plot_main, [*map(str, runs), "-o", str(out), "--x", "seconds"]) == 0
    assert imread(out).shape[:2] == (462, 770)  # 7 x 4.2 inches at 110 dpi
    assert run_cli(plot_main, [str(runs[0]), "--metric", "cmaes/sigma", "-o", str(tmp_path / "sigma.png")]) == 0


def test_reference_lines_are_drawn_and_labelled(runs, tmp_path):
    fig = figure(group_runs(runs), references=[(985.0, "the MLP"), (900.0, "goal")])
    lines, labels = fig.axes[0].get_legend_handles_labels()
    assert labels[-2:] == ["the MLP", "goal"]
    assert [list(line.get_ydata()) for line in lines[-2:]] == [[985.0, 985.0], [900.0, 900.0]]
    png_bytes(fig)
    out = tmp_path / "ref.png"
    assert run_cli(plot_main, [str(runs[0]), "--reference", "985=the MLP", "-o", str(out)]) == 0 and out.exists()


def test_bad_input_exits_2(runs, tmp_path, capsys):
    for bad in ("985", "x=label", "985=", "nan=label"):
        assert run_cli(plot_main, [str(runs[0]), "--reference", bad, "-o", str(tmp_path / "r.png")]) == 2
        assert f"--reference '{bad}': expected VALUE=LABEL" in capsys.readouterr().err
    assert not (tmp_path / "r.png").exists()
    assert run_cli(plot_main, [str(runs[0]), "--metric", "test/score", "-o", str(tmp_path / "x.png")]) == 2
    assert "no column 'test/score'" in capsys.readouterr().err
    assert run_cli(plot_main, [str(tmp_path / "missing"), "-o", str(tmp_path / "y.png")]) == 2
    assert "not a run directory" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists() and not (tmp_path / "y.png").exists()
