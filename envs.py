"""``stickinsect.envs``: the Gymnasium front door. Importing it registers ``StickInsect-v0``::

    import gymnasium as gym
    import stickinsect.envs

    env = gym.make("StickInsect-v0")
    envs = gym.make_vec("StickInsect-v0", num_envs=8, vectorization_mode="vector_entry_point")

The implementation is :mod:`stickinsect.sim.envs`; docs/envs.md describes the action, the
observation and the reward.
"""

from __future__ import annotations

from stickinsect.sim.envs import ENV_ID, EnvConfig, StickInsectEnv, StickInsectVectorEnv

__all__ = ["ENV_ID", "EnvConfig", "StickInsectEnv", "StickInsectVectorEnv"]
