"""Neural activity of an episode: every neuron instance's activation at every step, and its kymograph.

`ncap-play RUN --record activity.npz` saves a `Recording`; `ncap-plot-activity activity.npz -o wave.png
[--steps A:B]` draws it: per-joint classes as joint x time heatmaps (the wave shows as stripes slanting
from the head down the body), per-joint outputs as stacked traces and single neurons as lines on top.
Panels come from the graph's attributes (class, joint, side, role), not from the swimmer's neuron names.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass, fields
from io import BytesIO
from pathlib import Path

import matplotlib
import numpy as np
import torch

from ncap_graph.plumbing import Location, atomic_write_bytes, run_cli

from .envs import EnvSpec
from .envs.spec import CONTROL_TIMESTEP
from .errors import ConfigError
from .plot import PALETTE, png_bytes
from .policies import CircuitActor

FORMAT = "ncap-activity/1"  # marks an npz written by `ncap-play --record`

__all__ = ["FORMAT", "ActivityRecorder", "Panel", "Recording", "choose_panels", "parse_steps", "plot_activity"]


@dataclass(frozen=True)
class Recording:
    """One episode of a circuit policy: per-neuron columns (graph order) and per-step rows.

    `ActivityRecorder.recording` makes one; `to_npz` and `load` write and read it.

    Attributes:
        names: (neurons,) instance ids, e.g. 'b_d[2]'.
        cls: (neurons,) each neuron's class.
        joint: (neurons,) its joint index; -1 for a single neuron.
        side: (neurons,) 'dorsal', 'ventral' or ''.
        role: (neurons,) 'input', 'hidden' or 'output'.
        doc: (neurons,) its class's doc string, for panel titles.
        activity: (steps, neurons) float32 activations; a leaky neuron's state at the end of each step.
        observations: (steps, obs_size) what the policy acted on.
        actions: (steps, joints) the torques sent to the body.
        rewards: (steps,) each step's reward.
        joint_angles: (steps, joints) radians.
        dt: Seconds per step.
        links: The body's links.
        checkpoint: The checkpoint's step, or 'none' (untrained).
        run: The run directory.
        circuit: The circuit's name.
        env: The `EnvSpec`, as JSON.
        seed: The episode's seed.

    Examples:
        >>> import torch
        >>> from ncap_graph.plumbing import Location
        >>> from rl.activity import ActivityRecorder
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.play import play
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4, time_limit=0.3)  # 10 steps
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> def act(observations):
        ...     with torch.no_grad():
        ...         return actor(torch.as_tensor(observations, dtype=torch.float32)).numpy()
        >>> recorder = ActivityRecorder(actor, spec, Location("example"))
        >>> scores = play(act, spec, episodes=1, seed=0, recorder=recorder)
        >>> recording = recorder.recording("example", checkpoint="none", seed=0)
        >>> recording.steps, recording.activity.shape, recording.names[:5].tolist()
        (10, (10, 26), ['q[0]', 'q[1]', 'q[2]', 'osc_d', 'osc_v'])
        >>> import pathlib, tempfile
        >>> folder = tempfile.TemporaryDirectory()
        >>> path = pathlib.Path(folder.name) / "activity.npz"
        >>> _ = path.write_bytes(recording.to_npz())
        >>> bool((Recording.load(path).activity == recording.activity).all())
        True
        >>> folder.cleanup()
    """

    names: np.ndarray  # (neurons,) instance ids, e.g. 'b_d[2]'
    cls: np.ndarray  # (neurons,) neuron class
    joint: np.ndarray  # (neurons,) joint index, -1 for a single neuron
    side: np.ndarray  # (neurons,) 'dorsal', 'ventral' or ''
    role: np.ndarray  # (neurons,) 'input', 'hidden' or 'output'
    doc: np.ndarray  # (neurons,) the class's doc string, for panel titles
    activity: np.ndarray  # (steps, neurons) float32
    observations: np.ndarray  # (steps, obs_size) what the policy acted on
    actions: np.ndarray  # (steps, joints) the torques sent to the body
    rewards: np.ndarray  # (steps,)
    joint_angles: np.ndarray  # (steps, joints) radians
    dt: float  # seconds per step
    links: int
    checkpoint: str  # the checkpoint's step, or 'none' (untrained)
    run: str
    circuit: str
    env: str  # the EnvSpec as JSON
    seed: int

    @property
    def steps(self) -> int:
        """The steps recorded."""
        return len(self.activity)

    def to_npz(self) -> bytes:
        """The recording as compressed npz bytes (`Recording.load` reads them).

        Returns:
            The npz file's bytes, every field and the `FORMAT` mark.
        """
        buffer = BytesIO()
        np.savez_compressed(buffer, format=FORMAT, **{f.name: getattr(self, f.name) for f in fields(self)})
        return buffer.getvalue()

    @classmethod
    def load(cls, path: str | Path) -> Recording:
        """Read an npz written by `ncap-play --record`; anything else is a located error.

        Args:
            path: The npz file.

        Returns:
            The recording.

        Raises:
            ConfigError: No such file, not an npz, not a recording, or an inconsistent one.
        """
        where = Location(str(path))
        if not Path(path).is_file():
            raise ConfigError(where, "no such file")
        hint = "make one with ncap-play RUN_DIR --record activity.npz"
        try:
            data = np.load(path, allow_pickle=False)
        except (OSError, ValueError, EOFError, zipfile.BadZipFile):
            raise ConfigError(where, "not an npz file", hint) from None
        if not isinstance(data, np.lib.npyio.NpzFile) or "format" not in data or str(data["format"]) != FORMAT:
            raise ConfigError(where, "not an activity recording (made by ncap-play --record)", hint)
        with data:
            missing = [f.name for f in fields(cls) if f.name not in data]
            if missing:
                raise ConfigError(where, f"the recording lacks {', '.join(missing)}", hint)
            kinds = {"float": float, "int": int, "str": str}  # metadata fields (annotations are strings here)
            values = {f.name: kinds[f.type](data[f.name]) if f.type in kinds else data[f.name] for f in fields(cls)}
        recording = cls(**values)
        if recording.activity.ndim != 2 or recording.activity.shape[1] != len(recording.names) or recording.steps == 0 \
                or len(recording.actions) != recording.steps:
            raise ConfigError(where, f"inconsistent recording: activity {recording.activity.shape}, "
                                      f"{len(recording.names)} names, {len(recording.actions)} actions")
        return recording


class ActivityRecorder:
    """Collects the first episode's activity from the observations a circuit actor acts on.

    It recomputes the circuit on each observation rather than wrapping the policy, so recording cannot
    change an action. Activations are read from the input layer and every layer's units; a relay unit
    (`node@d`, an identity copy through a skipped layer) is never read: each instance once, at its layer.
    A leaky neuron's column is its state v at the end of the step (the circuit replays the episode from rest).

    Args:
        actor: The policy: a `CircuitActor`.
        spec: The environment it acts in.
        where: Where to locate the error when `actor` is no circuit (the run's config.yaml).

    Attributes:
        actor: The circuit policy.
        spec: Its environment.
        nodes: The circuit's neuron instances, in graph order: the recording's columns.
        columns: Each node's column among the circuit's input, layer and state units.
        rows: The steps recorded so far: 'activity', 'observations', 'actions' and 'rewards', one array per step.

    Raises:
        ConfigError: `actor` is not a circuit (an MLP).

    Examples:
        `play` hands it each step of the first episode:

        >>> import torch
        >>> from ncap_graph.plumbing import Location
        >>> from rl.activity import ActivityRecorder
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.play import play
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4, time_limit=0.3)  # 10 steps
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> def act(observations):
        ...     with torch.no_grad():
        ...         return actor(torch.as_tensor(observations, dtype=torch.float32)).numpy()
        >>> recorder = ActivityRecorder(actor, spec, Location("example"))
        >>> scores = play(act, spec, episodes=1, seed=0, recorder=recorder)
        >>> len(recorder.rows["activity"]), recorder.recording("example", "none", 0).actions.shape
        (10, (10, 3))
    """

    def __init__(self, actor: torch.nn.Module, spec: EnvSpec, where: Location):
        if not isinstance(actor, CircuitActor):
            raise ConfigError(where, "--record needs a circuit policy; this run's policy is an MLP",
                               "record a run trained with --model circuit")
        self.actor, self.spec = actor, spec
        circuit = actor.circuit
        circuit.reset()
        units = [*circuit.input_names, *(unit for layer in circuit.unit_names for unit in layer),
                 *circuit.state_names]
        column = {unit: k for k, unit in enumerate(units)}
        self.nodes = list(actor.compiled.graph.nodes)
        self.columns = torch.tensor([column[node] for node in self.nodes])
        self.rows: dict[str, list[np.ndarray]] = {"activity": [], "observations": [], "actions": [], "rewards": []}

    def step(self, observation: np.ndarray, action: np.ndarray, reward: float) -> None:
        """Record one step: every neuron's value, the observation, the action and the reward.

        Args:
            observation: (obs_size,) what the policy acted on.
            action: (joints,) its action.
            reward: The step's reward.
        """
        with torch.no_grad():
            circuit = self.actor.circuit
            x0 = self.actor.encode(torch.as_tensor(observation[None], dtype=torch.float32))
            layers = circuit.run(x0, record=True)
            state = [circuit.state[:, : len(circuit.state_names)]] if circuit.stateful else []
            units = torch.cat([x0, *layers, *state], dim=1)[0]
        for key, value in zip(self.rows, (units[self.columns].numpy(), observation, action, reward), strict=True):
            self.rows[key].append(np.asarray(value, dtype=np.float32))

    def recording(self, run: str, checkpoint: str, seed: int) -> Recording:
        """The episode recorded so far, with the circuit's neurons and the run's provenance.

        Args:
            run: The run directory, for the record.
            checkpoint: The checkpoint's step, or 'none'.
            seed: The episode's seed.

        Returns:
            The recording.
        """
        compiled = self.actor.compiled
        graph = compiled.graph
        attribute = {key: [graph.nodes[n][key] for n in self.nodes] for key in ("cls", "joint", "side", "role")}
        rows = {key: np.stack(value) for key, value in self.rows.items()}
        return Recording(
            names=np.array(self.nodes),
            cls=np.array(attribute["cls"]),
            joint=np.array([-1 if j is None else j for j in attribute["joint"]]),
            side=np.array([s or "" for s in attribute["side"]]),
            role=np.array(attribute["role"]),
            doc=np.array([compiled.circuit.neuron(c).doc for c in attribute["cls"]]),
            joint_angles=rows["observations"][:, : self.spec.action_size],
            dt=CONTROL_TIMESTEP,
            links=self.spec.links, checkpoint=checkpoint, run=run, circuit=compiled.circuit.name,
            env=json.dumps(self.spec.to_dict()), seed=seed, **rows,
        )



@dataclass(frozen=True)
class Panel:
    """One row of the kymograph: `columns` of the recording, in joint order for a per-joint class.

    Attributes:
        kind: 'lines' (single neurons), 'traces' (a per-joint output, one offset trace per joint) or 'heatmap'.
        title: The panel's title: the class and its doc.
        columns: The recording's columns it draws.

    Examples:
        >>> from rl.activity import Panel
        >>> Panel("heatmap", "b_d: dorsal B-neuron", [11, 12, 13]).kind
        'heatmap'
    """

    kind: str  # 'lines' (single neurons), 'traces' (a per-joint output, one offset trace per joint), 'heatmap'
    title: str
    columns: list[int]


def choose_panels(recording: Recording) -> list[Panel]:
    """The activity figure: every neuron class over time, in the circuit's declaration order.

    Single neurons as lines, each per-joint output class as stacked traces, each per-joint hidden class as a joint x time heatmap,
    in the circuit's declaration order. Per-joint inputs (the body's own joint angles) are left out: the first hidden classes read
    them.

    Args:
        recording: The episode.

    Returns:
        The panels, top to bottom.

    Examples:
        >>> import torch
        >>> from ncap_graph.plumbing import Location
        >>> from rl.activity import ActivityRecorder
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.play import play
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4, time_limit=0.3)  # 10 steps
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> def act(observations):
        ...     with torch.no_grad():
        ...         return actor(torch.as_tensor(observations, dtype=torch.float32)).numpy()
        >>> recorder = ActivityRecorder(actor, spec, Location("example"))
        >>> scores = play(act, spec, episodes=1, seed=0, recorder=recorder)
        >>> from rl.activity import choose_panels
        >>> for panel in choose_panels(recorder.recording("example", "none", 0))[:4]:
        ...     print(panel.kind, panel.title, panel.columns)
        lines single neurons [3, 4]
        traces torque: joint torque in [-1, 1] [23, 24, 25]
        heatmap q_d: dorsal stretch [5, 6, 7]
        heatmap q_v: ventral stretch [8, 9, 10]
    """
    per_joint: dict[str, list[int]] = {}
    for k, cls in enumerate(recording.cls):
        if recording.joint[k] >= 0:
            per_joint.setdefault(str(cls), []).append(k)
    singles = [k for k in range(len(recording.names)) if recording.joint[k] < 0]
    panels = [Panel("lines", "single neurons", singles)] if singles else []
    for role, kind in (("output", "traces"), ("hidden", "heatmap")):
        for cls, columns in per_joint.items():
            if recording.role[columns[0]] == role:
                doc = str(recording.doc[columns[0]])
                title = f"{cls}: {doc}" if doc else cls
                panels.append(Panel(kind, title, sorted(columns, key=lambda k: recording.joint[k])))
    return panels


WIDTH_INCHES, DPI = 10.0, 100
PANEL_INCHES = {"lines": 1.3, "traces": 1.6, "heatmap": 0.85}
MARGIN_INCHES = 1.0  # title above, time axis below


def plot_activity(recording: Recording, steps: slice) -> bytes:
    """PNG bytes of the kymograph of `recording` over `steps` (time in seconds on a shared axis).

    Args:
        recording: The episode.
        steps: The window of steps to draw (`parse_steps`).

    Returns:
        The PNG file's bytes: one panel per `choose_panels` entry.

    Examples:
        >>> import torch
        >>> from ncap_graph.plumbing import Location
        >>> from rl.activity import ActivityRecorder
        >>> from rl.envs.spec import EnvSpec
        >>> from rl.play import play
        >>> from rl.policies import CircuitActor, load_circuit_model
        >>> spec = EnvSpec(links=4, time_limit=0.3)  # 10 steps
        >>> actor = CircuitActor(load_circuit_model("swimmer", spec), spec)
        >>> def act(observations):
        ...     with torch.no_grad():
        ...         return actor(torch.as_tensor(observations, dtype=torch.float32)).numpy()
        >>> recorder = ActivityRecorder(actor, spec, Location("example"))
        >>> scores = play(act, spec, episodes=1, seed=0, recorder=recorder)
        >>> from rl.activity import plot_activity
        >>> png = plot_activity(recorder.recording("example", "none", 0), slice(0, 10))
        >>> png[1:4]
        b'PNG'
    """
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = choose_panels(recording)
    heights = [PANEL_INCHES[p.kind] for p in panels]
    total = sum(heights) + MARGIN_INCHES
    fig = plt.figure(figsize=(WIDTH_INCHES, total), dpi=DPI)
    grid = fig.add_gridspec(len(panels), 2, width_ratios=[1, 0.012], height_ratios=heights, left=0.07, right=0.88,
                            top=1 - 0.55 / total, bottom=0.45 / total, hspace=0.45, wspace=0.015)
    index = np.arange(recording.steps)[steps]
    time, window = index * recording.dt, recording.activity[steps]
    limits = (time[0] - recording.dt / 2, time[-1] + recording.dt / 2)
    axes: list = []
    for row, panel in enumerate(panels):
        ax = fig.add_subplot(grid[row, 0], sharex=axes[0] if axes else None)
        values = window[:, panel.columns]
        if panel.kind == "lines":
            for colour, k in zip(PALETTE * len(panel.columns), panel.columns, strict=False):
                ax.plot(time, window[:, k], color=colour, linewidth=1.2, label=str(recording.names[k]))
            ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
            ax.grid(alpha=0.3)
        elif panel.kind == "traces":
            spacing = 2.4 * max(float(np.abs(values).max()), 1e-6)
            for j, colour in zip(range(len(panel.columns)), PALETTE * len(panel.columns), strict=False):
                ax.axhline(-j * spacing, color="0.85", linewidth=0.6)
                ax.plot(time, values[:, j] - j * spacing, color=colour, linewidth=1.0)
            ax.set_yticks(-spacing * np.arange(len(panel.columns)), [str(j) for j in range(len(panel.columns))])
            ax.set_ylabel("joint", fontsize=8)
        else:
            image = ax.imshow(values.T, aspect="auto", cmap="viridis", interpolation="nearest",
                              extent=(*limits, len(panel.columns) - 0.5, -0.5))
            fig.colorbar(image, cax=fig.add_subplot(grid[row, 1])).ax.tick_params(labelsize=7)
            ax.set_yticks(range(len(panel.columns)))
            ax.set_ylabel("joint", fontsize=8)
        ax.set_title(panel.title, loc="left", fontsize=9, pad=3)
        ax.tick_params(labelsize=7, labelbottom=row == len(panels) - 1)
        axes.append(ax)
    axes[0].set_xlim(*limits)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"{recording.circuit}, {recording.links} links, checkpoint {recording.checkpoint}: "
                 f"steps {index[0]}-{index[-1]} of {recording.steps}, head = joint 0", fontsize=10)
    return png_bytes(fig)


def parse_steps(text: str, total: int) -> slice:
    """'A:B' (either side may be left out) as a slice of a recording of `total` steps.

    Args:
        text: 'A:B', ':B' or 'A:'.
        total: The recording's steps.

    Returns:
        The slice.

    Raises:
        ValueError: Not A:B, or not 0 <= A < B <= `total`.

    Examples:
        >>> from rl.activity import parse_steps
        >>> parse_steps("200:", 1000), parse_steps(":50", 1000)
        (slice(200, 1000, None), slice(0, 50, None))
        >>> parse_steps("50:20", 1000)
        Traceback (most recent call last):
        ValueError: --steps 50:20: need A < B <= 1000 (the recording has 1000 steps)
    """
    match = re.fullmatch(r"(\d*):(\d*)", text)
    if match is None:
        raise ValueError(f"--steps must look like A:B, e.g. 0:200, got {text!r}")
    start = int(match[1]) if match[1] else 0
    stop = int(match[2]) if match[2] else total
    if not start < stop <= total:
        raise ValueError(f"--steps {text}: need A < B <= {total} (the recording has {total} steps)")
    return slice(start, stop)


def plot_activity_main(argv: Sequence[str] | None = None) -> int:
    """`ncap-plot-activity`: draw a recorded episode as a kymograph; exit status."""
    parser = argparse.ArgumentParser(prog="ncap-plot-activity",
                                     description="Draw a recorded episode's neural activity as a kymograph.")
    parser.add_argument("recording", help="an npz written by ncap-play --record")
    parser.add_argument("-o", "--output", default="activity.png", help="PNG to write (default activity.png)")
    parser.add_argument("--steps", help="a window A:B of the episode's steps (default: all)")
    args = parser.parse_args(argv)
    if not args.output.endswith(".png"):
        raise ValueError(f"cannot write '{args.output}': ncap-plot-activity writes .png")
    recording = Recording.load(args.recording)
    steps = parse_steps(args.steps, recording.steps) if args.steps else slice(0, recording.steps)
    atomic_write_bytes(Path(args.output), plot_activity(recording, steps))
    print(f"wrote {args.output}", file=sys.stderr)
    return 0


def ncap_plot_activity() -> None:
    """The `ncap-plot-activity` command."""
    sys.exit(run_cli(plot_activity_main))
