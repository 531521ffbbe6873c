"""Circuit drawings: a backend-free diagram of the instanced graph, rendered by graphviz or matplotlib."""
