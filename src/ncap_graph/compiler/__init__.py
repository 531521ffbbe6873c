"""The compiler.

A spec instanced for a body, planned as layers and index maps, built as a torch module (or a numpy population), embedded in an
MLP, stored as an artifact.
"""
