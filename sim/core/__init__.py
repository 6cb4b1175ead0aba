"""The compiled core: the whole walking step in C++17 on Pinocchio's C++ library (issue 13).

The extension :mod:`._core` (sources in ``sim/core/src``, one job per file, built by
scikit-build-core inside ``pip install``) runs many steps per call with the GIL released:
the controller of chapter 4.2 (the CPG's RK4, foot paths, leg PD plus gravity, body wrench,
the SVD or QP distribution, the support rules) and the rigid-contact integrator of 3.4 (the
exact or thesis dynamics, the unilateral active set, impacts, Coulomb sliding, touchdown
location on every terrain). The Python implementation is its reference: the tests run both
on the same configurations and compare the histories.

Modules:

- :mod:`.coverage`: which configurations the core runs (:func:`unsupported_reason`);
- :mod:`.walk`: :class:`CoreWalk`, a walk's state and parts handed to the core and back.
"""

from stickinsect.sim.core.coverage import unsupported_reason
from stickinsect.sim.core.walk import CoreWalk

__all__ = ["CoreWalk", "unsupported_reason"]
