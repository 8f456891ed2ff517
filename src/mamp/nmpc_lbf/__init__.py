"""Sec. 3.5: decentralized NMPC with a barrier function learned online from LiDAR (NMPC-LBF).

Salimi Lafmejani, dissertation Sec. 3.5: every robot runs its own NMPC (Eq. 3.105: loss 3.96, the
modified unicycle 3.94, CBC 3.98 with gamma(h) = beta h) on a barrier that a tanh network
(Eq. 3.102-3.103) learns online from the robot's LiDAR (samples Eq. 3.100, labels Eq. 3.101,
Algorithms 6-7). Shared pieces: the LiDAR :mod:`mamp.robots.lidar`, the network and its CBC
:mod:`mamp.nmpc.learned`, the engine :mod:`mamp.nmpc`.

Entry points: :func:`simulate_lbf` and ``STUDY``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from mamp.nmpc_lbf.settings import lbf_from_params
from mamp.nmpc_lbf.simulation import simulate_lbf
from mamp.repro.results import SimulationResult
from mamp.repro.study import Study

__all__ = ["STUDY", "simulate_lbf"]


def run_lbf(params: Mapping[str, Any]) -> SimulationResult:
    return simulate_lbf(lbf_from_params(params))


STUDY = Study(
    id="nmpc_lbf",
    section="3.5",
    title="Pose stabilization of multiple nonholonomic robots with static and dynamic obstacle avoidance (NMPC-LBF)",
    kinds={"lbf": run_lbf},
    figures=(),
)
