"""Learning algorithms over one protocol (`base`).

CMA-ES and ES (`evolution`, rolled out by `population`), PPO (`ppo`), DDPG and D4PG (`ddpg`).
"""
