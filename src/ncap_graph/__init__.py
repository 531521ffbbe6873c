"""ncap-graph: connectome YAML -> validated circuit -> instanced graph -> batched torch network."""

from .artifact import load_artifact, save_artifact
from .compiler import Compiled, CompileOptions, compile_circuit, compile_with_options, set_weights
from .embed import EmbeddedMLP, embed_mlp
from .errors import CircuitError, CircuitWarning
from .instance import instantiate
from .loader import load_circuit, load_circuit_data, load_circuit_text
from .module import CircuitModule
from .spec import Circuit

compile = compile_circuit  # noqa: A001 - the issue's spelling: ncap_graph.compile(circuit, joints=...)

__all__ = [
    "Circuit",
    "CircuitError",
    "CircuitModule",
    "CircuitWarning",
    "CompileOptions",
    "Compiled",
    "EmbeddedMLP",
    "compile",
    "compile_circuit",
    "compile_with_options",
    "embed_mlp",
    "instantiate",
    "load_artifact",
    "load_circuit",
    "load_circuit_data",
    "load_circuit_text",
    "save_artifact",
    "set_weights",
]
