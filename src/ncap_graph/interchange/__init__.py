"""Interchange with the neuroscience toolchain: NeuroML 2 and LEMS out (`neuroml`), NeuroML 2 in (`neuroml_read`)."""
