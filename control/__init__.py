"""The nervous system: pattern generator, foot paths, leg and body control, force distribution."""
