"""Overshoot of the link lengths (Sec. 2.1.4): the definition, and why the text's contrast fails.

The evidence tests recompute the link lengths of the actual runs (the starts, targets and
gains of ``workflow/config/config.yaml``) by a route independent of the joint-space
simulation: the spectral closed form of Eq. (2.28), written out here, and the straight
tip path of Eq. (2.35).
"""

from __future__ import annotations

import numpy as np
import pytest

from mamp.consensus.graph import algebraic_connectivity, chain_neighbours, laplacian
from mamp.consensus.model import chain_from_lengths_and_directions, global_chords
from mamp.consensus.settings import OvershootSweepSettings, RegulationSettings
from mamp.consensus.simulation import (
    elongations,
    excursions,
    largest_elongation_link,
    length_change_spread,
    overshoot_sweep_starts,
    overshoots,
)
from mamp.repro.config import load_config, scenario_params
from mamp.repro.params import from_params


@pytest.fixture(scope="module")
def config():
    return load_config()


def test_overshoot_is_passing_the_final_value():
    t = np.linspace(0, 10, 200)[:, None]
    monotone = 0.8 + 0.2 * np.exp(-t)                     # from 1.0 down to 0.8, never below
    passing = 0.8 + 0.2 * np.exp(-t) * np.cos(t)          # dips below 0.8 and comes back
    away_first = 0.8 + 0.2 * np.exp(-t) * (1 + 2 * t)     # grows first, then converges from above
    rising = 1.2 - 0.4 * np.exp(-t) * np.cos(t)           # from 0.8 up past 1.2 (final 1.2)
    assert overshoots(monotone, 0.8)[0] == 0.0
    assert overshoots(passing, 0.8)[0] == pytest.approx(0.2 * np.max(-np.exp(-t) * np.cos(t)) / 0.8, rel=1e-12)
    assert overshoots(away_first, 0.8)[0] == 0.0
    assert excursions(away_first, 0.8)[0] > 0.0          # the former reading counts it
    assert overshoots(rising, 1.2)[0] > 0.0


def test_largest_elongation_link():
    lengths = np.array([[1.0, 1.0, 1.0], [0.9, 1.1, 1.3], [0.8, 1.05, 1.1]])
    assert np.allclose(elongations(lengths), [0.0, 0.1, 0.3])
    assert largest_elongation_link(lengths, 1e-6) == 3
    assert largest_elongation_link(lengths[:, :1], 1e-6) == 0


def _lengths_eq_2_28(chords0: np.ndarray, target: np.ndarray, gain: float, t: np.ndarray) -> np.ndarray:
    """Link lengths (T, N) from Eq. (2.28), vectorized over time; B loads segment N with -K (Eq. 2.5, 2.18)."""
    n = chords0.shape[0]
    lam, u = np.linalg.eigh(laplacian(chain_neighbours(n)))
    e0 = chords0.sum(axis=0) - target
    forcing = np.zeros_like(chords0)
    forcing[-1] = -gain * e0
    c, b = u.T @ chords0, u.T @ forcing                    # (N, 3) mode coefficients
    tt = t[:, None]
    free = np.exp(-lam[None, :] * tt)
    with np.errstate(divide="ignore", invalid="ignore"):
        forced = np.where(np.isclose(lam, gain)[None, :], tt * np.exp(-gain * tt),
                          (np.exp(-gain * tt) - free) / (lam - gain)[None, :])
    modes = free[:, :, None] * c[None] + forced[:, :, None] * b[None]
    chords = np.einsum("ij,tjk->tik", u, modes)
    return np.linalg.norm(chords, axis=2)


def _straight_path_dip(tip0: np.ndarray, target: np.ndarray) -> float:
    """How far the straight tip path of Eq. (2.35) from tip0 to p_d passes inside ||p_d||, relative to it."""
    d = target - tip0
    s = np.clip(-(tip0 @ d) / (d @ d), 0.0, 1.0)
    closest = float(np.linalg.norm(tip0 + s * d))
    return max(0.0, 1.0 - closest / float(np.linalg.norm(target)))


def _sweep_runs(config):
    settings = from_params(OvershootSweepSettings, scenario_params(config, "consensus", "overshoot_sweep"))
    lambda2 = algebraic_connectivity(settings.n_segments)
    for start, (state0, target) in enumerate(overshoot_sweep_starts(settings)):
        chords0 = global_chords(state0)
        target3 = np.array([*target, 0.0])
        for ratio in settings.gain_ratios:
            gain = ratio * lambda2
            t = np.linspace(0.0, settings.horizon_decades * np.log(10) / min(gain, lambda2), 20000)
            yield settings, start, ratio, chords0, target3, _lengths_eq_2_28(chords0, target3, gain, t)


def test_straight_tip_path_makes_the_links_pass_their_final_value_for_k_below_lambda2(config):
    """Evidence for consensus.no_overshoot_below_lambda2 (known failure).

    The tip moves on the straight line of Eq. (2.35) from its start to p_d, whatever K. For
    K << lambda2 the consensus keeps every chord near tip / N, so every length follows
    ||tip(t)|| / N and passes below ||p_d|| / N by the dip of that straight path when it passes
    closer to the base than p_d. That happens for four of the six starts (the Fig. 2.4 start among
    them, 2.2 %); the other two overshoot only as K nears lambda2, where the forced modes of
    Eq. (2.28), weighted K / (lambda_j - K), grow on the leader link.
    """
    rows = list(_sweep_runs(config))
    settings = rows[0][0]
    tol = settings.overshoot_tolerance
    smallest = min(settings.gain_ratios)
    dips = {}
    below_count = 0
    for _, start, ratio, chords0, target, lengths in rows:
        final = float(np.linalg.norm(target)) / settings.n_segments
        assert np.max(np.abs(lengths[-1] - final)) / final < 1e-5          # the run reached Eq. 2.33's limit
        assert np.max(np.abs(lengths[0] - final)) / final > 0.05           # ... from a start away from it
        side = np.sign(lengths[0] - final)
        passed = (side * (final - lengths)).clip(min=0).max(axis=0) / final   # recomputed, not overshoots()
        dip = _straight_path_dip(chords0.sum(axis=0), target)
        dips[start] = dip
        if ratio < 1.0 and np.any(passed > tol):
            below_count += 1
        if ratio == smallest and dip > 0.01:
            # every link passes its final value by about the straight path's dip (within 10 %)
            assert np.allclose(passed, dip, rtol=0.1), (start, passed, dip)
        if ratio < 1.0 and dip > 0.01:
            assert np.all(passed > tol) or np.max(passed) > dip / 2, (start, ratio, passed)
    assert sorted(s for s, d in dips.items() if d > 0.01) == [0, 3, 4, 5]
    assert dips[0] == pytest.approx(0.022, abs=0.001)
    for start in (1, 2):                                                  # no dip: clean at small K ...
        assert dips[start] == 0.0
    clean_small = [r for r in rows if r[1] in (1, 2) and r[2] == smallest]
    for _, start, _, chords0, target, lengths in clean_small:
        final = float(np.linalg.norm(target)) / settings.n_segments
        assert np.all(np.sign(lengths[0] - final) * (final - lengths) <= tol * final)
    near = [r for r in rows if r[1] in (1, 2) and 0.9 <= r[2] < 1.0]     # ... but not near lambda2
    for _, start, _, chords0, target, lengths in near:
        final = float(np.linalg.norm(target)) / settings.n_segments
        passed = (np.sign(lengths[0] - final) * (final - lengths)).clip(min=0).max(axis=0) / final
        assert passed[-1] > 0.05                                          # the leader link, by several %
    # the mechanism's count: every run of the four dipping starts, plus the near-lambda2 runs of the others
    assert 44 <= below_count <= 66


def test_fast_run_passes_final_value_on_every_link_by_eq_2_28(config):
    """Evidence for consensus.two_overshoots_above_lambda2 (known failure).

    With K = 0.764 = 2 lambda2 from the Fig. 2.5 start, the closed form of Eq. (2.28) has links
    4 and 5 (next to the leader) pass their final value by far more than the straight tip path's
    dip (2.2 %), and links 1 to 3 (which follow the mean chord, tip / N) by less than that dip but
    above the numerical tolerance: five links overshoot, two of them by much, so the text's "two"
    counts only the large ones, by a threshold it does not give.
    """
    settings = from_params(RegulationSettings, scenario_params(config, "consensus", "regulation_fast"))
    state0 = chain_from_lengths_and_directions(np.array(settings.initial_lengths_m),
                                               np.deg2rad(settings.initial_directions_deg))
    chords0 = global_chords(state0)
    target = np.array([*settings.target_m, 0.0])
    t = np.linspace(0.0, settings.duration_s, 60001)
    lengths = _lengths_eq_2_28(chords0, target, settings.gain, t)
    final = float(np.linalg.norm(target)) / settings.n_segments
    assert np.max(np.abs(lengths[-1] - final)) / final < 1e-6
    passed = (np.sign(lengths[0] - final) * (final - lengths)).clip(min=0).max(axis=0) / final
    dip = _straight_path_dip(chords0.sum(axis=0), target)
    assert np.all(passed > settings.overshoot_tolerance)
    assert np.all(passed[3:] > 2 * dip)
    assert np.all(passed[:3] < dip)


def test_last_link_contracts_when_the_target_lies_behind_it_and_elongates_when_ahead(config):
    """Evidence for consensus.fifth_link_large_elongation (known failure).

    Only segment N sees the error (Eq. 2.5): its chord moves by -K E plus the consensus pull,
    so for K > lambda2 the last link first changes length along P_N . (p_d - tip_0). From the
    Fig. 2.8 start our target lies behind the last link (that product is negative) and every
    link starts longer than p_d / N: by Eq. (2.28), recomputed here, no link ever grows beyond its
    initial length (link 5 contracts most). With a target ahead of the last link, the same start
    and gain make link 5 the one that elongates most, as in the dissertation.
    """
    settings = from_params(RegulationSettings, scenario_params(config, "consensus", "regulation_fast"))
    state0 = chain_from_lengths_and_directions(np.array(settings.initial_lengths_m),
                                               np.deg2rad(settings.initial_directions_deg))
    chords0 = global_chords(state0)
    tip0 = chords0.sum(axis=0)
    t = np.linspace(0.0, settings.duration_s, 20001)
    ours = np.array([*settings.target_m, 0.0])
    assert chords0[-1] @ (ours - tip0) < 0
    lengths = _lengths_eq_2_28(chords0, ours, settings.gain, t)
    assert np.max(lengths[-1] - lengths[0]) < -0.1 * lengths[0].min()    # the run moved: every link shortened
    assert np.all(lengths.max(axis=0) <= lengths[0] * (1 + settings.overshoot_tolerance))
    assert np.argmin(lengths.min(axis=0)) == settings.n_segments - 1
    ahead = tip0 + 0.01 * chords0[-1] / np.linalg.norm(chords0[-1])       # 1 cm further along the last link
    assert chords0[-1] @ (ahead - tip0) > 0
    lengths_ahead = _lengths_eq_2_28(chords0, ahead, settings.gain, t)
    growth = lengths_ahead.max(axis=0) / lengths_ahead[0] - 1
    assert np.argmax(growth) == settings.n_segments - 1 and growth[-1] > 0.1


def _small_sweep(config, **changes):
    params = scenario_params(config, "consensus", "overshoot_sweep")
    params.update({"gain_ratios": [0.1, 2.0], "random_starts": 1, "samples": 400, "horizon_decades": 6.0}, **changes)
    return from_params(OvershootSweepSettings, params)


def test_overshoot_sweep_counts_and_table(config):
    from mamp.consensus.figures import table_2_overshoot_region
    from mamp.consensus.simulation import simulate_overshoot_sweep

    result = simulate_overshoot_sweep(_small_sweep(config))
    m, a = result.metrics, result.arrays
    assert m["runs"] == 4 and m["starts"] == 2
    assert m["runs_below_lambda2"] == 2 and m["runs_above_lambda2"] == 2
    below = a["gain_ratio"] < 1
    assert m["overshooting_runs_below_lambda2"] == int(np.sum(a["overshooting_links"][below] > 0))
    assert np.all(a["overshoot_per_link"].max(axis=1) == a["overshoot_max_rel"])
    assert m["final_length_max_rel_error"] < 1e-4                       # the runs reached Eq. 2.33's limit
    table = table_2_overshoot_region({"overshoot_sweep": result})
    assert list(table["K/lambda2"][:2]) == [0.1, 2.0] and table["K/lambda2"].iloc[-1] == "no overshoot up to"


@pytest.mark.parametrize(("key", "value", "message"), [
    ("gain_ratios", [], "gain_ratios"),
    ("gain_ratios", [0.5, -1.0], "gain_ratios"),
    ("target_fraction", [0.9, 0.4], "target_fraction"),
    ("overshoot_tolerance", 0.0, "overshoot_tolerance"),
    ("initial_lengths_m", [0.01, 0.01], "initial_lengths_m"),
    ("target_m", [1.0, 0.0], "unreachable"),
])
def test_overshoot_sweep_rejects_bad_input_by_name(config, key, value, message):
    from mamp.repro.errors import ParameterError

    with pytest.raises(ParameterError, match=message):
        _small_sweep(config, **{key: value})


def _regulation(config, scenario: str) -> tuple[RegulationSettings, np.ndarray, np.ndarray]:
    settings = from_params(RegulationSettings, scenario_params(config, "consensus", scenario))
    chords0 = global_chords(chain_from_lengths_and_directions(np.array(settings.initial_lengths_m),
                                                              np.deg2rad(settings.initial_directions_deg)))
    return settings, chords0, np.array([*settings.target_m, 0.0])


def test_length_change_spread_is_zero_for_equal_changes_and_measures_the_largest_gap():
    t = np.linspace(0, 5, 50)[:, None]
    same = 1.0 + 0.3 * (1 - np.exp(-t)) * np.ones((1, 4))            # four links, identical changes
    assert length_change_spread(same, 1.3) == pytest.approx(0.0, abs=1e-15)
    starts = np.array([[1.0, 2.0, 0.5]])                              # different starts, same change: still 0
    assert length_change_spread(starts + 0.2 * (1 - np.exp(-t)), 1.0) == pytest.approx(0.0, abs=1e-15)
    apart = np.hstack([np.ones_like(t), 1.0 + 0.1 * np.sin(t)])       # gap peaks at 0.1 at t = pi / 2
    assert length_change_spread(apart, 0.5) == pytest.approx(0.2, rel=1e-3)


def test_length_change_spread_by_eq_2_28_is_the_start_transient_plus_the_forced_modes(config):
    """Evidence for consensus.similar_length_changes_slow (and its target_ahead row), known failures.

    Recomputed from the closed form of Eq. (2.28), not from the runs: the spread of the length
    changes has the decay of the start's disagreement (the same start with E_0 = 0) and the forced
    modes weighted K / (lambda_j - K) times E_0. From our bent arc, both parts together exceed the
    5 % yardstick at K = 0.0382, while staying several times below the K = 0.764 run's spread, so
    the text's contrast holds as a comparison; from a start whose chords agree (the straight robot
    with the same tip, no start transient) the forced modes alone stay below 5 % (the start decides).
    """
    spreads = {}
    for scenario in ("regulation_slow", "regulation_slow_ahead", "regulation_fast", "regulation_fast_ahead"):
        settings, chords0, target = _regulation(config, scenario)
        t = np.linspace(0.0, settings.duration_s, 40001)
        final = float(np.linalg.norm(target)) / settings.n_segments
        full = length_change_spread(_lengths_eq_2_28(chords0, target, settings.gain, t), final)
        start_only = length_change_spread(_lengths_eq_2_28(chords0, chords0.sum(axis=0), settings.gain, t), final)
        spreads[scenario] = full
        assert start_only < full                                          # the forced modes add to it
        if scenario.startswith("regulation_slow"):
            assert 0.5 * full < start_only < 0.75 * full                  # ... about as much as the start transient
            assert full > settings.large_overshoot_threshold              # above the 5 % yardstick
    assert 0.08 <= spreads["regulation_slow"] <= 0.1
    assert 0.055 <= spreads["regulation_slow_ahead"] <= 0.072
    assert spreads["regulation_fast"] > 5 * spreads["regulation_slow"]
    assert spreads["regulation_fast_ahead"] > 5 * spreads["regulation_slow_ahead"]
    settings, chords0, target = _regulation(config, "regulation_slow_ahead")
    straight = np.tile(chords0.sum(axis=0) / settings.n_segments, (settings.n_segments, 1))
    t = np.linspace(0.0, settings.duration_s, 40001)
    final = float(np.linalg.norm(target)) / settings.n_segments
    assert length_change_spread(_lengths_eq_2_28(straight, straight.sum(axis=0), settings.gain, t), final) < 1e-12
    straight_spread = length_change_spread(_lengths_eq_2_28(straight, target, settings.gain, t), final)
    assert straight_spread < settings.large_overshoot_threshold < spreads["regulation_slow_ahead"]


def test_target_ahead_is_one_link_beyond_the_tip_along_link_5(config):
    for scenario in ("regulation_slow_ahead", "regulation_fast_ahead"):
        settings, chords0, target = _regulation(config, scenario)
        tip0 = chords0.sum(axis=0)
        assert np.allclose(target, tip0 + 0.01 * chords0[-1] / np.linalg.norm(chords0[-1]), atol=1e-15)
        assert chords0[-1] @ (target - tip0) > 0
    reference, reference_chords, _ = _regulation(config, "regulation_fast")
    ahead, ahead_chords, _ = _regulation(config, "regulation_fast_ahead")
    assert np.allclose(reference_chords, ahead_chords) and reference.gain == ahead.gain   # only the target moved


def test_initial_length_rates_match_eq_2_28_and_the_leader_sign_follows_p_n_dot_p_d_minus_tip(config):
    """Eq. (2.19) at t = 0: d||Gp_i||/dt from theory.initial_length_rates equals the slope of Eq. (2.28)'s lengths.

    The leader's rate carries K P_N . (p_d - tip_0) / ||P_N||: with the target ahead of link 5 and K = 0.764
    it starts elongating, with our registered target it starts contracting.
    """
    from mamp.consensus.theory import initial_length_rates

    lap = laplacian(chain_neighbours(5))
    for scenario, sign in (("regulation_fast", -1), ("regulation_fast_ahead", 1)):
        settings, chords0, target = _regulation(config, scenario)
        rates = initial_length_rates(chords0, target, lap, settings.gain)
        h = 1e-6
        lengths = _lengths_eq_2_28(chords0, target, settings.gain, np.array([0.0, h]))
        assert np.allclose(rates, (lengths[1] - lengths[0]) / h, rtol=1e-4, atol=1e-12)
        unforced = initial_length_rates(chords0, chords0.sum(axis=0), lap, settings.gain)
        u = chords0[-1] / np.linalg.norm(chords0[-1])
        assert rates[-1] - unforced[-1] == pytest.approx(settings.gain * u @ (target - chords0.sum(axis=0)), rel=1e-12)
        assert np.allclose(rates[:-1], unforced[:-1])                     # only segment N sees E (Eq. 2.5)
        assert np.sign(rates[-1]) == sign


def test_target_ahead_makes_link_5_elongate_most_and_two_links_overshoot_beyond_5_percent_by_eq_2_28(config):
    settings, chords0, target = _regulation(config, "regulation_fast_ahead")
    t = np.linspace(0.0, settings.duration_s, 60001)
    lengths = _lengths_eq_2_28(chords0, target, settings.gain, t)
    final = float(np.linalg.norm(target)) / settings.n_segments
    assert largest_elongation_link(lengths, settings.overshoot_tolerance) == settings.n_segments
    passed = overshoots(lengths, final)
    assert np.flatnonzero(passed > settings.large_overshoot_threshold).tolist() == [3, 4]


def test_regulation_rejects_a_non_positive_large_overshoot_threshold(config):
    from mamp.repro.errors import ParameterError

    params = scenario_params(config, "consensus", "regulation_fast_ahead")
    params["large_overshoot_threshold"] = 0.0
    with pytest.raises(ParameterError, match="large_overshoot_threshold"):
        from_params(RegulationSettings, params)
