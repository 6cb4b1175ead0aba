"""Dean's and Cruse's coordination rules as a gait generator (control/gait/rules.py)."""

from __future__ import annotations

import numpy as np
import pytest

from gait_senses import FOOT_LOAD, LOAD_THRESHOLD, ROBOT, constructed
from stickinsect.control import ControllerConfig
from stickinsect.control.footpath import FootPath
from stickinsect.control.gait import GAIT_GENERATORS
from stickinsect.control.gait.rules import CoordinationRules, RuleWeights, rules_from_config
from stickinsect.errors import InvalidInputError, NonFiniteError

L = 12e-3
W = RuleWeights()
PATH = FootPath.from_robot(ROBOT)
# Stance feet where no rule fires: a quarter stroke after the nominal AEP (rule 2 has faded,
# rule 3 has not begun).
QUIET = 0.25 * L


def _rules(phases) -> CoordinationRules:
    rules = CoordinationRules(r=1 / 3, t_swing=0.25, stride_length=L)
    rules.reset(phases)
    return rules


def _desired(rules):
    theta, rates = rules.phases_and_rates()
    return PATH.desired(theta, rates, rules.path_offsets())


def test_registered_from_the_schema():
    config = ControllerConfig(gait="rules", rules_rule1=0.2, r=0.5)
    rules = GAIT_GENERATORS["rules"](config, 6)
    assert isinstance(rules, CoordinationRules) and rules.weights.rule1 == 0.2 and rules.senses
    assert rules.speed == pytest.approx(config.stride_length * 0.5 / config.t_swing)
    with pytest.raises(InvalidInputError):
        rules_from_config(config, 4)


def test_rule1_a_swinging_leg_shifts_its_neighbours_peps_back_most_in_front_weaker_across_and_behind():
    rules = _rules([0.3, 1.3, 0.3, 0.3, 0.3, 0.3])  # L2 swings
    shifts = rules.pep_shifts(constructed(np.full(6, QUIET)))
    expected = np.zeros(6)
    expected[0] = -W.rule1 * L  # L1, ipsilateral anterior of L2
    expected[4] = -W.contralateral * W.rule1 * L  # R2, its contralateral partner
    expected[2] = -W.rule1_backward * W.rule1 * L  # L3, behind it (Walknet's backward rule 1)
    assert np.allclose(shifts[0], expected, rtol=0, atol=1e-15)
    assert not shifts[1:].any() and 0 < W.contralateral < 1 and 0 < W.rule1_backward < 1


def test_rule2_a_posterior_touchdown_shifts_the_anterior_pep_forward_fading_over_the_stroke():
    rules = _rules(np.full(6, 0.3))
    for fraction in (0.0, 0.5, 1.0):
        stroke = np.full(6, QUIET)
        stroke[2] = 0.5 * L - fraction * W.rule2_range * L  # L3: this far past its touchdown at the AEP
        shifts = rules.pep_shifts(constructed(stroke))
        size = W.rule2 * L * (1.0 - fraction)
        expected = np.zeros(6)
        expected[1] = size  # L2, ipsilateral anterior
        expected[5] = W.contralateral * size  # R3, contralateral
        assert np.allclose(shifts[1], expected, rtol=0, atol=1e-15)
        assert not shifts[0].any()


def test_rule3_an_anterior_leg_late_in_stance_shifts_the_posterior_pep_forward():
    rules = _rules(np.full(6, 0.3))
    for progress, share in ((W.rule3_start, 0.0), (0.5 * (1 + W.rule3_start), 0.5), (1.0, 1.0)):
        stroke = np.full(6, QUIET)
        stroke[3] = 0.5 * L - progress * L  # R1 this far through its nominal stroke
        shifts = rules.pep_shifts(constructed(stroke))
        expected = np.zeros(6)
        expected[4] = W.rule3 * L * share  # R2, ipsilateral posterior
        expected[0] = W.contralateral * W.rule3 * L * share  # L1, contralateral
        assert np.allclose(shifts[2], expected, rtol=0, atol=1e-15)


def test_a_stance_ends_when_the_foot_reaches_its_pep_and_the_swing_starts_there():
    rules = _rules(np.full(6, 0.3))
    stroke = np.full(6, QUIET)
    stroke[0] = -0.5 * L + 1e-6  # L1 just ahead of its nominal PEP: it goes on
    rules.step(1e-4, constructed(stroke))
    assert rules.phases[0] < 1.0
    before, _ = _desired(rules)
    stroke[0] = -0.5 * L - 1e-6  # now behind it: it lifts
    rules.step(1e-4, constructed(stroke))
    after, _ = _desired(rules)
    assert rules.phases[0] == 1.0 and (rules.phases[1:] < 1.0).all()
    # The desired foot moved only by the stance's own advance (v dt), no jump.
    assert np.abs(after - before).max() <= rules.speed * 1e-4 * 1.0001


def test_a_swinging_posterior_leg_keeps_the_anterior_leg_down_past_its_nominal_pep():
    rules = _rules([0.3, 1.3, 0.3, 0.3, 0.3, 0.3])
    stroke = np.full(6, QUIET)
    stroke[0] = -0.5 * L - 0.5 * W.rule1 * L  # behind the nominal PEP, ahead of the inhibited one
    rules.step(1e-4, constructed(stroke, in_contact=[True, False, True, True, True, True]))
    assert rules.phases[0] < 1.0
    assert rules.signals()["pep_shift"][0] == pytest.approx(-W.rule1 * L)
    assert rules.posterior_limit == pytest.approx(
        -0.5 * L - min(W.rule1 * (1 + W.rule1_backward + W.contralateral), W.max_posterior) * L
    )


def test_a_swing_ends_at_the_sensed_touchdown_where_the_foot_is():
    rules = _rules([0.3, 0.3, 0.3, 0.3, 0.3, 1.3])
    airborne = [True] * 5 + [False]
    rules.step(1e-4, constructed(np.full(6, QUIET), in_contact=[True] * 6))  # contact early in the swing: ignored
    assert rules.phases[5] > 1.3
    while rules.phases[5] < 1.8:
        rules.step(1e-3, constructed(np.full(6, QUIET), in_contact=airborne))
    height = np.zeros(6)
    height[5] = 0.5e-3  # R3 lands on ground half a millimetre above its stance line
    touchdown = constructed(np.full(6, QUIET), height=height)
    rules.step(1e-4, touchdown)
    after, _ = _desired(rules)
    assert rules.phases[5] == 0.0
    assert np.allclose(after[5], touchdown.feet[5], rtol=0, atol=1e-15)  # the stance starts where the foot is


def test_a_swing_that_finds_no_ground_reaches_down_at_the_nominal_aep_then_stands():
    rules = _rules([0.3, 0.3, 0.3, 0.3, 0.3, 1.99])
    airborne = constructed(np.full(6, QUIET), in_contact=[True] * 5 + [False])
    rules.step(0.01, airborne)
    assert 1.99 < rules.phases[5] < 2.0 and rules.signals()["searching"][5] == 1.0 and rules.rates[5] == 0.0
    assert rules.path_offsets().depth[5] == pytest.approx(W.search_speed * 0.01)
    for _ in range(int(W.search_depth / (W.search_speed * 0.01)) + 1):
        rules.step(0.01, airborne)
    assert rules.phases[5] == 0.0 and rules.signals()["searching"][5] == 0.0  # gave up: the stance starts
    desired, _ = _desired(rules)
    assert desired[5, 0] - ROBOT.attachment_points[5, 0] == pytest.approx(0.5 * L)
    assert desired[5, 2] - ROBOT.attachment_points[5, 2] == pytest.approx(-8e-3 - W.search_depth)


def test_a_touchdown_counts_only_when_the_foot_is_loaded():
    rules = _rules([0.3, 0.3, 0.3, 0.3, 0.3, 1.6])
    loads = np.full(6, FOOT_LOAD)
    loads[5] = 0.5 * LOAD_THRESHOLD  # R3 on the ground past theta 1.5, dragging: not loaded
    rules.step(1e-4, constructed(np.full(6, QUIET), loads=loads))
    assert rules.phases[5] > 1.6
    loads[5] = LOAD_THRESHOLD  # now it carries: the stance starts
    rules.step(1e-4, constructed(np.full(6, QUIET), loads=loads))
    assert rules.phases[5] == 0.0


def test_rule1_acts_in_the_senders_early_stance_too():
    rules = _rules([0.3, 0.3, 0.3, 0.3, 0.3, 1.9])
    loaded = constructed(np.full(6, QUIET))
    rules.step(1e-3, loaded)  # R3 touches down
    assert rules.phases[5] == 0.0
    window = W.rule1_stance * 0.25 * 3  # e1 t_swing / r
    rules.step(1e-3, loaded)
    assert rules.pep_shifts(loaded)[0][4] == pytest.approx(-W.rule1 * L)  # on R2, its anterior leg
    for _ in range(int(window / 1e-3) + 1):
        rules.step(1e-3, loaded)
    assert rules.pep_shifts(loaded)[0][4] == 0.0  # the early stance is over


def test_no_lift_off_against_rule1_the_leg_and_the_body_wait_at_the_workspace_limit():
    rules = CoordinationRules(r=1 / 3, t_swing=0.25, stride_length=L, weights=RuleWeights(max_posterior=0.3))
    rules.reset([0.3, 1.3, 0.3, 0.3, 0.3, 0.3])  # L2 swings: rule 1 keeps L1 down past x_min
    stroke = np.full(6, QUIET)
    stroke[0] = rules.posterior_limit  # L1 at the workspace limit
    contact = [True, False, True, True, True, True]
    rules._theta[0] = 1.0 - 1e-9
    rules.step(1e-4, constructed(stroke, in_contact=contact))
    assert rules.phases[0] < 1.0  # not lifted
    assert (rules.rates[[0, 2, 3, 4, 5]] == 0.0).all() and rules.rates[1] > 0.0  # every stance waits
    while rules.phases[1] < 1.9:  # L2 swings on, then lands
        rules.step(1e-3, constructed(stroke, in_contact=contact))
    rules.step(1e-3, constructed(stroke))
    for _ in range(int(W.rule1_stance * 0.75 / 1e-3) + 2):  # its early stance passes
        rules.step(1e-3, constructed(stroke))
        if rules.phases[0] >= 1.0:
            break
    assert rules.phases[0] == 1.0  # released: L1 lifts


def test_load_rule_a_leg_whose_load_is_needed_does_not_lift():
    rules = _rules([0.3, 1.3, 0.3, 1.3, 0.3, 1.3])  # L2, R1, R3 swing
    stroke = np.full(6, QUIET)
    stroke[0] = -0.5 * L - 1e-6  # L1 past its nominal PEP (rule 1 from L2 keeps it anyway)
    stroke[2] = rules.posterior_limit - 1e-6  # L3 past every PEP
    contact = [True, False, True, False, True, False]
    rules.step(1e-4, constructed(stroke, in_contact=contact))
    assert rules.phases[2] < 1.0  # L3, L1 and R2 are the only carrying feet: L3 stays
    rules.reset([0.3, 1.3, 0.3, 0.3, 0.3, 1.3])  # R1 carries too: L3 may go
    rules.step(1e-4, constructed(stroke, in_contact=[True, False, True, True, True, False]))
    assert rules.phases[2] == 1.0


def test_the_stance_moves_the_foot_back_at_the_cpgs_speed():
    rules = _rules([0.1, 0.3, 0.5, 0.2, 0.7, 0.9])
    _, velocity = _desired(rules)
    assert np.allclose(velocity[:, 0], -L * (1 / 3) / 0.25, rtol=1e-12)
    assert np.allclose(velocity[:, 1:], 0.0)


def test_reset_keeps_the_thesis_paths_desired_feet():
    phases = np.array([0.1, 0.3, 0.5, 0.2, 0.7, 1.4])
    rules = _rules(phases)
    thesis, _ = PATH.desired(phases, np.zeros(6))
    desired, _ = PATH.desired(rules.phases, np.zeros(6), rules.path_offsets())
    assert np.allclose(desired, thesis, atol=1e-15)


def test_deterministic():
    runs = []
    for _ in range(2):
        rules = _rules([0.5, 0.25, 0.0, 0.0, 0.75, 0.5])
        stroke = np.full(6, QUIET)
        for k in range(300):
            stroke = stroke - 0.02 * L * (rules.phases < 1.0) + 0.05 * L * (rules.phases >= 1.0)
            rules.step(1e-3, constructed(stroke, in_contact=rules.phases < 1.7, time=k * 1e-3))
        runs.append((rules.phases, rules.path_offsets(), rules.signals()["pep_shift"]))
    assert np.array_equal(runs[0][0], runs[1][0]) and runs[0][1] == runs[1][1]
    assert np.array_equal(runs[0][2], runs[1][2])


def test_step_needs_the_senses_and_rejects_bad_parameters():
    rules = _rules(np.full(6, 0.3))
    with pytest.raises(InvalidInputError):
        rules.step(1e-4, {"in_contact": np.ones(6, bool)})
    with pytest.raises(InvalidInputError):
        rules.step(0.0, constructed(np.zeros(6)))
    with pytest.raises(InvalidInputError):
        RuleWeights(rule1=-0.1)
    with pytest.raises(InvalidInputError):
        RuleWeights(touchdown_phase=2.0)
    with pytest.raises(NonFiniteError, match="rule parameter rule2 must be finite, got inf"):
        RuleWeights(rule2=np.inf)
    with pytest.raises(InvalidInputError, match="rule parameter min_stroke must be a real number"):
        RuleWeights(min_stroke=None)


def test_lost_support_ends_with_a_named_failure():
    rules = CoordinationRules(support_time=0.01)
    rules.reset([1.1, 1.1, 1.1, 1.1, 0.3, 0.3])  # four legs swing: two carry
    for _ in range(30):
        rules.step(1e-3, constructed(np.full(6, QUIET), in_contact=[False] * 4 + [True] * 2))
    assert "gait lost support" in rules.failure() and "2 feet" in rules.failure()


def test_support_is_counted_by_load_not_by_the_stance_flag():
    # Every leg in stance and on the ground, but only two feet loaded: lost support.
    rules = CoordinationRules(support_time=0.01)
    rules.reset(np.full(6, 0.3))
    unloaded = np.array([FOOT_LOAD, FOOT_LOAD] + [0.5 * LOAD_THRESHOLD] * 4)
    for _ in range(30):
        rules.step(1e-3, constructed(np.full(6, QUIET), loads=unloaded))
    assert "gait lost support: 2 feet" in rules.failure()
    # Four legs swinging but their feet still loaded (the swings just began): supported.
    rules.reset([1.1, 1.1, 1.1, 1.1, 0.3, 0.3])
    for _ in range(30):
        rules.step(
            1e-3, constructed(np.full(6, QUIET), in_contact=[False] * 4 + [True] * 2, loads=np.full(6, FOOT_LOAD))
        )
    assert rules.failure() is None or "lost support" not in rules.failure()


@pytest.mark.long
def test_walks_at_the_path_speed_on_flat_ground():
    """``stickinsect run --gait rules --r 0.33 --duration 10``: within 5 % of L r / t_swing."""
    from stickinsect.sim import SimulationConfig, simulate

    result = simulate(SimulationConfig(duration=10.0).replace(gait="rules", r=0.33))
    assert not result.fell, result.fall_reason
    assert abs(result.metrics["mean_forward_speed"] / result.path_speed - 1.0) < 0.05
