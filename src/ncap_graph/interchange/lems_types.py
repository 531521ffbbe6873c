"""The LEMS ComponentTypes an exported circuit runs on: the control step of `compiler.step` as clocked discrete updates.

jLEMS evaluates a derived value that crosses cells (a synapse reading its pre cell) a step late or on time depending
on the order it visits the cells in, so a chain of memoryless units cannot settle within one LEMS step. Every unit
therefore publishes its value as a state that changes only at its own event, and a control step is a fixed
schedule of *phases* of `ticks` LEMS steps each, long enough for every published value to reach its readers:

    phase 0: delayed synapses shift their history (from the second control step on); tapes move to this step's value
    phase 1: input cells latch the recorded value of this control step (the current of their tapes)
    per substep s (phases 2 + s * stride onwards, stride = layers + 2):
        phase + d - 1: memoryless units at layer d latch act(bias + sum_j w_j x_j)
        phase + layers: leaky units compute v' = (1 - alpha) v + beta (rest + sum_j w_j x_j + sum_k g_k (v_k - v) + s v)
        phase + layers + 1: leaky units commit v' (their output f(v) follows), keeping the output before as `tap`

alpha and beta are the module's (exponential or explicit Euler with the substep dt and the gap conductance s),
so the traces equal the module's to rounding. A unit fires when t passes its next due time, computed from its
counts of substeps and control steps (no drifting clock). Currents are in amperes and potentials in volts, one unit each.
"""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

__all__ = ["ACTIVATION_CASES", "CLOCK_PARAMETERS", "SYNAPSE_TYPES", "component", "delayed_synapse_type", "input_type",
           "leaky_type", "lems_document", "memoryless_type", "tape_type", "type_name"]

# each activation as the LEMS cases of y = f(x); the graded clamp and relu are exact, tanh and sigmoid to rounding
ACTIVATION_CASES = {
    "graded": (("x .lt. 0", "0"), ("x .gt. 1", "1"), (None, "x")),
    "relu": (("x .lt. 0", "0"), (None, "x")),
    "identity": ((None, "x"),),
    "tanh": ((None, "tanh(x)"),),
    "sigmoid": ((None, "1 / (1 + exp(-x))"),),
}
CLOCK_PARAMETERS = ("phase", "substeps", "stride", "phases", "ticks")  # dimensionless; `tick` is the LEMS dt


# what every unit's component type has: the synapses it sums (in amperes), its output and delayed tap, a spike port
_CELL_PORTS = """
  <Constant name="AMP" dimension="current" value="1A"/>
  <Attachments name="synapses" type="basePointCurrent"/>
  <Exposure name="output" dimension="none"/>
  <Exposure name="tap" dimension="none"/>
  <EventPort name="spike" direction="out"
    description="never fires (jLEMS connects an input to its cell through an event port)"/>"""


def type_name(kind: str, activation: str) -> str:
    """`ncapLeakyGraded`, `ncapMemorylessRelu`: the ComponentType of a unit.

    Args:
        kind: 'leaky' or 'memoryless'.
        activation: The unit's activation (a key of `ACTIVATION_CASES`).

    Returns:
        The ComponentType's name.

    Examples:
        >>> from ncap_graph.interchange.lems_types import type_name
        >>> type_name("leaky", "graded"), type_name("memoryless", "relu")
        ('ncapLeakyGraded', 'ncapMemorylessRelu')
    """
    return f"ncap{kind.capitalize()}{activation.capitalize()}"


def _events(counter: str, phase: str, assignments: str) -> str:
    """The OnConditions of an event at `phase` of every substep.

    `assignments`, then the counters on (`counter`_sub the substep, `counter`_step the control step). The due time is computed
    from the counters in the test itself, so a counter moved on by the first OnCondition is seen by the second within the same
    LEMS step.
    """
    sub, step = f"{counter}_sub", f"{counter}_step"
    due = f"t .gt. tick * (ticks * (phases * {step} + {phase} + stride * {sub}) + 0.5)"
    return f"""
    <OnCondition test="{due} .and. {sub} .lt. substeps - 1.5">{assignments}
      <StateAssignment variable="{sub}" value="{sub} + 1"/>
    </OnCondition>
    <OnCondition test="{due} .and. {sub} .gt. substeps - 1.5">{assignments}
      <StateAssignment variable="{sub}" value="0"/>
      <StateAssignment variable="{step}" value="{step} + 1"/>
    </OnCondition>"""


NO_EVENT = '\n    <OnCondition test="t .lt. 0"><EventOut port="spike"/></OnCondition>'  # the port in use, never fired


def _counters(*counters: str) -> tuple[str, str]:
    """The counters' state variables and their OnStart assignments (0)."""
    names = [f"{c}_{part}" for c in counters for part in ("sub", "step")]
    return ("".join(f'\n    <StateVariable name="{n}" dimension="none"/>' for n in names),
            "".join(f'<StateAssignment variable="{n}" value="0"/>' for n in names))


def _clock() -> str:
    return "".join(f'\n  <Parameter name="{p}" dimension="none"/>' for p in CLOCK_PARAMETERS) + \
        '\n  <Parameter name="tick" dimension="time" description="the LEMS time step"/>'


def _activation(name: str, variable: str = "y") -> str:
    exposed = f' exposure="{variable}"' if variable == "output" else ""
    cases = "".join(f'\n      <Case condition="{c}" value="{v}"/>' if c else f'\n      <Case value="{v}"/>'
                    for c, v in ACTIVATION_CASES[name])
    head = f'<ConditionalDerivedVariable name="{variable}" dimension="none"{exposed}>'
    return f"\n    {head}{cases}\n    </ConditionalDerivedVariable>"


def memoryless_type(activation: str) -> str:
    """The LEMS ComponentType of a memoryless unit of `activation`, latching its value once per substep.

    Args:
        activation: The unit's activation (a key of `ACTIVATION_CASES`).

    Returns:
        The `<ComponentType>` element, as XML text.

    Examples:
        >>> import xml.etree.ElementTree as ET
        >>> from ncap_graph.interchange.lems_types import memoryless_type
        >>> element = ET.fromstring(memoryless_type("relu"))
        >>> element.get("name"), element.get("extends"), [p.get("name") for p in element.iter("Parameter")]
        ('ncapMemorylessRelu', 'baseCell', ['bias', 'phase', 'substeps', 'stride', 'phases', 'ticks', 'tick'])
    """
    states, starts = _counters("fired")
    latch = '\n      <StateAssignment variable="output" value="y"/>'
    return f"""
<ComponentType name="{type_name('memoryless', activation)}" extends="baseCell"
  description="A memoryless unit: at its phase of every substep it latches {activation}(bias + sum of its inputs).">
  <Parameter name="bias" dimension="none"/>{_clock()}{_CELL_PORTS}
  <Dynamics>
    <StateVariable name="output" dimension="none" exposure="output"/>{states}
    <DerivedVariable name="iSyn" dimension="current" select="synapses[*]/i" reduce="add"/>
    <DerivedVariable name="x" dimension="none" value="bias + iSyn / AMP"/>{_activation(activation)}
    <DerivedVariable name="tap" dimension="none" exposure="tap" value="output"/>
    <OnStart><StateAssignment variable="output" value="0"/>{starts}</OnStart>{_events("fired", "phase", latch)}{NO_EVENT}
  </Dynamics>
</ComponentType>"""


def leaky_type(activation: str, euler: bool) -> str:
    """The LEMS ComponentType of a leaky unit of `activation`, integrated by explicit or exponential Euler.

    Args:
        activation: The unit's activation of its v (a key of `ACTIVATION_CASES`).
        euler: Explicit Euler (alpha = rate); False: exponential Euler (alpha = 1 - exp(-rate)), as the module.

    Returns:
        The `<ComponentType>` element, as XML text.

    Examples:
        >>> import xml.etree.ElementTree as ET
        >>> from ncap_graph.interchange.lems_types import leaky_type
        >>> element = ET.fromstring(leaky_type("graded", euler=False))
        >>> element.get("name"), [p.get("name") for p in element.iter("Parameter")][:4]
        ('ncapLeakyGraded', ['tau', 'dt', 'rest', 'conductance'])
        >>> [p.get("value") for p in element.iter("DerivedParameter") if p.get("name") == "alpha"]
        ['1 - exp(-rate)']
    """
    alpha = "rate" if euler else "1 - exp(-rate)"
    method = "explicit Euler" if euler else "exponential Euler"
    states, starts = _counters("computed", "committed")
    compute = ('\n      <StateAssignment variable="vnext" '
               'value="VOLT * ((1 - alpha) * x + beta * (rest + iSyn / AMP + conductance * x))"/>')
    commit = '\n      <StateAssignment variable="tap" value="output"/>\n      <StateAssignment variable="v" value="vnext"/>'
    return f"""
<ComponentType name="{type_name('leaky', activation)}" extends="baseCellMembPot"
  description="A leaky graded unit, tau dv/dt = rest + sum_j w_j x_j - v + sum_k g_k (v_k - v), output {activation}(v),
    moved one substep of dt at a time by {method} (alpha = {alpha}, rate = dt (1 + conductance) / tau).">
  <Parameter name="tau" dimension="time"/>
  <Parameter name="dt" dimension="time" description="the module's substep"/>
  <Parameter name="rest" dimension="none"/>
  <Parameter name="conductance" dimension="none" description="the sum of its gap junctions' conductances"/>{_clock()}
  <DerivedParameter name="rate" dimension="none" value="dt * (1 + conductance) / tau"/>
  <DerivedParameter name="alpha" dimension="none" value="{alpha}"/>
  <DerivedParameter name="beta" dimension="none" value="alpha / (1 + conductance)"/>{_CELL_PORTS}
  <Constant name="VOLT" dimension="voltage" value="1V"/>
  <Dynamics>
    <StateVariable name="v" dimension="voltage" exposure="v"/>
    <StateVariable name="vnext" dimension="voltage"/>
    <StateVariable name="tap" dimension="none" exposure="tap"/>{states}
    <DerivedVariable name="iSyn" dimension="current" select="synapses[*]/i" reduce="add"/>
    <DerivedVariable name="x" dimension="none" value="v / VOLT"/>{_activation(activation, 'output')}
    <OnStart>
      <StateAssignment variable="v" value="rest * VOLT"/><StateAssignment variable="vnext" value="rest * VOLT"/>
      <StateAssignment variable="tap" value="0"/>{starts}
    </OnStart>{_events("computed", "phase", compute)}{_events("committed", "(phase + 1)", commit)}{NO_EVENT}
  </Dynamics>
</ComponentType>"""


def input_type() -> str:
    """The LEMS ComponentType of an input unit, latching its recorded value once per control step.

    Returns:
        The `ncapInput` `<ComponentType>` element, as XML text.

    Examples:
        >>> import xml.etree.ElementTree as ET
        >>> from ncap_graph.interchange.lems_types import input_type
        >>> element = ET.fromstring(input_type())
        >>> element.get("name"), element.get("extends"), [v.get("name") for v in element.iter("StateVariable")]
        ('ncapInput', 'baseCell', ['output', 'fired_sub', 'fired_step'])
    """
    states, starts = _counters("fired")
    latch = '\n      <StateAssignment variable="output" value="y"/>'
    return f"""
<ComponentType name="ncapInput" extends="baseCell"
  description="An input unit (joint angle, oscillator, control): at phase 1 of every control step it latches the sum
    of its currents in amperes: its tapes', the recording's value for that step (its connections' ends add none).">
  {_clock()}{_CELL_PORTS}
  <Dynamics>
    <StateVariable name="output" dimension="none" exposure="output"/>{states}
    <DerivedVariable name="iSyn" dimension="current" select="synapses[*]/i" reduce="add"/>
    <DerivedVariable name="y" dimension="none" value="iSyn / AMP"/>
    <DerivedVariable name="tap" dimension="none" exposure="tap" value="output"/>
    <OnStart><StateAssignment variable="output" value="0"/>{starts}</OnStart>{_events("fired", "phase", latch)}{NO_EVENT}
  </Dynamics>
</ComponentType>"""

def tape_type(length: int) -> str:
    """A piece of recording.

    `length` values from control step `start` on, a current of each value in turn (a shift register moved at phase 0 of its steps,
    0 outside them). An input cell's tapes, one after the other, replay its recording at the cost of one condition per tape per
    LEMS step (a pulse per step would cost one per step).

    Args:
        length: The values one tape holds (the export's `TAPE`, 100).

    Returns:
        The `ncapTape{length}` `<ComponentType>` element, as XML text.

    Examples:
        >>> import xml.etree.ElementTree as ET
        >>> from ncap_graph.interchange.lems_types import tape_type
        >>> element = ET.fromstring(tape_type(3))
        >>> element.get("name"), [p.get("name") for p in element.iter("Parameter")]
        ('ncapTape3', ['start', 'phases', 'ticks', 'tick', 'v0', 'v1', 'v2'])
    """
    values = "".join(f'\n  <Parameter name="v{k}" dimension="none"/>' for k in range(length))
    states = "".join(f'\n    <StateVariable name="s{k}" dimension="none"/>' for k in range(length))
    starts = "".join(f'<StateAssignment variable="s{k}" value="v{k}"/>' for k in range(length))
    shifts = "".join(f'\n      <StateAssignment variable="s{k}" value="s{k + 1}"/>' for k in range(length - 1))
    due = "t .gt. tick * (ticks * phases * (start + n) + 0.5)"
    return f"""
<ComponentType name="ncapTape{length}" extends="basePointCurrent"
  description="{length} recorded values of an input from control step start on, one a step, as a current of 1 A each.">
  <Property name="weight" dimension="none" defaultValue="1"/>
  <Parameter name="start" dimension="none"/>
  <Parameter name="phases" dimension="none"/>
  <Parameter name="ticks" dimension="none"/>
  <Parameter name="tick" dimension="time"/>{values}
  <Constant name="AMP" dimension="current" value="1A"/>
  <EventPort name="in" direction="in" description="unused: jLEMS connects an input to its cell through an event port"/>
  <Dynamics>{states}
    <StateVariable name="out" dimension="none"/>
    <StateVariable name="n" dimension="none"/>
    <DerivedVariable name="i" dimension="current" exposure="i" value="weight * out * AMP"/>
    <OnStart>{starts}<StateAssignment variable="out" value="0"/><StateAssignment variable="n" value="0"/></OnStart>
    <OnEvent port="in"/>
    <OnCondition test="{due} .and. n .lt. {length} - 0.5">
      <StateAssignment variable="out" value="s0"/>{shifts}
      <StateAssignment variable="n" value="n + 1"/>
    </OnCondition>
    <OnCondition test="{due} .and. n .gt. {length} - 0.5 .and. n .lt. {length} + 0.5">
      <StateAssignment variable="out" value="0"/>
      <StateAssignment variable="n" value="n + 1"/>
    </OnCondition>
  </Dynamics>
</ComponentType>"""


# what every synapse's component type has: its weight, a current out and its presynaptic unit's output and tap in
_SYNAPSE_PORTS = """
  <Property name="weight" dimension="none" defaultValue="1"/>
  <Constant name="AMP" dimension="current" value="1A"/>
  <Exposure name="i" dimension="current"/>
  <Requirement name="output" dimension="none"/>
  <Requirement name="tap" dimension="none"/>
  <InstanceRequirement name="peer" type="baseGradedSynapse"/>"""


SYNAPSE_TYPES = f"""
<ComponentType name="ncapSilentSynapse" extends="baseGradedSynapse"
  description="The presynaptic end of a graded connection: passes on its cell's output and tap, carries no current.">
  {_SYNAPSE_PORTS}
  <Dynamics><DerivedVariable name="i" dimension="current" exposure="i" value="0 * AMP"/></Dynamics>
</ComponentType>

<ComponentType name="ncapSynapse" extends="baseGradedSynapse"
  description="A chemical synapse, graded and signed: a current of weight times its presynaptic unit's output.">{_SYNAPSE_PORTS}
  <Dynamics>
    <DerivedVariable name="pre" dimension="none" select="peer/output"/>
    <DerivedVariable name="i" dimension="current" exposure="i" value="weight * pre * AMP"/>
  </Dynamics>
</ComponentType>"""


def delayed_synapse_type(delay: int) -> str:
    """A synapse reading its presynaptic unit's value `delay` control steps ago: a history shifted at phase 0.

    Args:
        delay: The synapse's delay, in control steps (at least 1).

    Returns:
        The `ncapDelayedSynapse{delay}` `<ComponentType>` element, as XML text.

    Examples:
        >>> import xml.etree.ElementTree as ET
        >>> from ncap_graph.interchange.lems_types import delayed_synapse_type
        >>> element = ET.fromstring(delayed_synapse_type(2))
        >>> element.get("name"), [v.get("name") for v in element.iter("StateVariable")]
        ('ncapDelayedSynapse2', ['h1', 'h2', 'shifted'])
    """
    shifts = "".join(f'\n      <StateAssignment variable="h{k}" value="h{k - 1}"/>' for k in range(delay, 1, -1))
    states = "".join(f'\n    <StateVariable name="h{k}" dimension="none"/>' for k in range(1, delay + 1))
    starts = "".join(f'<StateAssignment variable="h{k}" value="0"/>' for k in range(1, delay + 1))
    return f"""
<ComponentType name="ncapDelayedSynapse{delay}" extends="baseGradedSynapse"
  description="A chemical synapse delayed by {delay} control steps: weight times its presynaptic unit's value then.">
  <Parameter name="phases" dimension="none"/>
  <Parameter name="ticks" dimension="none"/>
  <Parameter name="tick" dimension="time"/>{_SYNAPSE_PORTS}
  <Dynamics>{states}
    <StateVariable name="shifted" dimension="none"/>
    <DerivedVariable name="pre" dimension="none" select="peer/tap"/>
    <DerivedVariable name="i" dimension="current" exposure="i" value="weight * h{delay} * AMP"/>
    <OnStart>{starts}<StateAssignment variable="shifted" value="0"/></OnStart>
    <OnCondition test="t .gt. tick * (ticks * phases * (shifted + 1) + 0.5)">{shifts}
      <StateAssignment variable="h1" value="pre"/>
      <StateAssignment variable="shifted" value="shifted + 1"/>
    </OnCondition>
  </Dynamics>
</ComponentType>"""


def lems_document(body: str, comment: str = "") -> str:
    """A LEMS file of `body`, its `comment` at the top.

    Args:
        body: The elements inside `<Lems>`, as XML text.
        comment: A note for the reader, written as an XML comment (none where empty).

    Returns:
        The file's text.

    Examples:
        >>> from ncap_graph.interchange.lems_types import SYNAPSE_TYPES, lems_document
        >>> print(lems_document('<Component id="s" type="ncapSynapse"/>', "the synapses"))
        <?xml version="1.0" encoding="UTF-8"?>
        <!-- the synapses -->
        <Lems>
        <Component id="s" type="ncapSynapse"/>
        </Lems>
        <BLANKLINE>
        >>> import xml.etree.ElementTree as ET
        >>> [t.get("name") for t in ET.fromstring(lems_document(SYNAPSE_TYPES)).iter("ComponentType")]
        ['ncapSilentSynapse', 'ncapSynapse']
    """
    note = f"<!-- {comment} -->\n" if comment else ""
    return f'<?xml version="1.0" encoding="UTF-8"?>\n{note}<Lems>\n{body}\n</Lems>\n'


def component(type_: str, id_: str, **values: object) -> str:
    """One LEMS component element: `<Component id=... type=... key=value .../>`.

    Args:
        type_: Its ComponentType's name.
        id_: Its id.
        **values: Its parameters, by name (each written as `str(value)`, quoted and escaped).

    Returns:
        The element, as XML text.

    Examples:
        >>> from ncap_graph.interchange.lems_types import component
        >>> component("ncapMemorylessRelu", "cell_a", bias=0.5, phase=2)
        '<Component id="cell_a" type="ncapMemorylessRelu" bias="0.5" phase="2"/>'
    """
    attrs = "".join(f" {k}={quoteattr(str(v))}" for k, v in values.items())
    return f'<Component id={quoteattr(id_)} type={quoteattr(type_)}{attrs}/>'
