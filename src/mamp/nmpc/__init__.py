"""The NMPC engine shared by Sec. 3.3, 3.4 and 3.5 (CasADi + IPOPT).

- :mod:`mamp.nmpc.ocp`: the problem from pluggable pieces (dynamics, costs,
  constraints), every changing number a named parameter; multiple or single shooting.
- :mod:`mamp.nmpc.solver`: :class:`NmpcController`, built once, warm-started (Algorithm 3),
  with the reference (Algorithm 1) and a tuned IPOPT configuration and a safe fallback.
- :mod:`mamp.nmpc.closed_loop`: the loop of Algorithms 1-2 against a separate plant.

- :mod:`mamp.nmpc.structured`: the stage layout, FATROP and a Gauss-Newton SQP / real-time iteration
  with HPIPM (structure-exploiting alternatives to IPOPT).
- :mod:`mamp.nmpc.barriers`: control barrier conditions (Sec. 3.4), continuous or discrete form.
- :mod:`mamp.nmpc.obstacle_distance`: the plain distance rows of Eq. 3.68 on circular obstacles
  (:class:`ObstacleDistance`, interchangeable with :class:`ObstacleCbc`).
- :mod:`mamp.nmpc.learned`: the barrier learned from LiDAR (Sec. 3.5), its constraint :class:`LearnedBarrierCbc`.
- :mod:`mamp.nmpc.distributed`: one NLP per robot against its neighbours' plans (:class:`NeighbourDistance`).

Every name of ``__all__`` is listed, with a link to its entry, under *Exports* on the API page.

Bad input raises :class:`ParameterError` (a ``ValueError``) naming the parameter.

A new study plugs in by writing a piece: a class with ``parameters(n_agents, horizon)``
(name -> shape) and ``expression(ctx)`` (a cost) or ``build(ctx)`` (constraint rows and
their bounds); see :class:`~mamp.nmpc.ocp.PairwiseDistance`.
"""

from mamp.nmpc.barriers import FORMS as CBC_FORMS
from mamp.nmpc.barriers import ObstacleCbc, RobotRobotCbc, barrier_condition, cbc_row, check_beta
from mamp.nmpc.closed_loop import (ClosedLoopLog, pairwise_min_distance, pairwise_min_distance_continuous,
                                   resolve_plant, run_closed_loop)
from mamp.nmpc.ocp import (
    EULER_UNICYCLE,
    EXACT_UNICYCLE,
    PREDICTION_MODELS,
    Constraint,
    Context,
    Cost,
    Dynamics,
    OcpSpec,
    PairwiseDistance,
    QuadraticCost,
    TerminalCost,
    build,
    euler_unicycle_step,
    exact_unicycle_step,
    linear_dynamics,
    offset_unicycle,
    unicycle_rhs,
)
from mamp.nmpc.distributed import NeighbourDistance
from mamp.nmpc.learned import LearnedBarrierCbc
from mamp.nmpc.obstacle_distance import ObstacleDistance
from mamp.nmpc.solver import (SOLVERS, NmpcController, SolverConfig, StallPolicy, StepSolution, fatrop_config,
                              reference_config, rti_config, tuned_config)
from mamp.nmpc.structured import GaussNewtonSqp, StagedNlpSolver, stage_layout
from mamp.repro.errors import ParameterError

__all__ = ["SOLVERS", "StallPolicy", "fatrop_config", "rti_config", "GaussNewtonSqp", "StagedNlpSolver",
           "stage_layout", "CBC_FORMS", "Constraint", "Cost", "LearnedBarrierCbc", "NeighbourDistance", "ObstacleCbc", "ObstacleDistance", "ParameterError", "RobotRobotCbc", "barrier_condition", "cbc_row", "check_beta",
           "offset_unicycle", "unicycle_rhs", "resolve_plant", "ClosedLoopLog", "Context", "Dynamics", "EULER_UNICYCLE", "EXACT_UNICYCLE", "NmpcController", "OcpSpec",
           "PREDICTION_MODELS", "exact_unicycle_step",
           "PairwiseDistance", "QuadraticCost", "SolverConfig", "StepSolution", "TerminalCost", "build",
           "euler_unicycle_step", "linear_dynamics", "pairwise_min_distance", "pairwise_min_distance_continuous",
           "reference_config", "run_closed_loop", "tuned_config"]
