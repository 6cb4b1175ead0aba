"""The recording's look: leg colours, arrow scales and the ground mesh's default extent."""

from __future__ import annotations

#: Arrow length (m) of a force of one body weight, by default: 10 mm.
ARROW_LENGTH_PER_BODY_WEIGHT = 0.010
#: Push arrow length per newton (m/N), by default: 10 mm per 10 mN.
PUSH_ARROW_LENGTH_PER_NEWTON = 1.0
#: Slip arrow length per foot speed (m per m/s = s), by default: the distance slid in 20 ms
#: (10 mm at 0.5 m/s).
SLIP_ARROW_SECONDS = 0.02
#: Default rectangle (m) and grid spacing (m) of the ground mesh: a 10 s walk at r = 1
#: covers about 0.25 m forward from x = 0.
GROUND_X_RANGE = (-0.05, 0.40)
GROUND_Y_RANGE = (-0.06, 0.06)
GROUND_RESOLUTION = 0.002
#: Leg colours (RGB), in leg order L1, L2, L3, R1, R2, R3; more legs cycle.
LEG_COLOURS = (
    (230, 80, 60),
    (240, 170, 40),
    (200, 200, 60),
    (60, 130, 230),
    (60, 200, 200),
    (150, 90, 220),
)
ACTUAL_COLOUR = (30, 120, 220)
#: Axes, ticks and their labels drawn in the phase planes.
AXIS_COLOUR = (90, 90, 90)
#: Half-width (mm) of each phase plane's axes and view, and its tick spacing (mm): a stroke of
#: the thesis's walks spans about +-6 mm of forward foot position.
PHASE_PLANE_EXTENT = 8.0
PHASE_PLANE_TICK = 2.0
DESIRED_COLOUR = (150, 150, 150)
SLIP_COLOUR = (255, 0, 200)
PUSH_COLOUR = (255, 120, 0)
#: Ground mesh colours at its lowest and highest vertex (linear in between): pale, so that the
#: dark insect stands out on it (the URDF's olive links on a grey-green ground did not).
GROUND_LOW_COLOUR = (215, 215, 205)
GROUND_HIGH_COLOUR = (225, 200, 150)
#: The insect's links in the 3D view, drawn solid (the URDF loader's cylinders are wireframes):
#: the body dark brown, each leg in its colour (:func:`insect_leg_colour`).
BODY_COLOUR = (70, 45, 25)
#: How far a leg's links are darkened from its colour, so that every leg stands out on the
#: pale ground (a contrast ratio of at least 3, as WCAG asks of graphics).
LEG_LINK_DARKENING = 0.45
#: The 3D view's opening eye: it orbits ``EYE_LOOK_TARGET`` (m, world, near the standing body at
#: the start) from ``EYE_POSITION`` (m, world: behind, to the right and above), about 0.1 m away,
#: so the 72 mm body fills about half of the view; the eye then tracks the body.
EYE_LOOK_TARGET = (0.0, 0.0, 0.008)
EYE_POSITION = (-0.05, -0.075, 0.045)
#: Gait diagram states: ground contact and the gait generator's stance, combined. A foot on the
#: ground in stance or in the air in swing is the normal case; the other two show a lift-off or
#: touchdown the generator's phase does not match (a block, a late touchdown, a search).
GAIT_STATES = ("stance", "swing", "held", "reaching")
#: Their colours (RGBA): stance in the leg's colour (see :func:`gait_state_colours`), swing pale.
SWING_COLOUR = (235, 235, 235)
HELD_COLOUR = (40, 40, 40)
REACHING_COLOUR = (255, 0, 200)
BLOCK_COLOUR = (200, 30, 30)


def leg_colour(k: int) -> tuple[int, int, int]:
    """Colour of leg ``k`` (cycling for more than six legs)."""
    return LEG_COLOURS[k % len(LEG_COLOURS)]


def gait_state_colours(k: int) -> list[tuple[int, int, int]]:
    """Colours of :data:`GAIT_STATES` in leg ``k``'s lane of the gait diagram."""
    return [leg_colour(k), SWING_COLOUR, HELD_COLOUR, REACHING_COLOUR]


def insect_leg_colour(k: int) -> tuple[int, int, int]:
    """Colour of leg ``k``'s links in the 3D view: its colour, darkened by :data:`LEG_LINK_DARKENING`."""
    red, green, blue = (int(c * (1.0 - LEG_LINK_DARKENING)) for c in leg_colour(k))
    return red, green, blue


def lighter(colour: tuple[int, int, int], amount: float = 0.55) -> tuple[int, int, int]:
    """``colour`` moved ``amount`` of the way to white."""
    red, green, blue = (int(c + (255 - c) * amount) for c in colour)
    return red, green, blue
