"""Tests of the pattern generator (thesis chapter 2, Eqs. 2.2-2.13, Theorem 2.1, Lemma 2.2)."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stickinsect.control.gait import cpg, theory
from stickinsect.control.gait.cpg import PatternGenerator
from stickinsect.control.gait.theory import (
    EDGES,
    coupling_matrix,
    default_gains,
    desired_phase_differences,
    difference_matrix,
    lemma_factors,
    loop_matrix,
    oscillator_rates,
)
from stickinsect.errors import InvalidInputError, NonFiniteError, TheoremWarning

D = difference_matrix()
L = loop_matrix()


def random_gains(rng: np.random.Generator, loops_hold: bool) -> dict:
    """Positive gains; with loops_hold, g_ij = s_i c_ij (c symmetric) satisfies Theorem 2.1."""
    s = rng.uniform(0.5, 2.0, 7)
    gains = {}
    for i, j in EDGES:
        c = rng.uniform(0.5, 2.0)
        if loops_hold:
            gains[i, j], gains[j, i] = c * s[i], c * s[j]
        else:
            gains[i, j], gains[j, i] = c, rng.uniform(0.5, 2.0)
    return gains


def run_until_converged(pg: PatternGenerator, n_cycles: int, steps_per_cycle: int = 100, tol: float = 0.01):
    """Step n_cycles; return (cycles after which max |psi| <= tol P for good, final max |psi| / P)."""
    dt = pg.cycle_time / steps_per_cycle
    last_bad = 0
    for k in range(n_cycles * steps_per_cycle):
        pg.step(dt)
        if np.max(np.abs(pg.phase_errors)) > tol * pg.period:
            last_bad = k + 1
    return last_bad / steps_per_cycle, float(np.max(np.abs(pg.phase_errors)) / pg.period)


# --------------------------------------------------------------------------- theory
@pytest.mark.parametrize("loops_hold", [True, False])
@pytest.mark.parametrize("sigma_max", [None, 1.0])
def test_G_is_the_jacobian_of_the_phase_difference_field(loops_hold, sigma_max):
    """d/dphi of D rates(phi) = -G diag(H'(psi)): G of (2.3) from the oscillator equations (2.2)."""
    rng = np.random.default_rng(7)
    r = 0.4
    period = 1 + r
    sigma = period / 4 if sigma_max is None else sigma_max
    for _ in range(5):
        gains = random_gains(rng, loops_hold)
        phi = desired_phase_differences(r) - rng.uniform(-0.3, 0.3, 7)  # away from the wrap

        def field(p, gains=gains):  # this draw's gains, bound now
            return D @ oscillator_rates(p, r, 0.25, gains, sigma_max)

        h = 1e-6
        J = np.column_stack([(field(phi + h * e) - field(phi - h * e)) / (2 * h) for e in np.eye(7)])
        psi = desired_phase_differences(r) - phi
        dH = 0.5 * np.pi / sigma * np.cos(0.5 * np.pi * psi / sigma)
        G_numeric = -J / dH[None, :]
        np.testing.assert_allclose(G_numeric, coupling_matrix(gains), atol=1e-6)


def test_fast_stepper_rates_match_the_reference_equations():
    rng = np.random.default_rng(3)
    for loops_hold in (True, False):
        gains = random_gains(rng, loops_hold)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", TheoremWarning)
            pg = PatternGenerator(r=0.3, t_swing=0.2, gains=gains)
        for _ in range(5):
            tilde = rng.uniform(0, 1.3, 6)
            ref = oscillator_rates(D @ tilde, 0.3, 0.2, gains)
            np.testing.assert_allclose(pg.transformed_derivative(tilde), ref, rtol=1e-12, atol=1e-12)


def test_G_equals_A_Lambda_and_A_is_psd_with_two_zero_eigenvalues_when_loops_hold():
    rng = np.random.default_rng(11)
    for _ in range(20):
        gains = random_gains(rng, loops_hold=True)
        A, Lam = lemma_factors(gains)
        np.testing.assert_allclose(A @ Lam, coupling_matrix(gains), atol=1e-12)
        np.testing.assert_allclose(A, A.T, atol=1e-12)
        assert np.allclose(Lam, np.diag(np.diag(Lam))) and np.all(np.diag(Lam) > 0)
        eig = np.linalg.eigvalsh(A)
        scale = eig.max()
        assert np.sum(np.abs(eig) < 1e-10 * scale) == 2
        assert eig.min() > -1e-10 * scale
        # the kernel of A (hence of G, Lambda invertible) is two-dimensional
        assert np.linalg.matrix_rank(coupling_matrix(gains), tol=1e-9 * scale) == 5


def test_A_is_not_symmetric_when_the_loop_conditions_break():
    rng = np.random.default_rng(5)
    for _ in range(10):
        gains = random_gains(rng, loops_hold=False)
        assert max(theory.loop_condition_residuals(gains)) > 1e-6
        A, Lam = lemma_factors(gains)
        np.testing.assert_allclose(A @ Lam, coupling_matrix(gains), atol=1e-12)
        assert np.abs(A - A.T).max() > 1e-3


def test_broken_loop_gains_warn_and_symmetric_gains_do_not():
    gains = default_gains(1.0)
    gains[1, 2] = 2.0  # g12 != g21 breaks the first loop condition
    with pytest.warns(TheoremWarning, match="Theorem 2.1"):
        PatternGenerator(gains=gains)
    pg = PatternGenerator()
    with pytest.warns(TheoremWarning):
        pg.gains = gains
    with warnings.catch_warnings():
        warnings.simplefilter("error", TheoremWarning)
        PatternGenerator(gains=default_gains(0.3))
        PatternGenerator(gains={(i, j): 0.2 for i, j in EDGES})  # one direction: completed symmetrically


def test_loop_matrix_annihilates_phase_differences_and_desired_pattern():
    rng = np.random.default_rng(0)
    assert L.shape == (2, 7)
    np.testing.assert_array_equal(L @ D, 0)
    for r in (0.1, 1 / 3, 0.5, 1.0):
        P = 1 + r
        np.testing.assert_allclose(L @ desired_phase_differences(r), 0, atol=1e-15)
        # the sign rule: mixed contralateral signs break L phi_d = 0 by whole periods only
        mixed = desired_phase_differences(r, current=[0, 0, 0, 0, 0.1, -0.1, 0.1])
        assert mixed[5] == -P / 2 and mixed[4] == mixed[6] == P / 2
        lp = L @ mixed
        np.testing.assert_allclose(lp / P, np.round(lp / P), atol=1e-12)
        assert np.any(np.abs(lp) > 0.5 * P)
    # wrapped measured differences satisfy L phi = 0 modulo P
    pg = PatternGenerator(r=0.3, theta0=rng.uniform(0, 2, 6))
    lp = L @ pg.phase_differences / pg.period
    np.testing.assert_allclose(lp, np.round(lp), atol=1e-12)


def test_desired_differences_values():
    r = 0.25
    phid = desired_phase_differences(r)
    np.testing.assert_allclose(phid[:4], r + (1 - r) / 8)
    np.testing.assert_allclose(phid[4:], (1 + r) / 2)
    np.testing.assert_allclose(desired_phase_differences(1.0), [1.0] * 7)  # tripod: no margin


def test_coupling_function():
    assert theory.coupling_function(0.5, 0.5) == pytest.approx(1.0)
    assert theory.coupling_function(-0.25, 0.5) == pytest.approx(-math.sqrt(0.5))
    np.testing.assert_allclose(theory.coupling_function(np.array([0.0, 1.0]), 1.0), [0.0, 1.0])
    with pytest.raises(InvalidInputError):
        theory.coupling_function(0.1, 0.0)


# --------------------------------------------------------------------------- Lyapunov
@pytest.mark.parametrize("sigma_max", [None, 1.0])
def test_lyapunov_function_decreases_along_trajectories(sigma_max):
    rng = np.random.default_rng(21)
    gains = random_gains(rng, loops_hold=True)
    for r in (0.1, 0.5, 1.0):
        pg = PatternGenerator(r=r, gains=gains, sigma_max=sigma_max, theta0=rng.uniform(0, 2, 6))
        V = [theory.lyapunov_function(pg.phase_differences, r, gains, sigma_max)]
        dt = pg.cycle_time / 200
        for _ in range(800):
            pg.step(dt)
            V.append(theory.lyapunov_function(pg.phase_differences, r, gains, sigma_max))
        V = np.array(V)
        assert np.all(np.diff(V) <= 1e-12 * V[0])
        if sigma_max is None:  # with sigma_max = 1 the run may end in a twisted state, V > 0
            assert V[-1] < 0.5 * V[0]


def test_lyapunov_derivative_is_minus_quadratic_form_in_A():
    """dV/dt = -(Lambda H)^T A (Lambda H), checked against a finite difference in time."""
    rng = np.random.default_rng(8)
    gains = random_gains(rng, loops_hold=True)
    r = 0.3
    A, Lam = lemma_factors(gains)
    pg = PatternGenerator(r=r, gains=gains, theta0=rng.uniform(0, 1, 6))
    dt = 1e-5
    V0 = theory.lyapunov_function(pg.phase_differences, r, gains)
    h = theory.coupling_function(pg.phase_errors, pg.sigma_max)
    expected = -(Lam @ h) @ A @ (Lam @ h)
    pg.step(dt)
    V1 = theory.lyapunov_function(pg.phase_differences, r, gains)
    assert (V1 - V0) / dt == pytest.approx(expected, rel=1e-3)


# --------------------------------------------------------------------------- convergence
CONVERGENCE_TIMES: list[tuple[float, float]] = []


@settings(max_examples=80, derandomize=True, database=None, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**32 - 1), r=st.floats(min_value=0.001, max_value=1.0))
def test_network_converges_from_random_initial_phases(seed, r):
    theta0 = np.random.default_rng(seed).uniform(0.0, 2.0, 6)
    pg = PatternGenerator(r=r, theta0=theta0)
    cycles, final = run_until_converged(pg, n_cycles=16)
    CONVERGENCE_TIMES.append((r, cycles))
    assert final < 1e-4, f"r={r}, seed={seed}: max |psi|/P = {final} after 16 cycles"
    np.testing.assert_allclose(pg.phase_differences, desired_phase_differences(r), atol=1e-4 * pg.period)


def test_report_convergence_times():
    """Summary of the property test (run after it): cycles to |psi| <= 1 % of a period."""
    if not CONVERGENCE_TIMES:
        pytest.skip("property test did not run")
    cycles = np.array([c for _, c in CONVERGENCE_TIMES])
    print(
        f"\nconvergence from {cycles.size} random starts: median {np.median(cycles):.2f}, "
        f"90th percentile {np.percentile(cycles, 90):.2f}, max {cycles.max():.2f} cycles"
    )
    assert cycles.max() < 10


@pytest.mark.parametrize("r", [0.1, 0.33, 0.5, 1.0])
def test_default_start_converges_within_a_few_cycles(r):
    pg = PatternGenerator(r=r)
    cycles, final = run_until_converged(pg, n_cycles=8)
    print(f"\nr={r}: default start converged after {cycles:.2f} cycles ({cycles * pg.cycle_time:.2f} s)")
    assert cycles < 4 and final < 1e-4


def test_monotone_H_on_the_circle_has_stable_twisted_states():
    """With sigma_max >= P/2 (H monotone over the wrapped range, as Theorem 2.1 asks) some
    random starts lock into a pattern with nonzero winding L psi / P; the default, period-
    matched sigma_max = P/4 brings the same starts to the desired pattern."""
    r = 1 / 3
    stuck = []
    for seed in range(12):
        theta0 = np.random.default_rng(seed).uniform(0, 2, 6)
        pg = PatternGenerator(r=r, sigma_max=1.0, theta0=theta0)
        _, final = run_until_converged(pg, n_cycles=25)
        if final > 0.05:
            rates = pg.transformed_derivative(pg.transformed_phase)
            assert np.ptp(rates) < 1e-4 * pg.omega  # phase-locked: an equilibrium of (2.3)
            winding = L @ pg.phase_errors / pg.period
            np.testing.assert_allclose(winding, np.round(winding), atol=1e-6)
            assert np.any(np.round(winding) != 0)
            stuck.append(seed)
    assert stuck, "expected at least one twisted equilibrium"
    for seed in stuck:
        pg = PatternGenerator(r=r, theta0=np.random.default_rng(seed).uniform(0, 2, 6))
        assert run_until_converged(pg, n_cycles=16)[1] < 1e-4


# --------------------------------------------------------------------------- oscillator
def test_uncoupled_speeds_follow_2_12_at_the_desired_pattern():
    r, t_swing = 0.25, 0.3
    pg = PatternGenerator(r=r, t_swing=t_swing)
    for _ in range(1500):
        pg.step(pg.cycle_time / 100)
    # phase-locked at phi_d: coupling is zero, theta' = r/t_swing in stance, 1/t_swing in swing
    rates = pg.derivative(pg.phases)
    expected = np.where(pg.in_stance, r / t_swing, 1 / t_swing)
    np.testing.assert_allclose(rates, expected, rtol=1e-6)
    assert pg.cycle_time == pytest.approx(t_swing + t_swing / r)


def test_phase_maps_are_inverse_and_continuous():
    r = 0.2
    theta = np.linspace(0, 2, 201)[:-1]
    tilde = theory.transformed_phase(theta, r)
    np.testing.assert_allclose(theory.period2_phase(tilde, r), theta, atol=1e-12)
    assert theory.transformed_phase(1.5, r) == pytest.approx(1 + r / 2)
    assert theory.transformed_phase(np.nextafter(2.0, 0), r) == pytest.approx(1 + r)


def test_changing_r_mid_run_keeps_phases_and_foot_positions_continuous():
    from stickinsect.control.figures import foot_position

    pg = PatternGenerator(r=0.5)
    dt = 1e-3
    for _ in range(1234):
        pg.step(dt)
    for new_r in (0.1, 1.0, 1 / 3):
        before = pg.phases
        pg.r = new_r
        np.testing.assert_allclose(pg.phases, before, atol=1e-12)
        np.testing.assert_allclose(foot_position(pg.phases), foot_position(before), atol=1e-12)
        assert pg.period == 1 + new_r and pg.omega == pytest.approx(new_r / pg.t_swing)
        np.testing.assert_allclose(pg.desired_differences, desired_phase_differences(new_r))
        prev = pg.phases
        pg.step(dt)
        jump = np.abs((pg.phases - prev + 1) % 2 - 1)
        assert np.all(jump < 2 * dt / pg.t_swing)  # one small step, no jump


def test_default_gains_track_r_and_explicit_gains_do_not():
    pg = PatternGenerator(r=0.2, t_swing=0.25)
    np.testing.assert_allclose(list(pg.gains.values()), cpg.DEFAULT_GAIN_RATIO * 0.2 / 0.25)
    pg.r = 0.8
    np.testing.assert_allclose(list(pg.gains.values()), cpg.DEFAULT_GAIN_RATIO * 0.8 / 0.25)
    pg.gains = 0.7
    pg.r = 0.4
    assert set(pg.gains.values()) == {0.7}
    assert len(pg.gains) == 14


def test_rk4_is_fourth_order_and_deterministic():
    def final(dt, n):
        pg = PatternGenerator(r=0.4, theta0=[0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
        for _ in range(n):
            pg.step(dt)
        return pg.transformed_phase

    ref = final(1e-4, 8000)
    e1 = np.abs(final(4e-3, 200) - ref).max()
    e2 = np.abs(final(2e-3, 400) - ref).max()
    assert 12 < e1 / e2 < 20
    np.testing.assert_array_equal(final(2e-3, 400), final(2e-3, 400))


def test_copy_is_independent():
    pg = PatternGenerator(r=0.3)
    pg.step(0.01)
    twin = pg.copy()
    np.testing.assert_array_equal(twin.phases, pg.phases)
    assert twin.time == pg.time
    twin.step(0.01)
    twin.r = 0.9
    assert pg.r == 0.3 and pg.time == pytest.approx(0.01)
    pg.step(0.01)
    other = pg.copy()
    pg.reset()
    assert pg.time == 0.0 and other.time == pytest.approx(0.02)
    np.testing.assert_allclose(pg.phases, cpg.DEFAULT_THETA0)


def test_state_properties():
    pg = PatternGenerator(r=0.5, theta0=[0.2, 1.5, 0.9, 1.0, 2.3, -0.5])
    np.testing.assert_allclose(pg.phases, [0.2, 1.5, 0.9, 1.0, 0.3, 1.5])
    np.testing.assert_array_equal(pg.in_stance, [True, False, True, False, True, False])
    np.testing.assert_allclose(pg.transformed_phase, [0.2, 1.25, 0.9, 1.0, 0.3, 1.25])
    phi = pg.phase_differences
    assert phi.shape == (7,) and np.all((0 <= phi) & (phi < 1.5))
    assert phi[0] == pytest.approx(1.05)  # theta~_2 - theta~_1


# --------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("r", [0.0, -0.1, 1.0000001, 2.0])
def test_r_out_of_range(r):
    with pytest.raises(InvalidInputError, match="r"):
        PatternGenerator(r=r)
    pg = PatternGenerator()
    with pytest.raises(InvalidInputError):
        pg.r = r
    assert pg.r == pytest.approx(1 / 3)


@pytest.mark.parametrize(
    "kwargs, error",
    [
        ({"r": math.nan}, NonFiniteError),
        ({"r": math.inf}, NonFiniteError),
        ({"t_swing": 0.0}, InvalidInputError),
        ({"t_swing": math.nan}, NonFiniteError),
        ({"sigma_max": 0.0}, InvalidInputError),
        ({"sigma_max": -1.0}, InvalidInputError),
        ({"sigma_max": math.inf}, NonFiniteError),
        ({"gains": 0.0}, InvalidInputError),
        ({"gains": -1.0}, InvalidInputError),
        ({"gains": math.nan}, NonFiniteError),
        ({"gains": {**default_gains(1.0), (2, 5): -0.1}}, InvalidInputError),
        ({"gains": {**default_gains(1.0), (4, 1): math.inf}}, NonFiniteError),
        ({"gains": {**default_gains(1.0), (1, 3): 1.0}}, InvalidInputError),
        ({"gains": {(1, 2): 1.0}}, InvalidInputError),
        ({"gains": "strong"}, InvalidInputError),
        ({"theta0": [0.1] * 5}, InvalidInputError),
        ({"theta0": [0.1] * 5 + [math.nan]}, NonFiniteError),
    ],
)
def test_bad_parameters_raise_clear_errors(kwargs, error):
    with pytest.raises(error):
        PatternGenerator(**kwargs)


@pytest.mark.parametrize("dt", [0.0, -1e-3, math.nan, math.inf])
def test_bad_step(dt):
    pg = PatternGenerator()
    with pytest.raises(InvalidInputError):
        pg.step(dt)


def test_errors_are_value_errors_naming_the_value():
    with pytest.raises(ValueError, match="1.5"):
        PatternGenerator(r=1.5)
    with pytest.raises(InvalidInputError, match="g_25"):
        coupling_matrix({**default_gains(1.0), (2, 5): 0.0})


def test_steady_state_phases_reproduce_the_desired_differences():
    """The ideal steady pattern has phase differences phi = phi_d (2.10, 2.11), wrapped."""
    from stickinsect.control.gait.theory import difference_matrix, steady_state_phases, transformed_phase

    r = 0.3
    tilde = transformed_phase(steady_state_phases(r, [0.0, 0.37]), r)
    phi = (tilde @ difference_matrix().T) % (1 + r)
    np.testing.assert_allclose(phi, np.tile(desired_phase_differences(r), (2, 1)), atol=1e-12)
