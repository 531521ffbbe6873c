"""rl: swimmer environments, learning algorithms and the trainer, built on compiled ncap_graph circuits.

It uses ncap_graph only through the compiled module, the artifact and the instanced graph.
"""
