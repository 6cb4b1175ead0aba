"""Experiments built on the run loop: the thesis's walks, speed sweeps, push tests, dynamics comparisons."""
