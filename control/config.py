"""The walking controller's configuration: every gain and choice of chapter 4.2, each
declared once with its unit, range, choices and help (:mod:`stickinsect.schema`).

``docs/control.md`` gives the reasons for the defaults. :meth:`ControllerConfig.thesis`
is the thesis's literal reading (body mass and inertia, weight feed-forward, gravity
compensation in swing only).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace
from typing import Any

from stickinsect.control.body import FEEDFORWARD_MODES, INERTIA_MODES, MASS_MODES, BodyGains
from stickinsect.control.footpath import DEFAULT_LIFT_HEIGHT, DEFAULT_STRIDE_LENGTH
from stickinsect.control.forces import DISTRIBUTORS
from stickinsect.control.forces.qp import QP_BACKENDS, QPSettings
from stickinsect.control.forces.svd import SVD_DROPS
from stickinsect.control.forces.wrench import DEFAULT_LENGTH_SCALE
from stickinsect.control.gait import GAIT_GENERATORS
from stickinsect.control.legs import GRAVITY_COMPENSATION_MODES
from stickinsect.errors import UnknownFieldError
from stickinsect.insect.parameters import DEFAULT_PARAMETERS
from stickinsect.schema import setting, validate

#: The stick insect's leg reach (m): coxa + femur + tibia, 1.7 + 12.3 + 11.6 = 25.6 mm
#: (Table 3.1): no foot gets farther than this from its attachment point. The foot path's
#: lengths are bounded by it: a stance stroke is a chord of the circle the foot can reach
#: around its attachment (at most 2 x 25.6 = 51.2 mm), a lift or a reach below the
#: stance line at most 25.6 mm.
LEG_REACH = DEFAULT_PARAMETERS.coxa.length + DEFAULT_PARAMETERS.femur.length + DEFAULT_PARAMETERS.tibia.length

#: How much stiffer than the defaults a gain may be: the finest time step (1e-6 s,
#: ``sim.config.MIN_DT``) is this many times the default's (1e-4 s). The default leg PD has
#: omega dt = 0.045 at 1e-4 s in its lightest direction (450 rad/s, ``docs/control.md``);
#: a K_p up to GAIN_SCALE^2 times the default and a K_d up to GAIN_SCALE times it (K_i up
#: to GAIN_SCALE^3) keep the same omega dt and damping rate x dt at the finest step, which
#: explicit and semi-implicit Euler need below 2. Stiffer gains no step in range integrates.
GAIN_SCALE = 100.0


def _gain(default: float, order: int, help: str) -> Any:
    """A feedback gain field in 1/s^order: at least 0, at most ``default * GAIN_SCALE**order``."""
    unit = "1/s" if order == 1 else f"1/s^{order}"
    return setting(default, unit=unit, minimum=0.0, maximum=default * GAIN_SCALE**order, help=help)


#: The largest lengths of the robots this toolkit loads (m): ANYmal's legs are about
#: 0.6 m long; the stick insect's own lengths are bounded by its reach (LEG_REACH).
MAX_ROBOT_LENGTH = 1.0

#: Which feet carry the body (4.7): "stance", on the ground and in the generator's stance
#: phase; "contact", every foot on the ground (the thesis's 4.2.3 literally); "stable",
#: the stance feet plus the lifting ones while the stance feet alone are near tipping.
SUPPORT_LEGS = ("stance", "contact", "stable")
#: Where the oscillators start (see ControllerConfig.phase_start).
PHASE_STARTS = ("steady", "generator")
#: Swing paths (control.footpath.FootPath.touchdown_slope): the thesis's (4.1), or with
#: the foot's speed over the ground matched to zero at touchdown.
SWING_PROFILES = ("thesis", "matched")
#: What the body height H_B is measured from: z = 0 (the thesis's flat ground) or the
#: mean height of the supporting feet (uneven ground).
HEIGHT_REFERENCES = ("world", "feet")
#: Which phase rate drives the foot velocity: the generator's (2.12 plus coupling) or (2.12) alone.
PHASE_RATES = ("cpg", "nominal")


@dataclass(frozen=True)
class ControllerConfig:
    """Every parameter of the walking controller (SI units); each field's help says what
    it is (``stickinsect run --help`` prints them).

    The pattern generator is chapter 2's, the foot path (4.1), the leg control
    (4.2-4.4), the body control (4.9, 4.10) and the force distribution (4.7).
    ``phase_start="steady"`` starts the oscillators on the steady pattern (phi = phi_d),
    at the point of its cycle whose desired feet lie nearest the thesis's initial feet,
    so a walk starts without the CPG's own convergence transient, in which neighbouring
    legs can swing together. ``support_legs="contact"`` loads a leg whose swing began
    while its foot is down, so (with unilateral contact) it can only lift once its own
    PD pull beats that share of the weight; ``"stable"`` does so only while the stance
    feet's support polygon leaves the centre of mass less than ``support_margin`` inside
    it (``control.stability``).
    """

    # Gait generator (chapter 2)
    gait: str = setting(
        "cpg",
        choices=lambda: tuple(GAIT_GENERATORS),
        help="gait generator (control.gait registry): cpg, the coupled oscillators of chapter 2; "
        "rules, Dean's and Cruse's coordination rules; hybrid, the oscillators with reflexes",
    )
    r: float = setting(
        1.0 / 3.0, minimum=0.0, maximum=1.0, exclusive_minimum=True, help="speed ratio r = t_swing / t_stance (2.9)"
    )
    t_swing: float = setting(
        0.25,
        unit="s",
        minimum=0.0,
        maximum=10.0,
        exclusive_minimum=True,
        help="swing duration t_swing (2.12); at most 10 s, 40 times the insect's",
    )
    cpg_gain: float | None = setting(
        None,
        kind=float,
        unit="1/s",
        minimum=0.0,
        maximum=50.0,
        exclusive_minimum=True,
        help="coupling gain g_ij of (2.2), all equal; None: 0.25 r / t_swing; at most "
        "50 1/s: three couplings at the coarsest dt (1e-2 s) give 3 g dt = 1.5, "
        "inside RK4's stability bound 2.78",
    )
    cpg_sigma_max: float | None = setting(
        None,
        kind=float,
        minimum=0.0,
        maximum=1.0,
        exclusive_minimum=True,
        help="sigma_max of the coupling function (2.8); None: (1 + r) / 4; at most 1, half the phases' period 2",
    )
    # Feedback gait generators (control.gait.rules, control.gait.hybrid; docs/coordination.md)
    rules_rule1: float = setting(
        0.5,
        minimum=0.0,
        maximum=1.0,
        help="rules: rule 1's posterior PEP shift while the posterior (or, scaled, contralateral) "
        "leg swings, fraction of L (form: Cruse 1990, Dean 1991 I; value: this project's)",
    )
    rules_rule1_backward: float = setting(
        0.5,
        minimum=0.0,
        maximum=1.0,
        help="rules: rule 1 also from the anterior on the posterior leg, relative to "
        "rules_rule1 (Walknet's front-to-middle, middle-to-hind rule 1, "
        "Schilling et al. 2013; value: this project's)",
    )
    rules_rule1_stance: float = setting(
        0.25,
        minimum=0.0,
        maximum=1.0,
        help="rules: rule 1 also acts in the sender's early stance, this fraction of the nominal stance "
        "time t_swing / r after its touchdown (Walknet's ratio 0.25, Schilling et al. 2013)",
    )
    rules_rule2: float = setting(
        0.2,
        minimum=0.0,
        maximum=1.0,
        help="rules: rule 2's anterior PEP shift at the posterior leg's touchdown, fraction of L "
        "(form: Dean 1991 I, Schilling et al. 2013; value: this project's)",
    )
    rules_rule2_range: float = setting(
        0.25,
        minimum=0.0,
        maximum=1.0,
        exclusive_minimum=True,
        help="rules: the sender's stroke after touchdown over which rule 2 fades to 0, "
        "fraction of L (this project's choice)",
    )
    rules_rule3: float = setting(
        0.2,
        minimum=0.0,
        maximum=1.0,
        help="rules: rule 3's largest anterior PEP shift as the anterior leg nears its PEP, "
        "fraction of L (form: Cruse 1990, Dean 1991 I; value: this project's)",
    )
    rules_rule3_start: float = setting(
        0.5,
        minimum=0.0,
        maximum=1.0,
        help="rules: the anterior leg's stance progress from which rule 3 acts "
        "(Walknet's position threshold, Schilling et al. 2013; value: this project's)",
    )
    rules_contralateral: float = setting(
        0.5,
        minimum=0.0,
        maximum=1.0,
        help="rules: contralateral rules' strength relative to the ipsilateral "
        "(weaker: Dean 1991 II; value: this project's)",
    )
    rules_min_stroke: float = setting(
        0.25,
        minimum=0.0,
        maximum=1.0,
        exclusive_minimum=True,
        help="rules: shortest stance, fraction of L: no PEP comes nearer the AEP "
        "(Walknet's minimum swing distance; value: this project's)",
    )
    rules_max_posterior: float = setting(
        0.5,
        minimum=0.0,
        maximum=1.0,
        help="rules: the farthest a PEP moves back of -L/2, fraction of L (the legs' workspace: a leg that rule 1 "
        "keeps down waits there and every stance, hence the body, with it; this project's choice)",
    )
    rules_touchdown_phase: float = setting(
        1.5,
        minimum=1.0,
        maximum=2.0,
        help="rules: ground contact ends a swing from this phase on (earlier: the foot "
        "leaving the ground or an obstacle)",
    )
    hybrid_gate_margin: float = setting(
        1e-3,
        unit="m",
        minimum=-LEG_REACH,
        maximum=LEG_REACH,
        help="hybrid: a leg lifts only if the CoM stays this far inside the other "
        "carrying feet's support polygon (and >= 3 carry)",
    )
    hybrid_stumble_lift: float = setting(
        2e-3, unit="m", minimum=0.0, maximum=LEG_REACH, help="hybrid: extra lift per stumble of an obstructed swing"
    )
    hybrid_stumble_max_lift: float = setting(
        6e-3, unit="m", minimum=0.0, maximum=LEG_REACH, help="hybrid: the stumbles' largest extra lift"
    )
    hybrid_stumble_retreat: float = setting(
        0.2, minimum=0.0, maximum=1.0, help="hybrid: a stumble sets the swing back by this fraction (the retry)"
    )
    gait_search_speed: float = setting(
        16e-3,
        unit="m/s",
        minimum=0.0,
        maximum=1.0,
        help="rules, hybrid: speed at which a foot with no ground at its swing's end "
        "reaches down (hybrid: and forward; 0: no search; at most 1 m/s, 60 times the walk)",
    )
    gait_search_depth: float = setting(
        6e-3,
        unit="m",
        minimum=0.0,
        maximum=LEG_REACH,
        help="rules, hybrid: how far below the stance line a search reaches",
    )
    gait_search_reach: float = setting(
        3e-3, unit="m", minimum=0.0, maximum=LEG_REACH, help="hybrid: how far forward of the AEP a search reaches"
    )
    gait_deadlock_cycles: float = setting(
        1.0,
        minimum=0.0,
        maximum=100.0,
        exclusive_minimum=True,
        help="rules, hybrid: the run fails (gait deadlock) when no leg swings for this "
        "many nominal cycles t_swing (1 + 1/r); at most 100, a bounded wait",
    )
    gait_support_time: float = setting(
        0.1,
        unit="s",
        minimum=0.0,
        maximum=10.0,
        exclusive_minimum=True,
        help="rules, hybrid: the run fails (lost support) when fewer than three feet "
        "carry the body for longer than this (at most 10 s)",
    )
    phase_rate: str = setting(
        "cpg", choices=PHASE_RATES, help="foot velocity from the generator's phase rate (cpg) or (2.12) alone (nominal)"
    )
    phase_start: str = setting(
        "steady",
        choices=PHASE_STARTS,
        help="start the oscillators on the steady pattern nearest the initial feet, "
        "or at the generator's default phases",
    )
    # Foot path (4.1)
    stride_length: float = setting(
        DEFAULT_STRIDE_LENGTH,
        unit="m",
        minimum=0.0,
        maximum=2.0 * LEG_REACH,
        help="stride length L (4.1); at most the diameter of a leg's reach, 2 x (coxa + femur + tibia) = 2 x 25.6 mm",
    )
    lift_height: float = setting(
        DEFAULT_LIFT_HEIGHT,
        unit="m",
        minimum=0.0,
        maximum=LEG_REACH,
        help="swing lift height H (4.1); at most a leg's reach, coxa + femur + tibia = 25.6 mm",
    )
    stance_width: float | None = setting(
        None,
        kind=float,
        unit="m",
        minimum=0.0,
        maximum=MAX_ROBOT_LENGTH,
        exclusive_minimum=True,
        help="lateral foot distance W (4.1); None: the insect's (14 mm); at most 1 m",
    )
    body_height: float | None = setting(
        None,
        kind=float,
        unit="m",
        minimum=0.0,
        maximum=MAX_ROBOT_LENGTH,
        exclusive_minimum=True,
        help="desired body height H_B (4.1, 4.8); None: the insect's (8 mm); at most 1 m",
    )
    swing_profile: str = setting(
        "thesis", choices=SWING_PROFILES, help="swing path: the thesis's (4.1), or matched to land the foot at rest"
    )
    touchdown_depth: float = setting(
        3e-5,
        unit="m",
        minimum=0.0,
        maximum=LEG_REACH,
        help="the swing ends this far below the stance line (reach for the ground: 30 um lands the feet "
        "that would hover micrometres above it, docs/beyond.md; the thesis: 0); at most a leg's reach, 25.6 mm",
    )
    stroke_shift: tuple[float, float, float] = setting(
        (0.0, -2.5e-3, -5.5e-3),
        unit="m",
        minimum=-LEG_REACH,
        maximum=LEG_REACH,
        help="forward moves of the front, middle and hind legs' strokes (4.1) on a six-legged robot "
        "(others keep them centred): each tripod's triangle then holds the centre of mass with every "
        "foot loaded through its stance at r = 1 (docs/beyond.md); the thesis: 0, 0, 0",
    )
    # Leg control (4.2-4.4)
    leg_kp: float = _gain(1.0e4, 2, help="leg PD proportional gain K_p (4.2)")
    leg_kd: float = _gain(100.0, 1, help="leg PD derivative gain K_d (4.2)")
    leg_gravity_compensation: str = setting(
        "always",
        choices=GRAVITY_COMPENSATION_MODES,
        help="when G_l(q) is added to a leg's torque (4.3; the thesis's: swing)",
    )
    # Body control (4.9, 4.10)
    body_height_reference: str = setting(
        "world", choices=HEIGHT_REFERENCES, help="H_B above z = 0 (world) or above the supporting feet (feet)"
    )
    height_kp: float = _gain(400.0, 2, help="body height gain K_p (4.9)")
    height_kd: float = _gain(40.0, 1, help="body height gain K_d (4.9)")
    height_ki: float = _gain(2000.0, 3, help="body height integral gain K_i (4.9)")
    height_integral_limit: float = setting(
        2.5e-3,
        unit="m s",
        minimum=0.0,
        maximum=MAX_ROBOT_LENGTH,
        help="bound of the height error's integral; at most 1 m s",
    )
    attitude_kp: float = _gain(400.0, 2, help="body attitude gain K_p (4.10)")
    attitude_kd: float = _gain(40.0, 1, help="body attitude gain K_d (4.10)")
    body_feedforward: str = setting(
        "model",
        choices=FEEDFORWARD_MODES,
        help="the weight term of (4.9): the model's gravity (model) or m_B g (thesis)",
    )
    body_mass_model: str = setting(
        "total", choices=MASS_MODES, help="the mass m_B of (4.9): the whole insect's (total) or the body's (body)"
    )
    body_inertia_model: str = setting(
        "composite",
        choices=INERTIA_MODES,
        help="the inertia I_cB of (4.10): the composite one (composite) or the body's",
    )
    # Force distribution (4.7)
    method: str = setting(
        "svd",
        choices=lambda: tuple(DISTRIBUTORS),
        help="ground-force distribution (4.7, control.forces registry): the thesis's svd, or qp",
    )
    svd_drop: str = setting(
        "most_negative",
        choices=SVD_DROPS,
        help="which feet with a negative normal force the SVD drops before solving again",
    )
    length_scale: float = setting(
        DEFAULT_LENGTH_SCALE,
        unit="m",
        minimum=0.0,
        maximum=1.0,
        exclusive_minimum=True,
        help="torque rows of (4.7) are divided by this length (1.0, the largest: the literal pseudo-inverse)",
    )
    qp_friction: float | None = setting(
        None,
        kind=float,
        minimum=0.0,
        maximum=100.0,
        help="the QP's friction pyramid coefficient; None: the ground's friction; at most 100",
    )
    max_normal_force: float | None = setting(
        None,
        kind=float,
        unit="N",
        minimum=0.0,
        maximum=1.0e4,
        exclusive_minimum=True,
        help="the QP's bound on each normal force; None: none; at most 10 kN (ANYmal weighs 0.3 kN)",
    )
    qp_wrench_weights: tuple[float, float, float, float, float, float] = setting(
        (1.0, 1.0, 1.0, 1.0, 1.0, 1.0),
        minimum=0.0,
        maximum=1.0e6,
        help="the QP's weights of the wrench error (force xyz, torque xyz); at most 1e6, within OSQP's scaling",
    )
    qp_force_regularisation: float = setting(
        1e-5, minimum=0.0, maximum=1.0e6, help="the QP's weight of the forces' squared norm; at most 1e6"
    )
    qp_backend: str = setting("osqp", choices=QP_BACKENDS, help="OSQP set up once (osqp), or through qpsolvers")
    fallback_to_svd: bool = setting(False, help="on a solver failure use the SVD's answer (counted) instead of failing")
    support_legs: str = setting(
        "stance", choices=SUPPORT_LEGS, help="which feet carry the body: stance, contact (4.2.3 literally) or stable"
    )
    support_margin: float = setting(
        2e-3,
        unit="m",
        minimum=-LEG_REACH,
        maximum=LEG_REACH,
        help="with support_legs=stable: the CoM margin below which lifting feet still carry; "
        "within a leg's reach, 25.6 mm",
    )

    def __post_init__(self) -> None:
        validate(self)
        # The sub-objects validate the rest when the controller builds them.
        self.body_gains()
        self.qp_settings(None)

    @classmethod
    def thesis(cls, **changes: Any) -> ControllerConfig:
        """The thesis's literal reading of 4.2: m_B and I_cB of the body alone, the weight
        term of (4.9) as feed-forward, leg gravity compensation in swing only (4.3), strokes
        centred on the attachment points and swings ending on the stance line (4.1)."""
        base: dict[str, Any] = dict(
            body_feedforward="thesis",
            body_mass_model="body",
            body_inertia_model="body",
            leg_gravity_compensation="swing",
            stroke_shift=(0.0, 0.0, 0.0),
            touchdown_depth=0.0,
        )
        base.update(changes)
        return cls(**base)

    def with_changes(self, **changes: Any) -> ControllerConfig:
        """A copy with some fields replaced.

        Raises
        ------
        UnknownFieldError
            A name of no field, with the closest names.
        """
        known = {f.name for f in fields(self)}
        for name in changes:
            if name not in known:
                raise UnknownFieldError("ControllerConfig", name, known)
        return replace(self, **changes)

    def to_dict(self) -> dict:
        """``dataclasses.asdict(self)``: plain, JSON-serialisable values."""
        data = asdict(self)
        data["qp_wrench_weights"] = list(self.qp_wrench_weights)
        data["stroke_shift"] = list(self.stroke_shift)
        return data

    def body_gains(self) -> BodyGains:
        """The body controller's gains (4.9, 4.10) from this configuration's ``height_*`` and ``attitude_*`` fields."""
        return BodyGains(
            kp_height=self.height_kp,
            kd_height=self.height_kd,
            ki_height=self.height_ki,
            kp_attitude=self.attitude_kp,
            kd_attitude=self.attitude_kd,
            integral_limit=self.height_integral_limit,
        )

    def qp_settings(self, force_scale: float | None) -> QPSettings:
        """The force-distribution QP of this configuration, forces in units of ``force_scale`` (N; None: newtons)."""
        return QPSettings(
            mu=self.qp_friction,
            max_normal_force=self.max_normal_force,
            wrench_weights=self.qp_wrench_weights,
            force_regularisation=self.qp_force_regularisation,
            length_scale=self.length_scale,
            force_scale=force_scale,
            backend=self.qp_backend,
        )
