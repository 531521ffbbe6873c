"""The circuit language: the typed spec of a circuit file, reading YAML with located errors."""
