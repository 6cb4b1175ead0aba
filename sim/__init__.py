"""The world: ground contact, integrators, the run loop, recording, CLI and benchmarks."""
