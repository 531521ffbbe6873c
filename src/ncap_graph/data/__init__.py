"""Published wiring in and circuits out: dataset readers, the importer that writes circuit YAML, graph export."""
