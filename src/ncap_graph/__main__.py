"""`python -m ncap_graph` runs ncap-compile."""

from .cli import ncap_compile

ncap_compile()
