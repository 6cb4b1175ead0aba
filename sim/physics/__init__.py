"""Contact models, integrators and the ground: the physics of the world (thesis 3.2-3.4, 5.2.2)."""
