"""ncap-graph: connectome YAML -> validated circuit -> instanced graph -> batched torch network."""

from .compiler.artifact import load_artifact, save_artifact
from .compiler.embed import EmbeddedMLP, embed_mlp
from .compiler.instance import instantiate
from .compiler.module import CircuitModule
from .compiler.pipeline import Compiled, CompileOptions, compile_circuit, compile_with_options, set_weights
from .language.errors import CircuitError, CircuitWarning
from .language.loader import load_circuit, load_circuit_data, load_circuit_text
from .language.spec import Circuit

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
