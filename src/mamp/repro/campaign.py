"""Monte-Carlo campaigns: many seeded runs of one study's run function, in batches, aggregated.

A campaign (``campaigns.<name>`` in workflow/config/config.yaml) names a study, one of its
run functions (``mamp.<study>.campaign.RUNNERS``), fixed parameters, named variants (parameters
merged over the fixed ones) and a base seed. Run ``i`` of every variant uses seed ``seed + i``,
so a campaign is reproducible run by run and the variants are compared on the same draws.
The workflow makes one job per batch of runs (``python -m mamp campaign-batch``), writing one
JSON record per run, and one aggregation job (``python -m mamp campaign-aggregate``).

A run that raises (a solver error, a bad draw) or exceeds ``timeout_s`` is recorded as a
failed run (``status`` ``error`` or ``timeout`` with the message): it counts as a non-success
in the aggregate and is never a pipeline error. Success rates carry the Wilson score
interval (Wilson 1927), whose coverage stays close to nominal at rates near 0 and 1, where
the normal approximation does not.
"""

from __future__ import annotations

import importlib
import json
import math
import signal
import time
from collections.abc import Callable, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from mamp.repro.errors import ConfigError, MampError

SIZES = ("small", "full")
STATUSES = ("ok", "error", "timeout")
RESULTS_SUBDIR = "campaigns"
LINESTYLES = ("-", "--", "-.", ":")  # ECDFs of variants that coincide stay visible


@dataclass(frozen=True)
class Runner:
    """One study's campaign run function and what its records mean.

    ``run(params, seed)`` returns one flat mapping of numbers and booleans; ``success`` names
    the boolean key that counts as a success; ``rates`` the boolean keys aggregated as rates
    (with a Wilson interval), ``values`` the numeric keys aggregated as distributions (median,
    quartiles, extremes; NaN entries are left out and counted); ``check(params)`` validates the
    parameters before any job runs (it raises a ParameterError or ConfigError naming the key).
    ``timed`` marks a runner whose records measure time (solve time against Ts): its batch jobs
    claim the whole machine, as the scenarios of a study's ``timed_kinds`` do.
    """

    run: Callable[[Mapping[str, Any], int], Mapping[str, Any]]
    success: str
    rates: tuple[str, ...]
    values: tuple[str, ...]
    check: Callable[[Mapping[str, Any]], None]
    units: Mapping[str, str]
    plotted: tuple[str, ...]  # the values drawn as ECDFs (one panel each)
    description: str = ""
    limits: Mapping[str, tuple[float, str]] = field(default_factory=dict)  # plotted value -> (x, label) on its ECDF
    timed: bool = False


@dataclass(frozen=True)
class Campaign:
    """A campaign from config: which runner, its parameters, variants, seeds and batching."""

    name: str
    study: str
    runner: str
    title: str
    seed: int
    runs: int
    batch: int
    runtime_min: int  # the batch job's time limit on a cluster (a Snakemake resource)
    timeout_s: float
    params: Mapping[str, Any]
    variants: Mapping[str, Mapping[str, Any]]

    def seeds(self) -> list[int]:
        return [self.seed + i for i in range(self.runs)]

    def batches(self) -> int:
        return math.ceil(self.runs / self.batch)

    def batch_seeds(self, index: int) -> list[int]:
        if not 0 <= index < self.batches():
            raise ConfigError(f"campaign {self.name}: batch {index} outside 0..{self.batches() - 1}")
        return self.seeds()[index * self.batch:(index + 1) * self.batch]

    def variant_params(self, variant: str) -> dict[str, Any]:
        if variant not in self.variants:
            raise ConfigError(f"campaign {self.name} has no variant {variant!r}; known: {sorted(self.variants)}")
        return merge(self.params, self.variants[variant])


def merge(base: Mapping[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    """``over`` merged into ``base``, recursively for nested mappings (a list replaces a list)."""
    out = dict(base)
    for key, value in over.items():
        out[key] = merge(out[key], value) if isinstance(value, Mapping) and isinstance(out.get(key), Mapping) else value
    return out


def sized(value: Any, size: str) -> Any:
    """``value`` with every mapping whose keys are exactly ``small`` and ``full`` replaced by its entry at
    ``size`` (recursively): a parameter may differ between the small and the full campaign, as ``runs`` does."""
    if isinstance(value, Mapping):
        if set(value) == set(SIZES):
            return sized(value[size], size)
        return {key: sized(item, size) for key, item in value.items()}
    return value


def campaign_from_config(config: Mapping[str, Any], name: str, size: str | None = None) -> Campaign:
    """The campaign ``name`` at ``size`` (default: the config's ``campaign`` key); per-size parameters
    (``{small: ..., full: ...}``, :func:`sized`) resolved at that size."""
    size = size or config.get("campaign", "small")
    if size not in SIZES:
        raise ConfigError(f"campaign size must be one of {SIZES}, got {size!r}")
    entries = config.get("campaigns", {})
    if name not in entries:
        raise ConfigError(f"no campaign {name!r}; known: {sorted(entries)}")
    entry = entries[name]
    return Campaign(name=name, study=entry["study"], runner=entry["runner"], title=entry["title"],
                    seed=int(entry["seed"]), runs=int(entry["runs"][size]), batch=int(entry["batch"][size]),
                    runtime_min=int(entry["runtime_min"][size]),
                    timeout_s=float(entry["timeout_s"]), params=sized(entry["params"], size),
                    variants={key: sized(value, size) for key, value in entry["variants"].items()})


def get_runner(study: str, name: str) -> Runner:
    """``RUNNERS[name]`` of ``mamp.<study>.campaign`` (a study's campaign module, found by its path)."""
    from mamp.studies import PENDING_STUDIES, STUDY_MODULES

    modules = {**STUDY_MODULES, **PENDING_STUDIES}
    if study not in modules:
        raise ConfigError(f"campaign study {study!r} is not a study; known: {sorted(modules)}")
    try:
        runners = importlib.import_module(modules[study] + ".campaign").RUNNERS
    except ModuleNotFoundError as error:
        raise ConfigError(f"study {study!r} has no campaign module ({error})") from None
    if name not in runners:
        raise ConfigError(f"study {study!r} has no campaign runner {name!r}; known: {sorted(runners)}")
    return runners[name]


def check_campaign(campaign: Campaign) -> None:
    """Validate every variant's parameters with the runner's check, before any job runs."""
    runner = get_runner(campaign.study, campaign.runner)
    if campaign.runs < 1 or campaign.batch < 1:
        raise ConfigError(f"campaign {campaign.name}: runs and batch must be >= 1")
    if not campaign.variants:
        raise ConfigError(f"campaign {campaign.name}: list at least one variant")
    for variant in campaign.variants:
        try:
            runner.check(campaign.variant_params(variant))
        except MampError as error:
            raise ConfigError(f"campaign {campaign.name}, variant {variant}: {error}") from None


def campaign_threads(campaign: Campaign, cores: int) -> int:
    """Cores a batch job of ``campaign`` claims: all of them when its runner measures time, else one."""
    return cores if get_runner(campaign.study, campaign.runner).timed else 1


class RunTimeout(Exception):
    """A run exceeded its campaign's ``timeout_s``."""


@contextmanager
def time_limit(seconds: float):
    """Raise :class:`RunTimeout` in the main thread after ``seconds`` of wall time (SIGALRM)."""

    def expire(_signum, _frame):
        raise RunTimeout(f"run exceeded timeout_s = {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, previous)


def plain(value: Any) -> Any:
    """A JSON value: numpy scalars to Python, non-finite floats to None (read back as NaN)."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if value is None or isinstance(value, str):
        return value
    raise MampError(f"a campaign record holds numbers, booleans and strings only, got {type(value).__name__}")


def run_one(runner: Runner, params: Mapping[str, Any], seed: int, timeout_s: float) -> dict[str, Any]:
    """One run as a record: ``seed``, ``status``, ``error`` and the runner's keys (missing when failed).

    Every exception of the run is caught and recorded; ``cpu_s`` (process CPU time) is kept
    in the batch file for the budget but never aggregated (it differs between machines).
    """
    start = time.process_time()
    record: dict[str, Any] = {"seed": seed, "status": "ok", "error": ""}
    try:
        with time_limit(timeout_s):
            out = runner.run(params, seed)
        missing = sorted({runner.success, *runner.rates, *runner.values} - set(out))
        if missing:
            raise MampError(f"runner returned no {missing}")
        record.update({key: plain(value) for key, value in out.items()})
    except RunTimeout as error:
        record.update(status="timeout", error=str(error))
    except Exception as error:  # noqa: BLE001: any failure of a run is data, not a pipeline error
        record.update(status="error", error=f"{type(error).__name__}: {error}"[:500])
    record["cpu_s"] = time.process_time() - start
    return record


def batch_spec(campaign: Campaign, variant: str, index: int) -> dict[str, Any]:
    """Everything one batch's records depend on (the workflow's rerun trigger): a change of
    another batch, of the run count or of another variant leaves this batch alone."""
    return {"campaign": campaign.name, "study": campaign.study, "runner": campaign.runner, "variant": variant,
            "batch": index, "seeds": campaign.batch_seeds(index), "timeout_s": campaign.timeout_s,
            "params": campaign.variant_params(variant)}


def run_batch(spec: Mapping[str, Any]) -> dict[str, Any]:
    """The records of one batch (:func:`batch_spec`): every seed, one record each."""
    runner = get_runner(spec["study"], spec["runner"])
    runner.check(spec["params"])
    records = [run_one(runner, spec["params"], int(seed), float(spec["timeout_s"])) for seed in spec["seeds"]]
    return {"campaign": spec["campaign"], "variant": spec["variant"], "batch": spec["batch"], "runs": records}


def batch_path(root: Path, campaign: str, size: str, variant: str, index: int) -> Path:
    return root / RESULTS_SUBDIR / campaign / size / variant / f"batch_{index:04d}.json"


def write_batch(payload: Mapping[str, Any], path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(payload, indent=1, sort_keys=True, allow_nan=False) + "\n")
    tmp.replace(path)  # whole or absent: a killed job never leaves half a record


def read_batches(paths: Sequence[Path]) -> pd.DataFrame:
    """Every run record of the batch files, one row per run (``variant`` added)."""
    rows = []
    for path in paths:
        payload = json.loads(Path(path).read_text())
        rows += [{"variant": payload["variant"], **record} for record in payload["runs"]]
    return pd.DataFrame(rows)


def campaign_cpu_seconds(results_root: Path, campaign: str, size: str) -> float:
    """CPU seconds of every run in a campaign's batch files (budget only; never aggregated)."""
    files = sorted((results_root / RESULTS_SUBDIR / campaign / size).glob("*/batch_*.json"))
    return float(sum(r.get("cpu_s", 0.0) for f in files for r in json.loads(f.read_text())["runs"]))


def wilson_interval(successes: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion (95 % for the default z).

    ``(p + z^2/2n -/+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)`` with ``p = successes / n``.
    """
    if n <= 0:
        return float("nan"), float("nan")
    if not 0 <= successes <= n:
        raise ValueError(f"successes = {successes} outside 0..{n}")
    p = successes / n
    denominator = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denominator
    low, high = max(0.0, centre - half), min(1.0, centre + half)
    return (0.0 if successes == 0 else low), (1.0 if successes == n else high)  # exact ends, no rounding


def run_table(records: pd.DataFrame, runner: Runner, variants: Sequence[str]) -> pd.DataFrame:
    """The runs in a fixed order (variant as configured, then seed), with the aggregated columns only."""
    columns = ["variant", "seed", "status", "error", runner.success, *runner.rates, *runner.values]
    columns = list(dict.fromkeys(columns))
    frame = records.reindex(columns=columns)
    frame["variant"] = pd.Categorical(frame["variant"], categories=list(variants), ordered=True)
    frame = frame.sort_values(["variant", "seed"], kind="stable").reset_index(drop=True)
    frame["variant"] = frame["variant"].astype(str)
    return frame


def _as_bool(series: pd.Series) -> pd.Series:
    return series.map(lambda v: bool(v) if isinstance(v, (bool, np.bool_)) else False)


def aggregate(runs: pd.DataFrame, runner: Runner, variants: Sequence[str]) -> pd.DataFrame:
    """One row per variant: counts, the success and other rates with Wilson 95 % intervals, value quantiles.

    A failed run (error, timeout) counts in every rate's denominator as a non-event of the
    success (a failed run did not succeed) but is left out of the other rates' numerators and
    of the distributions, whose counts of finite values are given.
    """
    rows = []
    for variant in variants:
        sub = runs[runs["variant"] == variant]
        ok = sub["status"] == "ok"
        row: dict[str, Any] = {"variant": variant, "runs": len(sub), "completed": int(ok.sum()),
                               "errors": int((sub["status"] == "error").sum()),
                               "timeouts": int((sub["status"] == "timeout").sum())}
        for key in dict.fromkeys([runner.success, *runner.rates]):
            hits = int(_as_bool(sub[key]).sum())
            low, high = wilson_interval(hits, len(sub))
            row.update({f"{key}_count": hits, f"{key}_rate": hits / len(sub) if len(sub) else float("nan"),
                        f"{key}_ci_low": low, f"{key}_ci_high": high})
        for key in runner.values:
            values = pd.to_numeric(sub.loc[ok, key], errors="coerce").to_numpy(dtype=float)
            values = values[np.isfinite(values)]
            quantiles = np.quantile(values, [0.0, 0.25, 0.5, 0.75, 1.0]) if values.size else [float("nan")] * 5
            row.update({f"{key}_n": int(values.size), f"{key}_min": quantiles[0], f"{key}_q25": quantiles[1],
                        f"{key}_median": quantiles[2], f"{key}_q75": quantiles[3], f"{key}_max": quantiles[4]})
        rows.append(row)
    return pd.DataFrame(rows)


def compact_summary(summary: pd.DataFrame, runner: Runner) -> pd.DataFrame:
    """The summary for reading: success rate with its interval, each rate as a count, value medians [q25, q75]."""
    out = pd.DataFrame({"variant": summary["variant"], "runs": summary["runs"],
                        "failed runs": summary["errors"] + summary["timeouts"]})
    key = runner.success
    out[f"{key} (95 % CI)"] = [f"{r:.3f} [{lo:.3f}, {hi:.3f}]" for r, lo, hi in
                               zip(summary[f"{key}_rate"], summary[f"{key}_ci_low"], summary[f"{key}_ci_high"])]
    for rate in runner.rates:
        if rate != key:
            out[rate] = [f"{c} ({r:.3f})" for c, r in zip(summary[f"{rate}_count"], summary[f"{rate}_rate"])]
    for value in runner.plotted:
        unit = runner.units.get(value, "")
        out[f"{value} median [q25, q75]" + (f" {unit}" if unit else "")] = [
            f"{m:.4g} [{a:.4g}, {b:.4g}] (n = {n})" for m, a, b, n in
            zip(summary[f"{value}_median"], summary[f"{value}_q25"], summary[f"{value}_q75"], summary[f"{value}_n"])]
    return out


CLAIM_PREFIX = "campaign."  # a claim's scenario ``campaign.<name>`` reads the campaign's aggregate metrics


def campaign_folder(results_root: Path, name: str) -> Path:
    """``results/campaigns/<name>/``: the aggregate's ``metrics.json`` and ``provenance.json`` (claims read them)."""
    return results_root / RESULTS_SUBDIR / name


def summary_metrics(summary: pd.DataFrame, size: str) -> dict[str, Any]:
    """The summary as flat claim metrics ``<variant>.<column>`` (numbers; NaN as None), with the size."""
    metrics: dict[str, Any] = {"size": size}
    for _, row in summary.iterrows():
        for column, value in row.items():
            if column not in ("variant", "size"):
                metrics[f"{row['variant']}.{column}"] = plain(value)
    return metrics


def write_campaign_metrics(summary: pd.DataFrame, size: str, entry: Mapping[str, Any], folder: Path) -> list[Path]:
    """``metrics.json`` (:func:`summary_metrics`) and ``provenance.json`` whose ``params_hash`` is that of the
    campaign's config entry (both sizes: a claim's band is written for the campaign, whichever size ran)."""
    from mamp.repro.config import params_hash

    folder.mkdir(parents=True, exist_ok=True)
    metrics, provenance = folder / "metrics.json", folder / "provenance.json"
    metrics.write_text(json.dumps(summary_metrics(summary, size), indent=1, sort_keys=True, allow_nan=False) + "\n")
    provenance.write_text(json.dumps({"params_hash": params_hash(entry), "params": dict(entry), "size": size},
                                     indent=1, sort_keys=True, default=str) + "\n")
    return [metrics, provenance]


def ecdf(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sorted finite values and their empirical CDF ``i / n`` (i = 1..n)."""
    values = np.sort(values[np.isfinite(values)])
    return values, np.arange(1, values.size + 1) / max(values.size, 1)


def success_line(summary: pd.DataFrame, runner: Runner, variants: Sequence[str], title: str) -> str:
    """``success = <rule>; result: <variant> k/n, ...``: the rule the title states and what the runs did, from the
    summary (a title ``<what>: <rule>`` gives the rule; else the success key names it)."""
    rule = title.rsplit(": ", 1)[1] if ": " in title else runner.success.replace("_", " ")
    counts = []
    for variant in variants:
        row = summary[summary["variant"] == variant].iloc[0]
        counts.append(f"{variant} {int(row[f'{runner.success}_count'])}/{int(row['runs'])}")
    lines, line = [], f"success = {rule} ({runner.success}); result:"
    for count in counts:        # wrapped, so that the suptitle stays inside the figure
        if len(line) + len(count) > 95:
            lines.append(line)
            line = " "
        line += f" {count}," if count != counts[-1] else f" {count}"
    return "\n".join(lines + [line.rstrip(",")])


ECDF_MARKERS_UP_TO = 2   # an ECDF of one or two points is a step too short to see: its points get markers


def campaign_figure(runs: pd.DataFrame, summary: pd.DataFrame, runner: Runner, variants: Sequence[str], title: str):
    """Rates with Wilson 95 % intervals (left) and the ECDF of each plotted value per variant.

    Returns the figure and the plotted data (one row per rate bar and per ECDF step, and one ``note`` row per
    variant with its success count, the suptitle's result). The suptitle states the success rule and the result
    k/n of every variant, from the summary; a bar of height 0 is labelled with its count (0/n), so that an
    empty rate is read, not guessed; an ECDF of one or two points is drawn with markers. A variant whose runs failed
    (error, timeout) says how many in its legend entry.
    """
    from mamp.repro.style import NOTE, PALETTE, Mark, new_figure, with_marks

    panels = 1 + len(runner.plotted)
    fig, axes = new_figure(ncols=panels, figsize=(3.9 * panels, 3.9))
    axes = np.atleast_1d(axes)
    rate_keys = list(dict.fromkeys([runner.success, *runner.rates]))
    width = 0.8 / max(len(variants), 1)
    rows = []
    notes = []
    for j, variant in enumerate(variants):
        row = summary[summary["variant"] == variant].iloc[0]
        failed = int(row["errors"] + row["timeouts"])
        label = f"{variant} (n = {int(row['runs'])}" + (f", {failed} failed runs)" if failed else ")")
        x = np.arange(len(rate_keys)) + (j - (len(variants) - 1) / 2) * width
        rate = np.array([row[f"{k}_rate"] for k in rate_keys])
        low = np.array([row[f"{k}_ci_low"] for k in rate_keys])
        high = np.array([row[f"{k}_ci_high"] for k in rate_keys])
        count = np.array([int(row[f"{k}_count"]) for k in rate_keys])
        colour = PALETTE[j % len(PALETTE)]
        axes[0].bar(x, rate, width=width * 0.9, color=colour, alpha=0.75, label=label)
        axes[0].errorbar(x, rate, yerr=[np.clip(rate - low, 0, None), np.clip(high - rate, 0, None)], fmt="none", ecolor="k", capsize=2, lw=0.9)
        for xi, r, hi in zip(x, rate, high):
            if r == 0:      # a bar of height 0 is invisible: its count, above its interval, says it is there and empty
                axes[0].annotate(f"0/{int(row['runs'])}", (xi, hi), xytext=(0, 3), textcoords="offset points",
                                 ha="center", va="bottom", rotation=90, fontsize=6.5, color=colour)
        rows += [{"panel": "rates", "variant": variant, "quantity": k, "x": float(k_i), "y": r, "ci_low": lo,
                  "ci_high": hi, "count": c, "runs": int(row["runs"]), "value_printed": bool(r == 0)}
                 for k_i, (k, r, lo, hi, c) in enumerate(zip(rate_keys, rate, low, high, count))]
        notes.append(Mark(NOTE, f"{variant}: {runner.success} {count[0]}/{int(row['runs'])}", value=float(count[0]),
                          unit=f"of {int(row['runs'])} runs", who=variant, panel="suptitle"))
        ok = runs[(runs["variant"] == variant) & (runs["status"] == "ok")]
        for p, key in enumerate(runner.plotted, start=1):
            values, cdf = ecdf(pd.to_numeric(ok[key], errors="coerce").to_numpy(dtype=float))
            few = 0 < values.size <= ECDF_MARKERS_UP_TO
            axes[p].step(values, cdf, where="post", color=colour, label=label, ls=LINESTYLES[j % len(LINESTYLES)],
                         marker="o" if few else None, ms=5, mfc="none")
            rows += [{"panel": key, "variant": variant, "quantity": key, "x": v, "y": c, "marker": few}
                     for v, c in zip(values, cdf)]
    axes[0].set_xticks(np.arange(len(rate_keys)), [k.replace("_", " ") for k in rate_keys], rotation=20, ha="right")
    axes[0].set_ylim(0.0, 1.05)
    axes[0].set_ylabel("rate (bars: Wilson 95 % interval)")
    axes[0].set_title("rates per run (0/n: an empty bar)", fontsize=9)
    for p, key in enumerate(runner.plotted, start=1):
        unit = runner.units.get(key, "")
        axes[p].set_xlabel(quantity_label(key, unit))
        axes[p].set_ylabel("fraction of completed runs <= x")
        axes[p].set_ylim(0.0, 1.02)
        axes[p].set_title(f"ECDF of {quantity_label(key, unit).split(' [')[0]}", fontsize=9)
        if key in runner.limits:
            x, text = runner.limits[key]
            axes[p].axvline(x, color="k", lw=0.9, ls=":")
            axes[p].annotate(text, (x, 0.03), xytext=(3, 0), textcoords="offset points", fontsize=7, rotation=90,
                             va="bottom")
    handles, labels = axes[0].get_legend_handles_labels()
    head = title.rsplit(": ", 1)[0] if ": " in title else title
    fig.suptitle(f"{head}\n{success_line(summary, runner, variants, title)}", fontsize=9)
    fig.legend(handles, labels, loc="outside lower center", ncol=min(len(variants), 4), fontsize=7)
    return fig, with_marks(pd.DataFrame(rows), notes)


def quantity_label(key: str, unit: str) -> str:
    """``min_clearance_m`` with unit m -> ``min clearance [m]`` (the unit suffix of the key dropped)."""
    words = key.split("_")
    if unit and words[-1] == unit:
        words = words[:-1]
    return " ".join(words) + (f" [{unit}]" if unit else "")
