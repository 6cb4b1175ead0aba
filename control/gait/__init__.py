"""Gait generators: the interface every generator meets, and the registry the controller picks from.

A gait generator gives each leg a period-2 phase ``theta`` (2.12): ``[0, 1)`` stance, ``[1, 2)``
swing, which the foot path (4.1) turns into a desired foot position, and its rate
``d theta/dt``, which gives the desired foot velocity. The thesis's generator, the six coupled
oscillators of chapter 2, is :class:`~stickinsect.control.gait.cpg.PatternGenerator`
(registered as ``"cpg"``); others (feedback generators that read what the body senses, a
generator for four legs) register a factory under a new name::

    from stickinsect.control.gait import GaitGenerator, register_gait_generator

    register_gait_generator("mine", lambda config, n_legs: MyGenerator(n_legs))

and are chosen with ``ControllerConfig(gait="mine")``. The factory is
``factory(config: Any, n_legs: int) -> GaitGenerator``.
Modules: :mod:`.theory` (the equations of chapter 2), :mod:`.cpg` (the oscillators),
:mod:`.analysis` (exact gait counts of the ideal pattern and of recorded runs).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

from stickinsect.insect.errors import InvalidInputError

__all__ = ["GAIT_GENERATORS", "GaitGenerator", "GaitGeneratorFactory", "register_gait_generator"]


class GaitGenerator(ABC):
    """What the walking controller needs from a gait generator.

    The contract:

    * :attr:`phases`, shape ``(n_legs,)``: period-2 phases ``theta`` in ``[0, 2)`` (2.12);
      a leg is in stance while ``theta < 1``. The foot path (4.1) depends on ``theta`` alone.
    * :attr:`rates`, shape ``(n_legs,)``: ``d theta/dt`` (1/s) at the current state.
    * :attr:`in_stance`, shape ``(n_legs,)`` bool: ``phases < 1``.
    * :meth:`step` advances the state by ``dt`` seconds. ``sensed`` is what the body senses
      (an object or mapping, e.g. contact flags); a generator may ignore it (the CPG does),
      a feedback generator reads it.
    * :meth:`set_speed` changes the speed ratio ``r = t_swing / t_stance`` without moving the
      phases (so the desired feet do not jump).
    * :meth:`reset` sets the phases (the generator's own default when None) and its clock to 0.
    * :meth:`signals` names per-leg quantities of its own to record (default: none).

    The controller calls :meth:`phases_and_rates` once per step, then :meth:`step`; a
    generator may reuse in :meth:`step` what it computed there (the CPG reuses its RK4
    first stage). :meth:`steady_phases` and :meth:`configure` have defaults.
    """

    @property
    @abstractmethod
    def n_legs(self) -> int:
        """Number of legs driven."""

    @property
    @abstractmethod
    def phases(self) -> np.ndarray:
        """Period-2 phases theta (2.12) in [0, 2), shape (n_legs,)."""

    @property
    @abstractmethod
    def rates(self) -> np.ndarray:
        """d theta/dt (1/s), shape (n_legs,)."""

    @property
    def in_stance(self) -> np.ndarray:
        """True where a leg is in stance (theta < 1), shape (n_legs,)."""
        return self.phases < 1.0

    @abstractmethod
    def step(self, dt: float, sensed: Any = None) -> None:
        """Advance by ``dt`` seconds (> 0); ``sensed``: what the body senses, or None."""

    @abstractmethod
    def set_speed(self, r: float) -> None:
        """Set the speed ratio r = t_swing / t_stance in (0, 1]; the phases stay."""

    @abstractmethod
    def reset(self, phases: npt.ArrayLike | None = None) -> None:
        """Set the period-2 phases (None: the generator's default) and the clock to 0."""

    def phases_and_rates(self, nominal: bool = False) -> tuple[list[float], list[float]]:
        """The phases and their rates as plain float lists, for the controller's hot path.

        ``nominal=True`` asks for the generator's uncoupled, feedback-free rates (for the
        CPG, (2.12) alone); a generator without such a notion returns :attr:`rates`.
        The next :meth:`step` may reuse what this call computed.
        """
        return self.phases.tolist(), self.rates.tolist()

    def steady_phases(self, cycle_fraction: np.ndarray) -> np.ndarray | None:
        """Phases of the generator's steady pattern at cycle fractions ``s`` in [0, 1),
        shape ``(len(s), n_legs)``, or None if it has none (then a walk starts from
        :meth:`reset`'s default)."""
        return None

    def signals(self) -> dict[str, np.ndarray]:
        """Per-leg quantities of the generator's own state worth recording, name -> shape ``(n_legs,)``.

        For example a coordination-rule generator's posterior-extreme-position shifts (m) or a
        feedback generator's 0/1 stumble flags. The recorder plots each under the generator's
        name; the default, a generator with nothing of its own to show, has none.
        """
        return {}

    def configure(self, config: Any) -> None:
        """Take changed settings of a running walk (a ``ControllerConfig``); phases stay.

        The default applies ``config.r`` through :meth:`set_speed`.
        """
        self.set_speed(config.r)


#: ``factory(config: Any, n_legs: int) -> GaitGenerator``.
GaitGeneratorFactory = Callable[[Any, int], GaitGenerator]

#: The gait generators ``ControllerConfig.gait`` can name: name -> factory.
GAIT_GENERATORS: dict[str, GaitGeneratorFactory] = {}


def register_gait_generator(name: str, factory: GaitGeneratorFactory) -> None:
    """Make ``factory`` available as ``ControllerConfig(gait=name)``.

    Raises
    ------
    InvalidInputError
        If ``name`` is not a non-empty string or ``factory`` is not callable.
    """
    if not isinstance(name, str) or not name:
        raise InvalidInputError(f"a gait generator's name must be a non-empty string, got {name!r}")
    if not callable(factory):
        raise InvalidInputError(f"the factory of gait generator {name!r} must be callable, got {factory!r}")
    GAIT_GENERATORS[name] = factory


# Register the thesis's generator (its module imports the names above).
from stickinsect.control.gait import cpg as _cpg  # noqa: E402,F401  imported to register; cpg imports the names above
