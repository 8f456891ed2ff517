"""A barrier function learned online from LiDAR (Sec. 3.5.2): data, the tanh MLP, and the same MLP in CasADi.

- Data (Algorithm 7): samples along every ray at ``d_{r,s} = d_max s / S`` (Eq. 3.100) labelled
  ``h = |d_{r,s} - d_{r,lidar}| - delta`` (Eq. 3.101); or ``h = d_{r,lidar} - margin - d_{r,s}`` on the
  samples of the band around each return only (``label="script"``, ``sampling="band"``); or, beyond the
  dissertation, ``h = min_j ||x_{r,s} - q_j|| - delta``, the distance to the nearest return q_j of the scan
  (``label="nearest_return"``), which is negative within delta of a return in every direction, so it has the
  sideways margin Eq. 3.101 lacks (a sample beside an obstacle, on a ray that misses it, is labelled safe
  there).
- The author's script's own sampling, test for test (:func:`script_training_set`, the replay
  ``mamp.nmpc_lbf.author``): the grid ``linspace(0, d_max, S)``, the ray angles ``linspace(0, 2 pi, R)``
  (or the scan's own), its two sample tests ``d < d_lidar - b and d > d_lidar + b`` (safe, never true)
  and ``d_lidar - b < d < d_lidar + b`` (unsafe), an empty ray read as a return at d_max.
- The network (Eq. 3.102): fully connected, tanh on every hidden node, 2 inputs (a position in the
  world frame); the output node is affine (Eq. 3.101's labels reach d_max - delta, beyond tanh's
  range: see paper/errata.yaml) or, as Eq. 3.102 prints it and the author's script builds it, tanh
  (``MlpLayout(output="tanh")``). It is trained in torch (float64, one thread, seeded), incrementally:
  the weights and the Adam moments are carried from one control step to the next.
- The same network as a CasADi expression of a position and a weight vector (Eq. 3.102 forward,
  Eq. 3.103's gradient by CasADi's algorithmic differentiation): the weights are NLP parameters,
  so the NLP is built once per robot and only its parameter vector changes.
- :class:`LearnedBarrierCbc`, the constraint piece of Eq. (3.105) with gamma(h) = beta h.

torch is imported only where a network is trained (it is the extra ``learning``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import casadi as ca
import numpy as np

from mamp.nmpc.barriers import FORMS as CBC_FORMS
from mamp.nmpc.barriers import barrier_condition, check_beta
from mamp.repro.errors import ParameterError, require_int_at_least, require_positive
from mamp.robots.lidar import Scan, ray_distances

LABELS = ("eq_3_101", "script", "nearest_return")
DENSE_RAYS = 720   # rays of the noise-free nearest-return field (label_field): the returns every 0.5 degrees
SAMPLINGS = ("full", "band")
DTYPES = ("float64", "float32")   # the float32 of Keras, or float64
OUTPUTS = ("affine", "tanh")      # the output node: affine (our reading) or tanh (Eq. 3.102 as printed, the script)
RAY_ANGLES = ("scan", "linspace")   # where a ray's samples are placed: the scan's angles, or linspace(0, 2 pi, R)
SAFE_TESTS = ("as_published", "either_side")   # the script's safe-sample test, and its repair
EMPTY_RAYS = ("at_range", "dropped")           # an empty ray: a return at d_max (the script), or no samples


# --------------------------------------------------------------------------- data (Eq. 3.100-3.101)

def sample_distances(range_m: float, n_samples: int) -> np.ndarray:
    """``d_{r,s} = d_max s / S``, s = 1..S (Eq. 3.100)."""
    require_positive("range_m", range_m)
    require_int_at_least("n_samples", n_samples, 1)
    return range_m * np.arange(1, n_samples + 1) / n_samples


def sample_positions(scan: Scan, distances: np.ndarray) -> np.ndarray:
    """``x_{r,s} = x_c + R_z(theta) d_{r,s} [cos alpha_r, sin alpha_r]`` (Eq. 3.100): (R, S, 2), world frame."""
    return scan.pose[:2] + scan.directions[:, None, :] * np.asarray(distances)[None, :, None]


def label_eq_3_101(distances: np.ndarray, ranges: np.ndarray, delta: float) -> np.ndarray:
    """``h(x_{r,s}) = |d_{r,s} - d_{r,lidar}| - delta`` (Eq. 3.101): (R, S)."""
    return np.abs(np.asarray(distances)[None, :] - np.asarray(ranges)[:, None]) - delta


def label_script(distances: np.ndarray, ranges: np.ndarray, margin: float) -> np.ndarray:
    """The author's script: ``d_{r,lidar} - margin - d_{r,s}`` (positive before the return, negative past it)."""
    return np.asarray(ranges)[:, None] - margin - np.asarray(distances)[None, :]


def label_nearest_return(points: np.ndarray, returns: np.ndarray, range_m: float, delta: float) -> np.ndarray:
    """``h(x) = min_j ||x - q_j|| - delta`` over the scan's returns q_j (beyond the dissertation), capped at
    ``d_max - delta`` (Eq. 3.101's largest label); no return at all: ``d_max - delta`` everywhere. Shape of
    ``points`` without its last axis."""
    points = np.asarray(points, dtype=float)
    returns = np.asarray(returns, dtype=float).reshape(-1, 2)
    cap = range_m - delta
    if not len(returns):
        return np.full(points.shape[:-1], cap)
    d = np.linalg.norm(points[..., None, :] - returns, axis=-1).min(axis=-1)
    return np.minimum(d - delta, cap)


def scan_returns(scan: Scan) -> np.ndarray:
    """The world-frame points where the scan's rays returned (H, 2)."""
    hits = scan.hits
    return scan.pose[:2] + scan.directions[hits] * scan.ranges[hits, None]


def linspace_ray_angles(n_rays: int) -> np.ndarray:
    """The author's script's ray angles ``linspace(0, 2 pi, R)``: R angles 2 pi r / (R - 1), r = 0..R-1.

    The first and the last are the same direction (0 and 2 pi), so R angles give R - 1 directions, spaced
    2 pi / (R - 1) instead of the 2 pi / R of Fig. 3.48 (Eq. 3.100's alpha_r = 2 pi r / R).
    """
    require_int_at_least("n_rays", n_rays, 2)
    return np.linspace(0.0, 2 * np.pi, n_rays)


@dataclass(frozen=True)
class ScriptSamples:
    """One scan through the script's sampler: the inputs (N, 2), labels (N,), and what each sample is."""

    x: np.ndarray
    h: np.ndarray
    safe: np.ndarray          # (N,) the sample passed the safe test (else the unsafe one)
    ray: np.ndarray           # (N,) index of its ray
    distance: np.ndarray      # (N,) its distance from the sensor d_s


def script_training_set(pose: np.ndarray, ranges: np.ndarray, scan_angles: np.ndarray, range_m: float,
                        n_samples: int, margin: float, safe_test: str = "as_published",
                        empty_rays: str = "at_range", ray_angles: str = "linspace") -> ScriptSamples:
    """The author's script's version of Algorithm 7 (Eqs. 3.100-3.101), test for test.

    Grid ``d_s = linspace(0, d_max, S)`` (Eq. 3.100 has d_max s / S, s = 1..S); ray r placed along
    ``theta + A_r`` with ``A = linspace(0, 2 pi, R)`` (``ray_angles="linspace"``, the script) or the scan's
    own angles (``"scan"``); label ``d_lidar - b - d_s`` (b: the margin, the script's ``bound``) on every
    sample kept. Kept: the "safe" test ``d_s < d_lidar - b and d_s > d_lidar + b`` (``safe_test=
    "as_published"``: no number passes both, so no sample is safe) or its repair ``d_s < d_lidar - b or
    d_s > d_lidar + b`` (``"either_side"``: the samples off the band, before and beyond the return); and the
    "unsafe" test ``d_lidar - b < d_s < d_lidar + b`` (strict, so every unsafe label lies in (-2b, 0)).
    A ray without a return reads d_max (the script maps inf to d_max; ``empty_rays="at_range"``), so its
    band [d_max - b, d_max] is a ring of unsafe labels at the edge of the range; ``"dropped"`` keeps no
    sample of an empty ray.
    """
    for name, value, allowed in (("safe_test", safe_test, SAFE_TESTS), ("empty_rays", empty_rays, EMPTY_RAYS),
                                 ("ray_angles", ray_angles, RAY_ANGLES)):
        if value not in allowed:
            raise ParameterError(f"{name} must be one of {allowed}, got {value!r}")
    require_positive("range_m", range_m)
    require_positive("margin", margin)
    require_int_at_least("n_samples", n_samples, 2)
    pose = np.asarray(pose, dtype=float).reshape(3)
    d_lidar = np.minimum(np.asarray(ranges, dtype=float).reshape(-1), range_m)     # inf -> d_max
    n_rays = d_lidar.size
    angles = linspace_ray_angles(n_rays) if ray_angles == "linspace" else np.asarray(scan_angles, dtype=float)
    if angles.shape != (n_rays,):
        raise ParameterError(f"need one scan angle per range, got {angles.shape} for {n_rays} ranges")
    ds = np.linspace(0.0, range_m, n_samples)
    lo, hi = d_lidar[:, None] - margin, d_lidar[:, None] + margin
    if safe_test == "as_published":
        safe = (ds[None, :] < lo) & (ds[None, :] > hi)
    else:
        safe = (ds[None, :] < lo) | (ds[None, :] > hi)
    unsafe = (ds[None, :] > lo) & (ds[None, :] < hi)
    keep = safe | unsafe
    if empty_rays == "dropped":
        keep &= (d_lidar < range_m)[:, None]
    world = pose[2] + angles
    directions = np.column_stack([np.cos(world), np.sin(world)])
    points = pose[:2] + directions[:, None, :] * ds[None, :, None]
    labels = d_lidar[:, None] - margin - ds[None, :]
    rays = np.broadcast_to(np.arange(n_rays)[:, None], keep.shape)
    dist = np.broadcast_to(ds[None, :], keep.shape)
    return ScriptSamples(points[keep], labels[keep], safe[keep], rays[keep], dist[keep])


@dataclass(frozen=True)
class SamplingSpec:
    """How one scan becomes a training set: S samples per ray, the label and which samples are kept."""

    n_samples: int                 # S (Sec. 3.5.2: 50)
    delta_m: float                 # delta of Eq. (3.101) (0.2 m); for the script label, its margin
    label: str = "eq_3_101"        # LABELS: "eq_3_101", "script" or "nearest_return"
    sampling: str = "full"         # "full": every sample of Eq. (3.100); "band": |d - d_lidar| <= band of hit rays
    band_half_width_m: float = 0.3

    def __post_init__(self) -> None:
        require_int_at_least("n_samples", self.n_samples, 1)
        require_positive("delta_m", self.delta_m)
        require_positive("band_half_width_m", self.band_half_width_m)
        if self.label not in LABELS:
            raise ParameterError(f"label must be one of {LABELS}, got {self.label!r}")
        if self.sampling not in SAMPLINGS:
            raise ParameterError(f"sampling must be one of {SAMPLINGS}, got {self.sampling!r}")


def training_set(scan: Scan, spec: SamplingSpec) -> tuple[np.ndarray, np.ndarray]:
    """Algorithm 7: the inputs X_s (N, 2) and labels H_s (N,) of one scan."""
    if spec.delta_m >= scan.range_m:
        raise ParameterError(f"delta_m = {spec.delta_m} must be smaller than the LiDAR range d_max = {scan.range_m}")
    d = sample_distances(scan.range_m, spec.n_samples)
    x = sample_positions(scan, d)
    if spec.label == "eq_3_101":
        h = label_eq_3_101(d, scan.ranges, spec.delta_m)
    elif spec.label == "nearest_return":
        h = label_nearest_return(x, scan_returns(scan), scan.range_m, spec.delta_m)
    else:
        h = label_script(d, scan.ranges, spec.delta_m)
    if spec.sampling == "full":
        keep = np.ones(h.shape, dtype=bool)
    else:
        keep = scan.hits[:, None] & (np.abs(d[None, :] - scan.ranges[:, None]) <= spec.band_half_width_m)
    return x[keep], h[keep]


def label_field(points: np.ndarray, origin: np.ndarray, centres: np.ndarray, radii: np.ndarray, range_m: float,
                delta: float, label: str = "eq_3_101") -> np.ndarray:
    """The label of Eq. (3.101) (or the script's) as a field of the plane: the ray from ``origin`` through each point.

    The noise-free ground truth of Proposition 1 at any point (not only on the sample grid): ``rho`` is the
    point's distance from the sensor and ``D`` the range of the ray through it. For ``"nearest_return"`` the
    returns are those of a scan from ``origin`` with DENSE_RAYS rays (the visible obstacle surface within range).
    """
    if label == "nearest_return":
        angles = np.linspace(0.0, 2 * np.pi, DENSE_RAYS, endpoint=False)
        directions = np.column_stack([np.cos(angles), np.sin(angles)])
        ranges = ray_distances(np.asarray(origin, dtype=float)[:2], directions, centres, radii, range_m)
        hits = ranges < range_m
        returns = np.asarray(origin, dtype=float)[:2] + directions[hits] * ranges[hits, None]
        return label_nearest_return(points, returns, range_m, delta)
    points = np.asarray(points, dtype=float)
    rel = points - np.asarray(origin, dtype=float)[:2]
    rho = np.linalg.norm(rel, axis=-1)
    safe = np.where(rho > 0, rho, 1.0)
    directions = rel / safe[..., None]
    directions = np.where((rho > 0)[..., None], directions, np.array([1.0, 0.0]))
    distance = ray_distances(np.asarray(origin, dtype=float)[:2], directions, centres, radii, range_m)
    if label == "eq_3_101":
        return np.abs(rho - distance) - delta
    return distance - delta - rho


def field_gradient(field: Callable[[np.ndarray], np.ndarray], points: np.ndarray, step: float = 1e-5) -> np.ndarray:
    """Central finite differences of a scalar field of the plane at (N, 2) points: (N, 2)."""
    points = np.asarray(points, dtype=float)
    grads = []
    for axis in range(2):
        e = np.zeros(2)
        e[axis] = step
        grads.append((field(points + e) - field(points - e)) / (2 * step))
    return np.stack(grads, axis=-1)


# --------------------------------------------------------------------------- the network (Eq. 3.102-3.103)

@dataclass(frozen=True)
class MlpLayout:
    """A fully connected tanh network: inputs, hidden widths, one affine output."""

    hidden: tuple[int, ...]        # Sec. 3.5.2: (32, 32, 16, 16, 8); the script: (32, 32, 16, 8)
    n_inputs: int = 2
    output: str = "affine"         # the output node: "affine" (our reading) or "tanh" (Eq. 3.102, the script)

    def __post_init__(self) -> None:
        if self.output not in OUTPUTS:
            raise ParameterError(f"output must be one of {OUTPUTS}, got {self.output!r}")
        object.__setattr__(self, "hidden", tuple(int(h) for h in self.hidden))
        if not self.hidden:
            raise ParameterError("hidden must list at least one hidden layer width")
        for width in self.hidden:
            require_int_at_least("hidden", width, 1)
        if self.n_inputs != 2:
            raise ParameterError(f"n_inputs must be 2 (the network of a barrier takes a position [x, y]), "
                                 f"got {self.n_inputs}")

    @property
    def widths(self) -> tuple[int, ...]:
        return (self.n_inputs, *self.hidden, 1)

    @property
    def shapes(self) -> list[tuple[int, int]]:
        """(out, in) of every layer's weight matrix, in order."""
        w = self.widths
        return [(w[i + 1], w[i]) for i in range(len(w) - 1)]

    @property
    def n_weights(self) -> int:
        return sum(o * i + o for o, i in self.shapes)


def mlp_casadi(layout: MlpLayout, x, weights):
    """Eq. (3.102) on CasADi symbols: ``A_l = tanh(W_l A_{l-1} + b_l)``, affine (or tanh) output.

    The weight vector stacks, layer by layer, W_l row by row (torch's ``nn.Linear.weight``) then b_l.
    """
    a, offset = x, 0
    n_layers = len(layout.shapes)
    for index, (out, inp) in enumerate(layout.shapes):
        w = ca.reshape(weights[offset:offset + out * inp], inp, out).T     # row-major (out, in)
        offset += out * inp
        b = weights[offset:offset + out]
        offset += out
        z = ca.mtimes(w, a) + b
        a = z if index == n_layers - 1 and layout.output == "affine" else ca.tanh(z)
    return a


def mlp_functions(layout: MlpLayout) -> tuple[ca.Function, ca.Function]:
    """``h_hat(x, w)`` and ``grad_h_hat(x, w)`` (Eq. 3.103 by algorithmic differentiation) as CasADi functions."""
    x = ca.SX.sym("x", layout.n_inputs)
    w = ca.SX.sym("w", layout.n_weights)
    h = mlp_casadi(layout, x, w)
    return (ca.Function("h_hat", [x, w], [h], ["x", "w"], ["h"]),
            ca.Function("grad_h_hat", [x, w], [ca.gradient(h, x)], ["x", "w"], ["grad"]))


def mlp_numpy(layout: MlpLayout, weights: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Value and gradient of the network at (N, 2) points from the flat weights (NumPy, for diagnostics)."""
    weights = np.asarray(weights, dtype=float)
    if weights.size != layout.n_weights:
        raise ParameterError(f"weights must have {layout.n_weights} entries for {layout}, got {weights.size}")
    a = np.asarray(points, dtype=float).T                     # (in, N)
    jac = np.broadcast_to(np.eye(layout.n_inputs)[:, :, None], (layout.n_inputs, layout.n_inputs, a.shape[1]))
    offset, n_layers = 0, len(layout.shapes)
    for index, (out, inp) in enumerate(layout.shapes):
        w = weights[offset:offset + out * inp].reshape(out, inp)
        offset += out * inp
        b = weights[offset:offset + out]
        offset += out
        z = w @ a + b[:, None]
        jac = np.einsum("oi,ijn->ojn", w, jac)
        if index < n_layers - 1 or layout.output == "tanh":
            a = np.tanh(z)
            jac = jac * (1 - a ** 2)[:, None, :]
        else:
            a = z
    return a[0], jac[0].T


def _torch():
    import torch

    torch.set_num_threads(1)      # one thread: the same sums in the same order, every run
    return torch


def glorot_weights(layout: MlpLayout, seed: int) -> np.ndarray:
    """Keras' default start (Glorot-uniform kernels, zero biases), seeded, as a flat vector."""
    rng = np.random.default_rng(seed)
    parts = []
    for out, inp in layout.shapes:
        bound = np.sqrt(6.0 / (inp + out))
        parts += [rng.uniform(-bound, bound, out * inp), np.zeros(out)]
    return np.concatenate(parts)


class BarrierLearner:
    """The DeepNN of Sec. 3.5.2 trained incrementally (Adam, MSE), warm-started from step to step.

    ``batch_size=None`` is full-batch Adam (one step per epoch). ``dtype`` is the training precision;
    :meth:`weights` are always float64 (the NLP's parameters). ``eps`` is Adam's epsilon (torch's 1e-8;
    Keras' is 1e-7 and enters as 1e-7 / sqrt(1 - beta2^t) beside sqrt(v_hat), a difference far below the gradients').
    """

    def __init__(self, layout: MlpLayout, learning_rate: float, batch_size: int | None, seed: int,
                 dtype: str = "float64", eps: float = 1e-8) -> None:
        torch = _torch()
        if dtype not in DTYPES:
            raise ParameterError(f"dtype must be one of {DTYPES}, got {dtype!r}")
        self.dtype = getattr(torch, dtype)
        self.layout = layout
        require_positive("learning_rate", learning_rate)
        if batch_size is not None:
            require_int_at_least("batch_size", batch_size, 1)
        self.batch_size = batch_size
        layers = []
        for index, (out, inp) in enumerate(layout.shapes):
            layers.append(torch.nn.Linear(inp, out, dtype=self.dtype))
            if index < len(layout.shapes) - 1 or layout.output == "tanh":
                layers.append(torch.nn.Tanh())
        self.model = torch.nn.Sequential(*layers)
        self.set_weights(glorot_weights(layout, seed))
        self.optimizer = torch.optim.Adam(self.model.parameters(), lr=learning_rate, eps=require_positive("eps", eps))
        self.generator = torch.Generator().manual_seed(int(seed))
        self.epochs_done = 0

    def weights(self) -> np.ndarray:
        """The flat weight vector of :func:`mlp_casadi` (W_l row-major, then b_l, layer by layer)."""
        return np.concatenate([p.detach().numpy().astype(float).ravel() for p in self.model.parameters()])

    def set_weights(self, flat: np.ndarray) -> None:
        torch = _torch()
        flat = np.asarray(flat, dtype=float)
        if flat.size != self.layout.n_weights:
            raise ParameterError(f"weights must have {self.layout.n_weights} entries, got {flat.size}")
        offset = 0
        with torch.no_grad():
            for p in self.model.parameters():
                n = p.numel()
                p.copy_(torch.from_numpy(flat[offset:offset + n].reshape(p.shape)).to(self.dtype))
                offset += n

    def fit(self, x: np.ndarray, h: np.ndarray, epochs: int) -> float:
        """``epochs`` passes of Adam over (x, h) (mini-batches drawn by the seeded generator); the last MSE."""
        torch = _torch()
        require_int_at_least("epochs", epochs, 0)
        xt = torch.from_numpy(np.ascontiguousarray(x, dtype=float)).to(self.dtype)
        ht = torch.from_numpy(np.ascontiguousarray(h, dtype=float)).to(self.dtype).reshape(-1, 1)
        n = xt.shape[0]
        if n == 0:
            return float("nan")
        loss_value = float("nan")
        batch = n if self.batch_size is None else min(self.batch_size, n)
        for _ in range(epochs):
            order = torch.randperm(n, generator=self.generator) if batch < n else torch.arange(n)
            for start in range(0, n, batch):
                idx = order[start:start + batch]
                self.optimizer.zero_grad()
                loss = torch.mean((self.model(xt[idx]) - ht[idx]) ** 2)
                loss.backward()
                self.optimizer.step()
                loss_value = float(loss.detach())
            self.epochs_done += 1
        return loss_value

    def value_and_gradient(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The network's value and its input gradient by torch autograd at (N, 2) points."""
        torch = _torch()
        p = torch.from_numpy(np.ascontiguousarray(points, dtype=float)).to(self.dtype).requires_grad_(True)
        out = self.model(p).reshape(-1)
        (grad,) = torch.autograd.grad(out.sum(), p)
        return out.detach().numpy().astype(float), grad.numpy().astype(float)


# --------------------------------------------------------------------------- the constraint (Eq. 3.105)

@dataclass(frozen=True)
class LearnedBarrierCbc:
    """Eq. (3.105)'s CBC with gamma(h) = beta h on the learned barrier: ``grad h_hat(p(k)) . f(x(k), u(k))
    + beta h_hat(p(k)) >= 0`` (continuous form, Eq. 3.98), built by :func:`mamp.nmpc.barriers.barrier_condition`.

    One agent (each robot solves its own NLP), k = 0..steps-1 (``steps=None``: the whole horizon,
    N_s = N_p of Sec. 3.5.2; the author's script: the first N_p / 2); f is the prediction model's
    vector field (the modified unicycle, Eq. 3.94). ``form="discrete"`` is the discrete-time alternative
    of the engine. NLP parameters: ``beta`` (1, 1) and ``mlp_weights`` (n_weights, 1).

    Parameters
    ----------
    layout : MlpLayout
        The network (its weights are the parameter ``mlp_weights``).
    steps : int or None, optional
        Impose the CBC on k = 0..steps-1; None: the whole horizon.
    form : {"continuous", "discrete"}, optional
        The CBC's form.

    Raises
    ------
    ParameterError
        ``steps`` is not an integer >= 1, or an unknown form; at :func:`~mamp.nmpc.ocp.build`, more than one
        agent.

    Examples
    --------
    >>> import numpy as np
    >>> from mamp.nmpc import LearnedBarrierCbc, OcpSpec, QuadraticCost, build, offset_unicycle
    >>> from mamp.nmpc.learned import MlpLayout
    >>> piece = LearnedBarrierCbc(MlpLayout(hidden=(4,)), steps=2)
    >>> spec = OcpSpec(1, 5, 0.1, (QuadraticCost(np.eye(3), np.eye(2)),), (piece,), dynamics=offset_unicycle(0.1))
    >>> build(spec).parameter_slices["mlp_weights"][1]   # 2 x 4 + 4, then 4 x 1 + 1
    (17, 1)
    """

    layout: MlpLayout
    steps: int | None = None
    form: str = "continuous"
    staged = True

    def __post_init__(self) -> None:
        if self.steps is not None:
            require_int_at_least("steps", self.steps, 1)
        if self.form not in CBC_FORMS:
            raise ParameterError(f"form must be one of {CBC_FORMS}, got {self.form!r}")

    def parameters(self, n_agents: int, horizon: int) -> dict[str, tuple[int, int]]:
        """``beta`` and the network's weights.

        Parameters
        ----------
        n_agents, horizon : int
            Agents m and horizon N.

        Returns
        -------
        dict of str to (int, int)
            ``{"beta": (1, 1), "mlp_weights": (n_weights, 1)}``.
        """
        return {"beta": (1, 1), "mlp_weights": (self.layout.n_weights, 1)}

    def check(self, values: Mapping[str, np.ndarray], start: bool = False, n_agents: int = 1) -> None:
        """Refuse a bad beta, or weights of the wrong size or not finite.

        Parameters
        ----------
        values : Mapping of str to array_like
            The named parameter values.
        start : bool, optional
            Unused (no start condition).
        n_agents : int, optional
            Agents m (1).

        Raises
        ------
        ParameterError
            A value out of its domain.
        """
        check_beta(values["beta"], self.form)
        w = np.asarray(values["mlp_weights"], dtype=float)
        if w.size != self.layout.n_weights or not np.all(np.isfinite(w)):
            raise ParameterError(f"mlp_weights must be {self.layout.n_weights} finite numbers, got size {w.size}")

    def build(self, ctx) -> tuple[list, np.ndarray, np.ndarray]:
        """One CBC per step k = 0..steps-1 (:func:`~mamp.nmpc.barriers.barrier_condition`).

        Parameters
        ----------
        ctx : Context
            The symbols of the problem being built (one agent).

        Returns
        -------
        rows : list of casadi.SX
            The CBCs.
        lower, upper : numpy.ndarray
            Their bounds, 0 and +inf.

        Raises
        ------
        ParameterError
            More than one agent.
        """
        if ctx.n_agents != 1:
            raise ParameterError(f"LearnedBarrierCbc is decentralized: one agent per NLP, got n_agents={ctx.n_agents}")
        h_fn, _ = mlp_functions(self.layout)
        weights = ctx.p["mlp_weights"]

        def h(p):
            return h_fn(p, weights)
        steps = ctx.horizon if self.steps is None else min(self.steps, ctx.horizon)
        rows = [barrier_condition(h, ctx, 0, k, ctx.p["beta"], self.form) for k in range(steps)]
        return rows, np.zeros(len(rows)), np.full(len(rows), np.inf)
