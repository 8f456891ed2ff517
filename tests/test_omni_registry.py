"""Sec. 3.1: the mathematics behind the omni claims, checked by routes independent of the code they back."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mamp.omni import lmi
from mamp.omni.model import mass_matrix, tracking_realization
from mamp.omni.simulation import dc_bound_ratio

EQ_3_20 = np.array([[5.01, 0, 0, 12.33, 0, 0], [0, 5.01, 0, 0, 12.33, 0], [0, 0, 35.31, 0, 0, 39.54]])


def dc_gain(sys, k_hinf: np.ndarray) -> np.ndarray:
    """T(0) of Eq. 3.15 from the realization, by solving the closed loop at s = 0."""
    a_cl = sys.a - sys.b2 @ k_hinf
    c_cl = sys.c1 - sys.d12 @ k_hinf
    return c_cl @ np.linalg.solve(-a_cl, sys.b1) + sys.d11


def dc_bound(k_hinf: np.ndarray) -> float:
    """a/2 + sqrt(1 + a^2/4), a = 1 / sigma_min(K_p): sigma_max of [[I, [K_p^-1; 0]], [0, -I]]."""
    a = 1.0 / np.linalg.svd(k_hinf[:, :3], compute_uv=False).min()
    return a / 2 + np.sqrt(1 + a * a / 4)


positive = st.floats(0.2, 50.0)


@settings(max_examples=40, deadline=None)
@given(st.tuples(positive, positive, positive), st.tuples(positive, positive, positive), st.floats(0.5, 5.0),
       st.integers(0, 1000))
def test_dc_gain_of_the_literal_channels_has_the_closed_form_norm(kp, kd, mass, seed):
    """For any stabilizing gain (diagonal plus a small coupling) sigma_max(T(0)) = a/2 + sqrt(1 + a^2/4)."""
    rng = np.random.default_rng(seed)
    k = np.hstack([np.diag(kp), np.diag(kd)]) + 0.05 * min(kp + kd) * rng.normal(size=(3, 6))
    sys = tracking_realization(mass_matrix(mass, 0.1))
    if np.linalg.eigvals(sys.a - sys.b2 @ k).real.max() >= 0:
        return
    t0 = dc_gain(sys, k)
    # at s = 0 the control cancels the disturbance and the pose error is -K_p^-1 d, whatever the mass
    np.testing.assert_allclose(t0[6:, 6:9], -np.eye(3), atol=1e-9)
    np.testing.assert_allclose(t0[:3, 6:9], -np.linalg.inv(k[:, :3]), atol=1e-9)
    assert np.linalg.svd(t0, compute_uv=False)[0] == pytest.approx(dc_bound(k), rel=1e-9)
    a_cl, b, c, d = lmi.closed_loop(sys, -k)
    assert lmi.hinf_norm_sweep(a_cl, b, c, d) >= dc_bound(k) * (1 - 1e-9)


def test_the_bound_inverts_to_the_gain_needed_for_a_level():
    """||T|| <= gamma forces sigma_min(K_p) >= gamma / (gamma^2 - 1): the ratio of the claim is 1 at equality."""
    for gamma in (1.5, 1.01, 1 + 1e-6):
        sigma = gamma / (gamma**2 - 1)
        k = np.hstack([sigma * np.eye(3), np.eye(3)])
        assert dc_bound(k) == pytest.approx(gamma, rel=1e-9)
        assert dc_bound_ratio(k, gamma) == pytest.approx(1.0, rel=1e-9)


def test_eq_3_20_cannot_be_the_literal_optimum():
    """Eq. 3.20's pose gain 5.01 alone puts its norm at >= 1.105 in the literal channels, while gamma* -> 1."""
    sys = tracking_realization(mass_matrix(1.0, 0.1))
    a_cl, b, c, d = lmi.closed_loop(sys, -EQ_3_20)
    norm = lmi.hinf_norm_sweep(a_cl, b, c, d)
    assert dc_bound(EQ_3_20) == pytest.approx(1 / (2 * 5.01) + np.sqrt(1 + (1 / 5.01) ** 2 / 4), rel=1e-12)
    assert norm >= dc_bound(EQ_3_20) * (1 - 1e-12) and dc_bound(EQ_3_20) > 1.10
    optimum = lmi.minimum_gamma(sys)
    assert optimum.gamma < 1.001 < norm
    # the solver's near-optimal design needs (and has) pose gains of at least gamma / (gamma^2 - 1)
    needed = optimum.gamma / (optimum.gamma**2 - 1)
    assert needed > 500
    assert np.linalg.svd(-optimum.gain[:, :3], compute_uv=False).min() >= 0.99 * needed


# ---------------------------------------------------------------- the Sec. 3.1.3 maxima by a closed form
# With M = I and the printed feedforward, E = X - X_r obeys E' = (A - B_p G) E + B_p (-G n + d) (Eq. 3.6, 3.9, 3.14,
# 3.19): the reference drops out. Its exact solution is the periodic steady state of the sinusoids of Eq. 3.19
# (phasors) plus the decaying transient exp(A_cl t) (E(0) - E_ss(0)); by the triangle inequality the maximum over any
# window lies within the transient's largest norm there of the steady state's maximum. This route shares nothing with
# the simulation (no discretization, no first-order hold).

NOISE = ((0, 0.15, 2.0), (1, 0.1, 3.0), (3, 0.25, 4.0), (4, 0.25, 2.0))   # (component of n, amplitude, rad/s), Eq. 3.19
DISTURBANCE = ((0, 0.05, 0.5), (1, 0.15, 0.25))                          # (component of d, amplitude, rad/s)
START = {"circle": np.array([3.0, 2.0, 0.0, 0.0, 1.0, 0.0]),              # X_r(0) of Eq. 3.17 (pose, twist)
         "bowtie": np.array([0.5, 0.0, 0.0, 0.0, 0.5, 0.0])}              # X_r(0) of Eq. 3.18
CLASSICAL = np.hstack([0.5 * np.eye(3), 0.25 * np.eye(3)])                 # [Lambda, K], Sec. 3.1.3


def closed_form_error(gain: np.ndarray, reference: str, t: np.ndarray, parts: tuple[str, ...] = ("noise", "disturbance")):
    """(steady state, transient) of E(t) for a start at rest at the origin (m = 1 kg, d = 0.1 m)."""
    from scipy.linalg import expm

    a = np.zeros((6, 6))
    a[:3, 3:] = np.eye(3)
    bp = np.vstack([np.zeros((3, 3)), np.diag([1.0, 1.0, 1.0 / (0.5 * 0.01)])])
    a_cl = a - bp @ gain
    inputs = []
    if "noise" in parts:
        inputs += [(-bp @ gain[:, i] * amp, w) for i, amp, w in NOISE]
    if "disturbance" in parts:
        inputs += [(bp[:, j] * amp, w) for j, amp, w in DISTURBANCE]
    steady = np.zeros((t.size, 6))
    at_zero = np.zeros(6)
    for b, w in inputs:                      # b sin(w t) -> Im(H(jw) b e^{jwt})
        h = np.linalg.solve(1j * w * np.eye(6) - a_cl, b)
        steady += np.imag(np.outer(np.exp(1j * w * t), h))
        at_zero += np.imag(h)
    offset = -START[reference] - at_zero     # E(0) = -X_r(0): at rest at the origin
    transient = np.array([expm(a_cl * s) @ offset for s in t])
    return steady, transient


def windowed_prediction(gain, reference: str, fraction: float = 0.05):
    """The window of the settled criterion on the exact error, and (max, lower, upper) for both norms in it."""
    from mamp.omni.windows import cycle_mask, settled_cycle

    t = np.arange(0.0, 50.0 + 0.0025, 0.005)
    steady, transient = closed_form_error(gain, reference, t)
    total = steady + transient
    norms = {"pose": np.linalg.norm(total[:, :3], axis=1), "twist": np.linalg.norm(total[:, 3:], axis=1)}
    k = settled_cycle(t, (norms["pose"], norms["twist"]), 2 * np.pi, fraction)
    mask = cycle_mask(t, k, 2 * np.pi)
    out = {"start": t[mask][0]}
    for name, cols in (("pose", slice(0, 3)), ("twist", slice(3, 6))):
        ss = np.linalg.norm(steady[mask, cols], axis=1).max()
        rem = np.linalg.norm(transient[mask, cols], axis=1).max()
        out[name] = (norms[name][mask].max(), ss - rem, ss + rem, ss, rem)
    return out


@pytest.fixture(scope="module")
def primary_runs():
    """The primary-reading runs of Figs 3.3-3.6, from the configuration the pipeline uses."""
    from mamp.omni.settings import tracking_from_params
    from mamp.omni.simulation import simulate_tracking
    from mamp.repro.config import load_config, scenario_params

    config = load_config()
    return {ref: simulate_tracking(tracking_from_params(scenario_params(config, "omni", ref)))
            for ref in ("circle", "bowtie")}


@pytest.mark.parametrize(("reference", "controller", "gain"), [
    ("circle", "classical", CLASSICAL), ("circle", "hinf_eq_3_20", EQ_3_20),
    ("bowtie", "classical", CLASSICAL), ("bowtie", "hinf_eq_3_20", EQ_3_20)])
def test_the_runs_maxima_are_the_closed_form_steady_state_plus_a_bounded_transient(primary_runs, reference,
                                                                                  controller, gain):
    run = primary_runs[reference].metrics
    predicted = windowed_prediction(gain, reference)
    assert run[f"{controller}_pose_cycle_0_max_true"] > 0.5                 # the run moved: it started off the path
    assert run[f"{controller}_window_start_s"] == pytest.approx(predicted["start"], abs=0.006)
    for quantity in ("pose", "twist"):
        exact, low, high, _, _ = predicted[quantity]
        assert run[f"{controller}_{quantity}_max"] == pytest.approx(exact, rel=1e-4)
        assert low <= run[f"{controller}_{quantity}_max"] <= high
    if (reference, controller) == ("circle", "classical"):
        # the paper's 0.62 m is where cycle 3 peaks, and cycle 3 is still transient (the next one is 36 % lower)
        assert run["classical_pose_cycle_3_max_true"] == pytest.approx(0.62, abs=0.005)
        assert run["classical_pose_cycle_4_max_true"] < 0.7 * run["classical_pose_cycle_3_max_true"]
    if controller == "hinf_eq_3_20":
        # the mechanism: the measurement noise alone, passed by the fast loop, nearly makes the maxima
        t = np.arange(predicted["start"], predicted["start"] + 2 * np.pi, 0.005)
        noise_only, _ = closed_form_error(gain, reference, t, ("noise",))
        assert np.linalg.norm(noise_only[:, 3:], axis=1).max() >= 0.95 * run[f"{controller}_twist_max"]
        assert np.linalg.norm(noise_only[:, :3], axis=1).max() >= 0.9 * run[f"{controller}_pose_max"]


def test_the_eq_3_20_loop_passes_the_measurement_noise_to_the_true_state():
    """|T(jw)| ~ 1 at the noise frequencies: the true errors are the noise's size, on either reference."""
    t = np.arange(30.0, 30.0 + 8 * np.pi, 0.005)
    noise_only, _ = closed_form_error(EQ_3_20, "circle", t, ("noise",))
    twist, pose = np.linalg.norm(noise_only[:, 3:], axis=1).max(), np.linalg.norm(noise_only[:, :3], axis=1).max()
    assert twist > 0.3 and pose > 0.13            # the paper's 0.2 / 0.22 m/s and 0.1 m are below the noise floor
    classical_noise, _ = closed_form_error(CLASSICAL, "circle", t, ("noise",))
    assert np.linalg.norm(classical_noise[:, 3:], axis=1).max() < 0.5 * twist   # the slow classical loop filters it


def test_literal_optimum_needs_large_pose_and_twist_gains():
    """Why no LMI reading of the literal channels gives Eq. 3.20 (the omni.eq_3_20_k_* known failures).

    Pose gains: the DC bound, sigma_min(K_p) >= gamma / (gamma^2 - 1). Twist gains: at w0 = sqrt(k_p / m_i) the
    entry u_i <- d_i of T is (k_p + j k_d w0) / (j k_d w0), of modulus sqrt(1 + k_p m_i / k_d^2) <= ||T|| <= gamma,
    so k_d >= sqrt(k_p m_i / (gamma^2 - 1)). With gamma <= 1.001 both give >= 500 in x and y and >= 35 for the
    heading twist gain (m_phi = I = m d^2 / 2 = 0.005 kg m^2).
    """
    sys = tracking_realization(mass_matrix(1.0, 0.1))
    masses = (1.0, 1.0, 0.005)
    for k in (EQ_3_20, np.hstack([np.diag([40.0, 3.0, 7.0]), np.diag([2.0, 9.0, 0.5])])):
        a_cl, b, c, d = lmi.closed_loop(sys, -k)
        for i, m_i in enumerate(masses):
            w0 = np.sqrt(k[i, i] / m_i)
            t_jw = c @ np.linalg.solve(1j * w0 * np.eye(6) - a_cl, b) + d
            entry = abs(t_jw[6 + i, 6 + i])                      # z2_i = u_i <- d_i
            assert entry == pytest.approx(np.sqrt(1 + k[i, i] * m_i / k[i, 3 + i] ** 2), rel=1e-9)
            assert np.linalg.svd(t_jw, compute_uv=False)[0] >= entry * (1 - 1e-12)
    optimum = lmi.minimum_gamma(sys)
    k = -optimum.gain
    g2 = optimum.gamma**2 - 1
    assert optimum.gamma <= 1.001
    offdiagonal = k.copy()
    for i in range(3):
        offdiagonal[i, i] = offdiagonal[i, 3 + i] = 0.0
    assert np.abs(offdiagonal).max() < 1e-6 * np.abs(k).max()   # decoupled: the diagonal carries sigma_min(K_p)
    for i, m_i in enumerate(masses):
        assert k[i, i] >= 0.99 * optimum.gamma / g2 >= 500
        assert k[i, 3 + i] >= 0.99 * np.sqrt(k[i, i] * m_i / g2)
        assert k[i, 3 + i] >= 0.99 * np.sqrt(m_i * optimum.gamma) / g2 >= (500 if i < 2 else 35)


@pytest.mark.evidence("closed_form")
def test_the_literal_min_gamma_problem_has_no_minimizer():
    """Eq. 3.16 as stated (min gamma in the channels of Eq. 3.7-3.8, D11 = [I 0 0; 0 0 0]) has no minimizer, so no
    finite gain, Eq. 3.20's or any other, is "the" optimum (the omni.eq_3_20_k_* failures). No LMI solver and no
    simulation: the DC value of T in closed form, and the norm by Hamiltonian bisection (a code path apart from the
    solver that produced the failed entries).

    (1) Every stabilizing gain has ||T|| >= sigma_max(T(0)) = a/2 + sqrt(1 + a^2/4) > 1, a = 1 / sigma_min(K_p): the
        level 1 is never attained. (2) The gains K_c = [c I, c I] have ||T|| -> 1 as c grows: the infimum is 1.
        (3) So a gain at level gamma needs sigma_min(K_p) >= gamma / (gamma^2 - 1), which grows without bound as
        gamma -> 1: a minimizing sequence of gains diverges, and a solver stops wherever its margins let it.
        (4) Eq. 3.20 sits at its DC bound 1.105, above gains that exist (1.0012 at c = 1000): not an optimum.
    """
    sys = tracking_realization(mass_matrix(1.0, 0.1))
    assert np.linalg.svd(sys.d11, compute_uv=False)[0] == pytest.approx(1.0)   # T(j inf) = D11, whatever the gain
    norms = []
    for c in (10.0, 100.0, 1000.0, 10000.0):
        k = np.hstack([c * np.eye(3), c * np.eye(3)])
        bound = 1 / (2 * c) + np.sqrt(1 + 1 / (4 * c * c))          # (1) with a = 1 / c
        assert sigma_max_dc(sys, k) == pytest.approx(bound, rel=1e-9) and bound > 1
        a_cl, b, c_, d = lmi.closed_loop(sys, -k)
        norm = lmi.hinf_norm_hamiltonian(a_cl, b, c_, d)
        assert bound * (1 - 1e-9) <= norm < 1 + 1.2 / c               # (2) squeezed to 1 from above
        norms.append(norm)
    assert all(later < earlier for earlier, later in zip(norms, norms[1:]))
    for gamma in (1.1, 1.01, 1.001, 1 + 1e-6):                         # (3) the gain a level needs
        needed = gamma / (gamma**2 - 1)
        assert dc_bound(np.hstack([needed * np.eye(3), np.eye(3)])) == pytest.approx(gamma, rel=1e-9)
        assert dc_bound(np.hstack([0.999 * needed * np.eye(3), np.eye(3)])) > gamma
    eq_3_20_level = dc_bound(EQ_3_20)                                  # (4)
    assert eq_3_20_level == pytest.approx(1.105, abs=5e-4) and norms[2] < eq_3_20_level - 0.1


def sigma_max_dc(sys, k_hinf: np.ndarray) -> float:
    return float(np.linalg.svd(dc_gain(sys, k_hinf), compute_uv=False)[0])


# ---------------------------------------------------------------- the measured-error reading (Eq. 3.10-3.11, issue 26)
POSE_NOISE_BOUND = float(np.hypot(0.15, 0.1))                                 # ||n_pose|| <= 0.180 m, Eq. 3.19


def eq_3_19_noise(t: np.ndarray) -> np.ndarray:
    n = np.zeros((t.size, 6))
    for i, amp, w in NOISE:
        n[:, i] = amp * np.sin(w * t)
    return n


def on_trajectory_prediction(gain, reference: str, signal: str):
    """The on-trajectory window and the maxima in it, by the closed form (no simulation, no window code of mamp).

    The approach is exp(A_cl t) E(0) by one matrix exponential per sample; the robot is on the trajectory after its
    last sample whose pose part exceeds 0.180 m; the window is the next whole cycle [k 2 pi, (k+1) 2 pi]. The error
    is the steady state plus the transient (closed_form_error), plus the noise n for the measured signal (Eq. 3.11).
    """
    from scipy.linalg import expm

    t = np.arange(0.0, 50.0 + 0.0025, 0.005)
    steady, transient = closed_form_error(gain, reference, t)
    if signal == "measured":
        steady = steady + eq_3_19_noise(t)
    a = np.zeros((6, 6))
    a[:3, 3:] = np.eye(3)
    bp = np.vstack([np.zeros((3, 3)), np.diag([1.0, 1.0, 1.0 / (0.5 * 0.01)])])
    a_cl = a - bp @ gain
    approach = np.array([expm(a_cl * s) @ -START[reference] for s in t])
    last_above = t[np.flatnonzero(np.linalg.norm(approach[:, :3], axis=1) > POSE_NOISE_BOUND)[-1]]
    k = int(np.floor(last_above / (2 * np.pi))) + 1
    mask = (t >= k * 2 * np.pi - 1e-9) & (t <= (k + 1) * 2 * np.pi + 1e-9)
    out = {"start": t[mask][0]}
    total = steady + transient
    for name, cols in (("pose", slice(0, 3)), ("twist", slice(3, 6))):
        ss = np.linalg.norm(steady[mask, cols], axis=1).max()
        rem = np.linalg.norm(transient[mask, cols], axis=1).max()
        out[name] = (np.linalg.norm(total[mask, cols], axis=1).max(), ss - rem, ss + rem)
    return out


@pytest.mark.parametrize("signal", ["measured", "true"])
@pytest.mark.parametrize(("reference", "controller", "gain"), [
    ("circle", "classical", CLASSICAL), ("circle", "hinf_eq_3_20", EQ_3_20),
    ("bowtie", "classical", CLASSICAL), ("bowtie", "hinf_eq_3_20", EQ_3_20)])
def test_the_on_trajectory_maxima_are_the_closed_form_with_or_without_the_noise(primary_runs, reference, controller,
                                                                                gain, signal):
    """The readings rows "measured" (omni.*@measured): the run's maxima over the on-trajectory window equal the closed
    form (steady state of Eq. 3.19's sinusoids, plus n for the measured errors, plus the decaying transient), and lie
    within the transient's remainder of the steady-state maximum."""
    run = primary_runs[reference].metrics
    predicted = on_trajectory_prediction(gain, reference, signal)
    assert run[f"{controller}_window_start_s_{signal}_on_trajectory"] == pytest.approx(predicted["start"], abs=0.006)
    for quantity in ("pose", "twist"):
        exact, low, high = predicted[quantity]
        value = run[f"{controller}_{quantity}_max_{signal}_on_trajectory"]
        assert value == pytest.approx(exact, rel=1e-4)
        assert low <= value <= high


def authors_script_gain(m0: float, eta: float) -> tuple[float, np.ndarray]:
    """The author's Hinf_holonomic_robot_trajTrack.m, its LMI alone, written here from the script's matrices (not
    through mamp.omni.lmi): a planar double integrator (B = I / m0), w = [r; d; n], z = [r - x; u], y = [r; x + n],
    min gamma subject to Y >= eta I and the bounded real lemma; the gain is F = W Y^-1 (u = F e)."""
    import cvxpy as cp

    n, dof = 4, 2
    a = np.zeros((n, n))
    a[:dof, dof:] = np.eye(dof)
    b = np.zeros((n, dof))
    b[dof:, :] = np.eye(dof) / m0
    bw = np.hstack([np.zeros((n, n)), b, np.zeros((n, n))])
    c1 = np.vstack([-np.eye(n), np.zeros((dof, n))])
    d12 = np.vstack([np.zeros((n, dof)), np.eye(dof)])
    d11 = np.block([[np.eye(n), np.zeros((n, dof)), np.zeros((n, n))], [np.zeros((dof, n + dof + n))]])
    y, w, gamma = cp.Variable((n, n), symmetric=True), cp.Variable((dof, n)), cp.Variable()
    top = y @ a.T + a @ y + w.T @ b.T + b @ w
    lmi_ = cp.bmat([[top, bw, y @ c1.T + w.T @ d12.T], [bw.T, -gamma * np.eye(10), d11.T],
                    [c1 @ y + d12 @ w, d11, -gamma * np.eye(6)]])
    cp.Problem(cp.Minimize(gamma), [y >> eta * np.eye(n), 0.5 * (lmi_ + lmi_.T) << 0]).solve(solver=cp.CLARABEL)
    return float(gamma.value), w.value @ np.linalg.inv(y.value)


@pytest.mark.evidence("author_code")
def test_the_authors_lmi_script_gives_a_finite_gain_that_is_not_eq_3_20():
    """The author's own code adds Y >= 0.1 I, which the text does not state: min gamma then has a minimizer, but
    at the script's m0 = 1 kg its gains are 4.19 (pose) and 7.26 (twist), not Eq. 3.20's 5.01 and 12.33; the
    pose/twist ratio is sqrt(1 + 2 m0) whatever the floor, and a smaller floor only scales both gains up."""
    gamma, f = authors_script_gain(1.0, 0.1)
    k = -f
    assert gamma == pytest.approx(1.146, abs=2e-3)
    assert 4.0 <= k[0, 0] <= 4.4 and 4.0 <= k[1, 1] <= 4.4              # the k_xx, k_yy rows' expected
    assert 7.0 <= k[0, 2] <= 7.5 and 7.0 <= k[1, 3] <= 7.5              # the k_xxd, k_yyd rows' expected
    assert abs(k[0, 0] - 5.01) > 0.5 and abs(k[0, 2] - 12.33) > 4.0
    np.testing.assert_allclose(k[[0, 1], [1, 0]], 0.0, atol=1e-6)        # decoupled, as Eq. 3.20
    for m0 in (0.5, 1.0, 2.5):
        for eta in (0.03, 0.1):
            _, f = authors_script_gain(m0, eta)
            assert f[0, 2] / f[0, 0] == pytest.approx(np.sqrt(1 + 2 * m0), rel=1e-3)
    assert -authors_script_gain(1.0, 0.03)[1][0, 0] > 2 * k[0, 0]        # a smaller floor, larger gains
