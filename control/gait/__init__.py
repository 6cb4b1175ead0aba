"""Gait generators: the interface every generator meets, and the registry the controller picks from.

A gait generator gives each leg a period-2 phase ``theta`` (2.12): ``[0, 1)`` stance, ``[1, 2)``
swing, which the foot path (4.1) turns into a desired foot position, and its rate
``d theta/dt``, which gives the desired foot velocity. The thesis's generator, the six coupled
oscillators of chapter 2, is :class:`~stickinsect.control.gait.cpg.PatternGenerator`
(registered as ``"cpg"``); the feedback generators that read what the body senses
(:mod:`.sensed`) are Dean's and Cruse's coordination rules (:mod:`.rules`, ``"rules"``) and the
oscillators closed by reflexes (:mod:`.hybrid`, ``"hybrid"``); others (a generator for four
legs) register a factory under a new name::

    from stickinsect.control.gait import GaitGenerator, register_gait_generator

    register_gait_generator("mine", lambda config, n_legs: MyGenerator(n_legs))

and are chosen with ``ControllerConfig(gait="mine")``. The factory is
``factory(config: ControllerConfig, n_legs: int) -> GaitGenerator``.
Modules: :mod:`.interface` (the interface and the registry), :mod:`.theory` (the equations of
chapter 2), :mod:`.cpg` (the oscillators), :mod:`.analysis` (exact gait counts of the ideal
pattern and of recorded runs), :mod:`.sensed` (what the generators read), :mod:`.watchdog`
(deadlock and support checks), :mod:`.rules`, :mod:`.hybrid`.
"""

# Importing the generators registers them, the thesis's first: choices list "cpg", "hybrid", "rules".
from stickinsect.control.gait import cpg, hybrid, rules  # noqa: F401
from stickinsect.control.gait.interface import (
    GAIT_GENERATORS,
    GaitGenerator,
    GaitGeneratorFactory,
    register_gait_generator,
)

__all__ = ["GAIT_GENERATORS", "GaitGenerator", "GaitGeneratorFactory", "register_gait_generator"]
