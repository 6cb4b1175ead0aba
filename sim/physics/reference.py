"""Pinocchio's own contact models at the feet: the reference the exact dynamics is checked
and timed against (``pinocchio.constraintDynamics``, ``pinocchio.impulseDynamics``)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pinocchio as pin

from stickinsect.insect.robot import LeggedRobot


def pinocchio_contacts(robot: LeggedRobot, mask: np.ndarray) -> tuple[list[Any], list[Any]]:
    """(models, datas) of Pinocchio 3D point contacts at the feet in ``mask``, world-aligned,
    with zero Baumgarte gains: the reference that the ``exact`` dynamics is checked and timed against
    (``pinocchio.constraintDynamics``, ``pinocchio.impulseDynamics``)."""
    model = robot.model
    models = pin.StdVec_RigidConstraintModel()
    for k in np.flatnonzero(mask):
        frame = model.frames[robot.foot_frame_ids[k]]
        models.append(
            pin.RigidConstraintModel(
                pin.ContactType.CONTACT_3D,
                model,
                frame.parentJoint,
                frame.placement,
                pin.ReferenceFrame.LOCAL_WORLD_ALIGNED,
            )
        )
    datas = pin.StdVec_RigidConstraintData()
    for contact_model in models:
        datas.append(contact_model.createData())
    return models, datas
