"""Command line: run one scenario with overrides, draw figures, check claims, render the report.

    python -m mamp list
    python -m mamp run consensus regulation_fast --set gain=5e-1 --outdir /tmp/k05
    python -m mamp run consensus regulation_slow --outdir /tmp/k05
    python -m mamp figure fig_2_6 --results /tmp/k05     # -> /tmp/k05/figures/fig_2_6.{pdf,png,csv}
    python -m mamp claims --results /tmp/k05             # -> /tmp/k05/tables/{claims,whatif_claims}.{csv,md}
    python -m mamp claims --results /tmp/k05 --study consensus
    python -m mamp report --results /tmp/k05             # a what-if report -> /tmp/k05/report.html
    python -m mamp figure fig_2_6 && python -m mamp claims && python -m mamp check
    python -m mamp report
    python -m mamp new-study formation --title "Formation control" --section 4.1

A results root holds ``<root>/<study>/<scenario>/`` (data.npz, metrics.json, trajectory.csv,
provenance.json); ``results/`` is the registered one. ``run --outdir`` writes one, ``figure``,
``table`` and ``claims --results`` read one and then write their outputs beside it (under
``<results>/figures`` and ``<results>/tables``) unless ``--root`` says where, so a what-if run
never overwrites the registered outputs; ``claims --results`` lists the claims that read the runs present
first, with their value beside the band, and ``report --results`` renders a what-if report into the root.
``--results`` must be an existing folder (it is never created). The workflow rules call the same
commands, so a rule and a hand-run do the same thing.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from mamp.repro import paths, progress
from mamp.repro.config import (
    apply_overrides,
    config_studies,
    did_you_mean,
    load_config,
    parse_yaml,
    scenario_params,
    validate_scenario,
)
from mamp.repro.errors import ConfigError, MampError, ResultsError
from mamp.repro.runtimes import refresh, shipped_file, shipped_run_time
from mamp.repro.provenance import elapsed_seconds, format_duration, provenance_record, run_applicability
from mamp.repro.results import SimulationResult, load_result, save_result, save_table
from mamp.studies import all_studies, find_benchmark, find_figure, find_table, get_study


def parse_overrides(items: Sequence[str]) -> dict[str, object]:
    """``key=value`` pairs; values are read as YAML 1.2 (``5e-1`` and ``1e-8`` are numbers; lists, booleans)."""
    overrides = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise MampError(f"--set expects key=value, got {item!r}")
        try:
            overrides[key.strip()] = parse_yaml(value)
        except Exception as error:  # a YAML syntax error: name the key, not the parser's internals
            raise MampError(f"--set {key.strip()}: cannot read {value!r} as a value ({error})") from None
    return overrides


def personality_settings(name: str, config_path: Path | None) -> dict[str, str]:
    """The environment settings of the configured personality ``name``, which must be those of this process
    (``snakemake sensitivity`` sets them); the user's other variables are recorded, not checked."""
    from mamp.repro.sensitivity import PersonalityError, personalities_from_config

    known = personalities_from_config(load_config(config_path)["sensitivity"])
    if name not in known:
        raise PersonalityError(f"unknown personality {name!r}; config sensitivity.personalities has {sorted(known)}")
    settings = dict(known[name].env)
    unset = {key: value for key, value in settings.items() if os.environ.get(key) != value}
    if unset:
        raise PersonalityError(f"personality {name!r} needs {unset} in the environment, which has "
                               f"{ {key: os.environ.get(key) for key in unset} } (snakemake sensitivity sets them)")
    return settings


def parse_params_json(text: str) -> object:
    """``--params-json``: a JSON object, or the path of a file that holds one (MampError naming which failed)."""
    source = Path(text)
    if not text.lstrip().startswith("{") and source.is_file():
        text = source.read_text()
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        raise MampError(f"--params-json is neither a JSON object nor a file holding one: {error}") from None


def run_scenario(study_id: str, scenario: str, overrides: dict[str, object], config_path: Path | None,
                 outdir: Path | None, params_json: str | None = None, progress_interval_s: float = 10.0,
                 personality: str | None = None, perturb_initial: float = 0.0
                 ) -> tuple[SimulationResult, list[Path]]:
    """Simulate one scenario and save it to ``<outdir>/<study>/<scenario>/``; returns the result and the files.

    The parameters come from the validated config file, or verbatim from ``params_json``
    (the workflow passes the scenario's entry of its own, already validated, config); after
    the overrides they are validated against the scenario's schema, so a wrong type is an
    error naming its key. ``outdir`` is a results root (default ``results/``). A long simulation reports
    its progress on stderr every ``progress_interval_s`` seconds (:mod:`mamp.repro.progress`), and the
    wall time of the simulation is recorded in the provenance (``elapsed_s``).

    The kernels and threads the run used are recorded too (``numeric``). Under a numeric ``personality``
    (:mod:`mamp.repro.sensitivity`, set in the environment) the run stops with an error when a setting did
    not take effect; ``perturb_initial`` > 0 multiplies every float of the study's initial state
    (``Study.initial_state``) by ``1 + perturb_initial u``, u uniform in [-1, 1], seeded by the scenario. The
    provenance keeps the registered parameters and records the perturbation beside them.
    """
    from mamp.repro.sensitivity import PersonalityError, numeric_environment, perturb_initial_state, personality_problems

    if params_json is not None:
        base = parse_params_json(params_json)
        if not isinstance(base, dict):
            raise MampError("--params-json must be a JSON object")
    else:
        base = scenario_params(load_config(config_path), study_id, scenario)
    params = apply_overrides(base, overrides)
    validate_scenario(study_id, scenario, params)
    study = get_study(study_id)
    kind = params.get("kind")
    if kind not in study.kinds:
        raise MampError(f"scenario {scenario!r} has kind {kind!r}; study {study_id!r} knows {sorted(study.kinds)}")
    simulated = params
    if perturb_initial:
        if not study.initial_state:
            raise MampError(f"study {study_id!r} declares no initial state (Study.initial_state) to perturb")
        simulated = perturb_initial_state(params, study.initial_state, perturb_initial, f"{study_id}/{scenario}")
    settings: dict[str, str] = {}
    if personality is not None:  # checked before the run: a personality that did nothing would look robust
        settings = personality_settings(personality, config_path)
        if problems := personality_problems(settings, numeric_environment()):
            raise PersonalityError(f"personality {personality!r}: " + "; ".join(problems))
    start = time.perf_counter()
    with progress.reporting(f"{study_id}/{scenario}", interval_s=progress_interval_s):
        result = study.kinds[kind](simulated)
    elapsed = time.perf_counter() - start
    record = provenance_record(study_id, scenario, params)
    record["overrides"] = overrides
    record["numeric"] = {**numeric_environment(), "personality": personality,
                         "perturb_initial": {"relative": perturb_initial, "keys": list(study.initial_state)}
                         if perturb_initial else None}
    if personality is not None and (problems := personality_problems(settings, record["numeric"])):
        raise PersonalityError(f"personality {personality!r} after the run: " + "; ".join(problems))
    record["elapsed_s"] = round(elapsed, 3)  # wall time of the simulation: `mamp list` shows it
    result = SimulationResult(result.arrays, result.metrics, result.trajectory, record)
    folder = (outdir or paths.results_dir()) / study_id / scenario
    return result, save_result(result, folder)


def load_scenarios(study_id: str, scenarios: Sequence[str], results_root: Path | None) -> dict[str, SimulationResult]:
    """The saved results of ``scenarios`` from ``<results_root>/<study>/<scenario>/``; a clear error names the
    missing ones and the commands that make them. Runs with other parameters than registered are noted on stderr."""
    base = results_root or paths.results_dir()
    missing = [name for name in scenarios if not (base / study_id / name / "data.npz").is_file()]
    if missing:
        hint = "; ".join(f"python -m mamp run {study_id} {name}" + (f" --outdir {base}" if results_root else "")
                         for name in missing)
        raise ResultsError(f"{base} has no results of {', '.join(f'{study_id}/{n}' for n in missing)} "
                           f"(a results root holds <root>/<study>/<scenario>/): run {hint}")
    applies = run_applicability(base)
    for name in scenarios:
        reason = applies(study_id, name)
        if reason:
            print(f"mamp: note: {reason}", file=sys.stderr)
    return {name: load_result(base / study_id / name) for name in scenarios}


def output_root(args: argparse.Namespace) -> Path | None:
    """Where figures/ and tables/ go: ``--root``, else beside ``--results``, else the project (None)."""
    return args.root if args.root is not None else args.results


def expected_run_time(results_root: Path, study_id: str, scenario: str, applies, shipped=None) -> str:
    """The wall time of the scenario's last run in ``results_root`` (its provenance), else the shipped one
    (``paper/run_times.csv``, marked ``(shipped)``), or ``unknown``; ``(other parameters)`` when the local run
    does not match the registered scenario."""
    folder = results_root / study_id / scenario
    seconds = elapsed_seconds(folder)
    if seconds is None:
        measured = shipped(study_id, scenario) if shipped is not None else None
        return "unknown" if measured is None else f"{format_duration(measured)} (shipped)"
    return format_duration(seconds) + (" (other parameters)" if applies(study_id, scenario) else "")


def cmd_list(args: argparse.Namespace) -> int:
    config = load_config(args.config)
    root = args.results or paths.results_dir()
    applies = run_applicability(root, config)
    studies = all_studies()
    shipped = shipped_run_time(shipped_file(), {s.id: config.get(s.id, {}).get("scenarios", {}) for s in studies})
    for study in studies:
        print(f"{study.id}  (Sec. {study.section}) {study.title}")
        for name, params in config.get(study.id, {}).get("scenarios", {}).items():
            kind = f"kind={params['kind']}"
            when = expected_run_time(root, study.id, name, applies, shipped)
            print(f"  scenario  {name:<20} {kind:<16} last run {when}")
        for spec in study.figures:
            print(f"  figure    {spec.name:<20} from {', '.join(spec.scenarios)}")
        for spec in study.tables:
            print(f"  table     {spec.name:<20} from {', '.join(spec.scenarios)}")
        for spec in study.benchmarks:
            print(f"  benchmark {spec.name:<20} {spec.title}")
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    result, written = run_scenario(args.study, args.scenario, parse_overrides(args.set), args.config, args.outdir,
                                   args.params_json, args.progress_interval, args.personality, args.perturb_initial)
    print(f"{args.study}/{args.scenario}: wrote")
    for path in written:
        print(f"  {path}")
    for key, value in result.metrics.items():
        print(f"  {key} = {value}")
    return 0


def cmd_figure(args: argparse.Namespace) -> int:
    study, spec = find_figure(args.name, args.study)
    fig, data = spec.draw(load_scenarios(study.id, spec.scenarios, args.results))
    from mamp.repro.style import save_figure

    for path in save_figure(fig, data, spec.name, output_root(args)):
        print(path)
    return 0


def cmd_table(args: argparse.Namespace) -> int:
    study, spec = find_table(args.name, args.study)
    frame = spec.build(load_scenarios(study.id, spec.scenarios, args.results))
    root = output_root(args)
    csv_path, md_path = paths.table_file(spec.name, "csv", root), paths.table_file(spec.name, "md", root)
    save_table(frame, csv_path, md_path, spec.title)
    print(csv_path)
    print(md_path)
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    _, spec = find_benchmark(args.name, args.study)
    frame = spec.run()
    csv_path, md_path = paths.table_file(spec.name, "csv", args.root), paths.table_file(spec.name, "md", args.root)
    save_table(frame, csv_path, md_path, spec.title)
    print(frame.to_string(index=False))
    return 0


def known_study(name: str, config: dict) -> str:
    """``name`` when it is a study of the config, else a one-line error with the nearest name."""
    studies = config_studies(config)
    if name not in studies:
        raise ConfigError(f"unknown study {name!r}{did_you_mean(name, studies)}; the studies are {', '.join(studies)}")
    return name


def results_folder(results: Path | None) -> Path | None:
    """``--results``, which must be an existing folder (it is never created: a typo would make an empty root)."""
    if results is not None and not results.is_dir():
        raise ResultsError(f"--results {results} is not a folder of results (<study>/<scenario>/): nothing to "
                           "evaluate, and nothing is written")
    return results


def affected_lines(affected, value: str = "what-if value") -> list[str]:
    """The affected claims as an aligned text table: id, band, value (its header ``value``), verdict, status,
    parameters."""
    from mamp.repro.claims import format_value

    head = ("id", "band", value, "verdict", "status", "parameters")
    rows = [(row["id"], row["band"], format_value(row["whatif_value"]), row["verdict"], row["status"],
             row["parameters"]) for _, row in affected.iterrows()]
    widths = [max(len(str(r[k])) for r in [head, *rows]) for k in range(len(head) - 1)]
    return ["  " + "  ".join(str(cell).ljust(width) for cell, width in zip(r, widths)) + "  " + str(r[-1])
            for r in [head, *rows]]


def cmd_claims(args: argparse.Namespace) -> int:
    from mamp.repro.claims import (
        AFFECTED_COLUMNS,
        claims_table,
        kind_counts,
        load_claims,
        others_line,
        reading_claims,
        reading_counts,
        results_lookup,
        status_counts,
        whatif_claims,
        write_claims_table,
    )

    from mamp.studies import tier_studies

    results = results_folder(args.results)
    config = load_config()
    study = known_study(args.study, config) if args.study is not None else None
    tier = (args.tier, tier_studies(config, args.tier))
    if results is None and study is None:  # the registered results: the scorecard's counts
        table = claims_table(load_claims(), results_lookup(None), run_applicability(None), tier)
        for path in write_claims_table(table, output_root(args)):
            print(path)
        print("Dissertation claims:\n" + status_counts(table).to_string())
        for kind in ("identity", "target"):
            print(f"{kind.capitalize()} claims:\n" + kind_counts(table, kind).to_string())
        if len(reading_claims(table)):
            print("Reading rows (repairs and other readings, beside their claims):\n"
                  + reading_counts(table).to_string())
        return 0
    root = results or paths.results_dir()
    table, affected = whatif_claims(root, tier, config)
    written = list(write_claims_table(table, output_root(args)))   # every claim, whatever --study
    if results is not None:   # a what-if: its claims with their values beside claims.csv
        out = output_root(args)
        csv_path, md_path = paths.table_file("whatif_claims", "csv", out), paths.table_file("whatif_claims", "md", out)
        save_table(affected[list(AFFECTED_COLUMNS)], csv_path, md_path,
                   f"Claims on the runs in {root} (bands written for the registered parameters)")
        written += [csv_path, md_path]
    shown = affected if study is None else affected[affected["study"] == study]
    of = f" of {study}" if study is not None else ""
    if len(shown):
        print(f"Claims{of} on the runs in {root} ({len(shown)}; each band was written for the registered "
              "parameters; verdict: the value against the band):")
        print("\n".join(affected_lines(shown, "what-if value" if results is not None else "value")))
    else:
        print(f"No claim{of} reads a run in {root}.")
    print(others_line(table, affected, root, study))
    counts = table["status"].value_counts()
    print(f"{paths.table_file('claims', 'csv', output_root(args))}: {len(table)} claims, "
          + ", ".join(f"{n} {status}" for status, n in counts.items()))
    for path in written:
        print(path)
    return 0


def cmd_sensitivity(args: argparse.Namespace) -> int:
    from mamp.repro.claims import claims_table, load_claims, results_lookup
    from mamp.repro.sensitivity import REFERENCE, sensitivity_plan, write_sensitivity_tables
    from mamp.studies import tier_studies

    config = load_config(args.config)
    studies = tier_studies(config, args.tier)
    plan = sensitivity_plan(config, studies, args.set)
    reference = args.results or paths.results_dir()
    roots = {p.name: reference / "sensitivity" / p.name for p in plan.personalities}
    claims = load_claims()
    tier = (args.tier, studies)
    tables = {name: claims_table(claims, results_lookup(root), run_applicability(root), tier)
              for name, root in {REFERENCE: reference, **roots}.items()}
    written, changed = write_sensitivity_tables(plan, tables, reference, roots, args.root)
    for path in written:
        print(path)
    if changed.empty:
        print(f"sensitivity ({plan.name}): no claim's outcome depends on the personality "
              f"({', '.join(roots)}; measured times aside)")
    else:
        print(f"sensitivity ({plan.name}): {len(changed)} claims change their outcome with the personality:")
        for claim_id in changed["id"]:
            print(f"  {claim_id}")
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    import pandas as pd

    from mamp.repro.claims import (
        cause_counts,
        failed_claims,
        gating_problems,
        machine_dependent_failures,
        not_in_tier,
        not_run_claims,
    )

    table_path = args.table or paths.table_file("claims", "csv")
    if not table_path.is_file():
        print(f"{table_path} is missing: run 'snakemake claims' first", file=sys.stderr)
        return 2
    table = pd.read_csv(table_path, keep_default_na=False)
    if "explained" not in table.columns:
        print(f"{table_path} predates the current checker: run 'snakemake claims' again", file=sys.stderr)
        return 2
    if args.study is not None:
        table = table[table["study"] == known_study(args.study, load_config())]
    counts = table.groupby("kind", sort=False)["status"].value_counts()
    print(f"{len(table)} claims: " + "; ".join(
        f"{kind}: " + ", ".join(f"{n} {status}" for status, n in counts[kind].items())
        for kind in dict.fromkeys(table["kind"])))
    timed = machine_dependent_failures(table)
    known = failed_claims(table)
    known = known[(known["explained"].astype(str) == "True") & ~known["id"].isin(timed["id"])]
    for _, row in known.iterrows():
        cause = row.get("cause", "") or "no cause"
        print(f"  failed ({cause}): {row['id']}: reproduced {row['reproduced']} outside {row['band']}, "
              f"inside the expected {row['expected']}; {row.get('cause_detail', '')}")
    by_cause = cause_counts(table)
    print("failures by cause: " + ", ".join(f"{n} {cause}" for cause, n in by_cause.items())
          + " (only 'dissertation' failures are the dissertation's: [not-Re] findings)")
    for _, row in timed.iterrows():
        print(f"  failed (machine-dependent, not gating): {row['id']}: measured {row['reproduced']} outside "
              f"{row['band']}" + (f"; {row['known_failure']}" if row["known_failure"] else ""))
    left_out = not_in_tier(table)
    if len(left_out):
        print(f"  not judged (not-in-tier, not gating): {len(left_out)} claims of the studies "
              + ", ".join(dict.fromkeys(left_out["study"])) + f": {left_out['not_applicable'].iloc[0]}")
    absent = not_run_claims(table)  # runs not in the results (a what-if root holds a few): one line, not one each
    problems = gating_problems(table[~table.index.isin(absent.index)])
    if len(absent):
        runs = sorted({part.removeprefix("not run: ").removesuffix(" has no results")
                       for text in absent["not_applicable"] for part in str(text).split("; ")})
        problems.append(f"NOT APPLICABLE: {len(absent)} other claims: their runs are not in the results "
                        f"({len(runs)} runs not run, e.g. {', '.join(runs[:3])})")
    for line in problems:
        print(line, file=sys.stderr)
    return 1 if problems else 0


def _campaign(args: argparse.Namespace):
    from mamp.repro.campaign import campaign_from_config, check_campaign

    config = json.loads(args.config_json) if args.config_json else load_config(args.config)
    size = args.size or config.get("campaign", "small")
    campaign = campaign_from_config(config, args.name, size)
    check_campaign(campaign)
    return campaign, size


def cmd_campaign_batch(args: argparse.Namespace) -> int:
    """One batch of a campaign: every run's record (a failed run is a record, not an error)."""
    from mamp.repro.campaign import batch_path, batch_spec, run_batch, write_batch

    if args.spec_json:
        spec, size = json.loads(args.spec_json), args.size or "small"
    else:
        campaign, size = _campaign(args)
        spec = batch_spec(campaign, args.variant, args.index)
    if (spec["campaign"], spec["variant"], spec["batch"]) != (args.name, args.variant, args.index):
        raise MampError(f"--spec-json is batch {spec['batch']} of {spec['campaign']}/{spec['variant']}, not "
                        f"{args.index} of {args.name}/{args.variant}")
    out = args.out or batch_path(paths.results_dir(), args.name, size, args.variant, args.index)
    payload = run_batch(spec)
    write_batch({**payload, "size": size}, out)
    failed = [r for r in payload["runs"] if r["status"] != "ok"]
    print(f"{out}: {len(payload['runs'])} runs, {len(failed)} failed")
    for record in failed:
        print(f"  seed {record['seed']}: {record['status']}: {record['error']}")
    return 0


def cmd_campaign_aggregate(args: argparse.Namespace) -> int:
    """The campaign's runs table, summary table (rates with Wilson intervals) and ECDF figure."""
    from mamp.repro.campaign import (aggregate, campaign_figure, campaign_folder, compact_summary, get_runner,
                                     read_batches, run_table, write_campaign_metrics)
    from mamp.repro.style import save_figure

    campaign, size = _campaign(args)
    runner = get_runner(campaign.study, campaign.runner)
    variants = list(campaign.variants)
    runs = run_table(read_batches(args.batches), runner, variants)
    expected = campaign.runs * len(variants)
    if len(runs) != expected:
        raise MampError(f"campaign {campaign.name}: {len(runs)} run records in the batches, expected {expected}")
    summary = aggregate(runs, runner, variants)
    summary.insert(1, "size", size)
    name = f"campaigns/{campaign.name}"
    root = args.root
    runs_path = paths.table_file(f"{name}_runs", "csv", root)
    runs_path.parent.mkdir(parents=True, exist_ok=True)
    runs.to_csv(runs_path, index=False, float_format="%.10g")
    save_table(summary, paths.table_file(name, "csv", root), paths.table_file(name, "md", root), campaign.title)
    paths.table_file(name, "md", root).write_text(  # the md: the compact reading of the csv
        f"**{campaign.title}** ({size} campaign)\n\n" + compact_summary(summary, runner).to_markdown(index=False) + "\n")
    fig, data = campaign_figure(runs, summary, runner, variants, campaign.title)
    config = json.loads(args.config_json) if args.config_json else load_config(args.config)
    claim_files = write_campaign_metrics(summary, size, config["campaigns"][campaign.name],
                                         campaign_folder(paths.results_dir(root), campaign.name))
    for path in [runs_path, paths.table_file(name, "csv", root), *save_figure(fig, data, name, root), *claim_files]:
        print(path)
    rate = runner.success
    for _, row in summary.iterrows():
        print(f"  {row['variant']}: {rate} {row[rate + '_count']}/{row['runs']} = {row[rate + '_rate']:.3f} "
              f"[{row[rate + '_ci_low']:.3f}, {row[rate + '_ci_high']:.3f}], failed runs {row['errors'] + row['timeouts']}")
    return 0


def cmd_new_study(args: argparse.Namespace) -> int:
    from mamp.repro.newstudy import new_study, next_steps

    for path in new_study(args.study, args.title, args.section, args.root):
        print(path)
    print(next_steps(args.study, args.section))
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    from mamp.repro.report import render_report

    if args.out is not None and args.results is None:
        raise MampError("--out is for a what-if report (--results DIR); the registered report is paper/report.html")
    results = results_folder(args.results)
    print(render_report(timeout=args.timeout, tier=args.tier, results=results, out=args.out))
    return 0


def cmd_runtimes(args: argparse.Namespace) -> int:
    """The wall times shipped in paper/run_times.csv; ``--write`` merges in those of the runs under --results."""
    config = load_config(args.config)
    scenarios = {s.id: config.get(s.id, {}).get("scenarios", {}) for s in all_studies()}
    path = shipped_file()
    if args.write:
        rows = refresh(args.results or paths.results_dir(), scenarios, path)
        print(f"wrote {path} ({len(rows)} scenarios)")
        return 0
    shipped = shipped_run_time(path, scenarios)
    for study_id, entries in scenarios.items():
        for name in entries:
            seconds = shipped(study_id, name)
            print(f"{study_id:<12} {name:<32} {format_duration(seconds)}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="mamp", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("list", help="list studies, scenarios (with the wall time of their last run), figures "
                                    "and tables")
    p.add_argument("--config", type=Path, help="config file (default workflow/config/config.yaml)")
    p.add_argument("--results", type=Path, help="results root whose provenance gives the run times "
                                                "(default results/)")
    p.set_defaults(func=cmd_list)
    p = sub.add_parser("runtimes", help="the wall times shipped in paper/run_times.csv (--write: refresh them from "
                                        "the runs' provenance)")
    p.add_argument("--config", type=Path, help="config file (default workflow/config/config.yaml)")
    p.add_argument("--results", type=Path, help="results root whose provenance gives the times (default results/)")
    p.add_argument("--write", action="store_true", help="merge the measured times into paper/run_times.csv")
    p.set_defaults(func=cmd_runtimes)
    p = sub.add_parser("run", help="simulate one scenario and save its results")
    p.add_argument("study")
    p.add_argument("scenario")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario parameter (dotted keys reach nested ones); repeatable")
    p.add_argument("--config", type=Path, help="config file (default workflow/config/config.yaml)")
    p.add_argument("--outdir", type=Path,
                   help="results root: writes <outdir>/<study>/<scenario>/ (default results/), which "
                        "'figure', 'table' and 'claims' read with --results <outdir>")
    p.add_argument("--params-json", help="the scenario's parameters as a JSON object, or a file holding one, instead of the config file")
    p.add_argument("--progress-interval", type=float, default=10.0, metavar="SECONDS",
                   help="a long simulation reports its progress (steps done, time left) on stderr at most this "
                        "often (default 10; 0: every step)")
    p.add_argument("--personality", metavar="NAME",
                   help="the numeric personality this run is under (config sensitivity.personalities; its variables "
                        "are set in the environment): recorded, and an error when a setting did not take effect")
    p.add_argument("--perturb-initial", type=float, default=0.0, metavar="RELATIVE",
                   help="multiply every float of the study's initial state by 1 + RELATIVE u, u uniform in [-1, 1] "
                        "(seeded by the scenario; default 0: none)")
    p.set_defaults(func=cmd_run)
    for name, func, helptext in (("figure", cmd_figure, "draw one figure from saved results"),
                                 ("table", cmd_table, "build one table from saved results")):
        p = sub.add_parser(name, help=helptext)
        p.add_argument("name")
        p.add_argument("--study", help="the study declaring it (imports only that study; default: search all)")
        p.add_argument("--results", type=Path, help="results root holding <study>/<scenario>/ (default results/)")
        p.add_argument("--root", type=Path, help="where figures/ and tables/ go (default: beside --results "
                                                 "when it is given, else this project)")
        p.set_defaults(func=func)
    p = sub.add_parser("bench", help="run one benchmark and write its table")
    p.add_argument("name")
    p.add_argument("--study", help="the study declaring it (imports only that study; default: search all)")
    p.add_argument("--root", type=Path, help="project root for the outputs")
    p.set_defaults(func=cmd_bench)
    for name, func, helptext in (("campaign-batch", cmd_campaign_batch, "run one batch of a campaign's seeds"),
                                 ("campaign-aggregate", cmd_campaign_aggregate,
                                  "aggregate a campaign's batches into tables/ and figures/campaigns/")):
        p = sub.add_parser(name, help=helptext)
        p.add_argument("name", help="campaign name (campaigns.<name> in the config)")
        if name == "campaign-batch":
            p.add_argument("variant")
            p.add_argument("index", type=int, help="batch number, from 0")
            p.add_argument("--out", type=Path, help="batch file (default results/campaigns/<name>/<size>/...)")
            p.add_argument("--spec-json", help="the batch's specification (seeds, parameters) as the workflow "
                                               "passes it, instead of the config")
        else:
            p.add_argument("--batches", type=Path, nargs="+", required=True, help="every batch file")
            p.add_argument("--root", type=Path, help="where tables/ and figures/ go (default this project)")
        p.add_argument("--size", choices=("small", "full"), help="campaign size (default: the config's campaign)")
        p.add_argument("--config", type=Path, help="config file (default workflow/config/config.yaml)")
        p.add_argument("--config-json", help="the validated config (campaign, campaigns) as JSON instead")
        p.set_defaults(func=func)
    p = sub.add_parser("claims", help="evaluate paper/claims.yaml into tables/claims.{csv,md}; claims on runs "
                                      "with other parameters than registered, or not run, are not-applicable",
                       description="Evaluate every claim into tables/claims.{csv,md}. With --results DIR (a what-if "
                       "root, which must exist) the claims whose metric reads a run in DIR are listed first, with "
                       "their band, the value on DIR's runs, its verdict against the band (inside (reproduced) ..., "
                       "outside (failed)), their status and the parameters that differ from the registered run, "
                       "then one line counts the others; DIR/tables/whatif_claims.{csv,md} hold that list, "
                       "DIR/tables/claims.csv every claim.")
    p.add_argument("--results", type=Path, help="an existing results root holding <study>/<scenario>/ (default "
                                                "results/)")
    p.add_argument("--study", help="list only this study's claims (claims.csv keeps every claim)")
    p.add_argument("--root", type=Path, help="where tables/ goes (default: beside --results when it is given, "
                                             "else this project)")
    p.add_argument("--tier", default="all", help="the tier the pipeline built (config: tiers): claims of the "
                                                 "studies it left out are not-in-tier (default all)")
    p.set_defaults(func=cmd_claims)
    p = sub.add_parser("sensitivity", help="compare the claims and trajectories of the runs under each numeric "
                       "personality (results/sensitivity/<name>/) with the registered runs -> "
                       "tables/sensitivity_{claims,trajectories}.{csv,md}")
    p.add_argument("--set", help="the set of personalities and runs (config sensitivity.sets; default "
                                 "sensitivity_set)")
    p.add_argument("--tier", default="all", help="the tier the pipeline built (default all)")
    p.add_argument("--config", type=Path, help="config file (default workflow/config/config.yaml)")
    p.add_argument("--results", type=Path, help="the registered results root (default results/); the "
                                                "personalities' roots are <results>/sensitivity/<name>/")
    p.add_argument("--root", type=Path, help="where tables/ goes (default this project)")
    p.set_defaults(func=cmd_sensitivity)

    p = sub.add_parser("check", help="exit 1 when any claim failed")
    p.add_argument("--table", type=Path, help="claims table (default tables/claims.csv)")
    p.add_argument("--study", help="check only this study's claims")
    p.set_defaults(func=cmd_check)
    p = sub.add_parser("new-study", help="write a new study from the template (package, config and schema, "
                                         "claims, tests) and register it; its targets come from its STUDY")
    p.add_argument("study", help="the study id (lower case, digits and _): src/mamp/<id>/, snakemake <id>")
    p.add_argument("--title", required=True, help="the dissertation section's title")
    p.add_argument("--section", required=True, help="the dissertation's section number, such as 4.2")
    p.add_argument("--root", type=Path, help="project root to write into (default: this project)")
    p.set_defaults(func=cmd_new_study)
    p = sub.add_parser("report", help="execute paper/report.py and render paper/report.html (with --results DIR: "
                                      "a what-if report, DIR/report.html)")
    p.add_argument("--timeout", type=int, default=600, help="seconds allowed per notebook cell")
    p.add_argument("--results", type=Path, help="an existing what-if results root (mamp run ... --outdir DIR): "
                                                "render a what-if report of its runs (the claims that read them "
                                                "first, then the figures and tables they allow, drawn into "
                                                "DIR/figures and DIR/tables) into DIR/report.html, or --out; "
                                                "paper/report.html is never written")
    p.add_argument("--out", type=Path, help="with --results: the HTML file to write (default DIR/report.html)")
    p.add_argument("--tier", default="all", help="the tier the pipeline built (config: tiers): the studies it "
                                                 "left out are listed, not drawn (default all)")
    p.set_defaults(func=cmd_report)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (MampError, KeyError) as error:
        message = error.args[0] if isinstance(error, KeyError) and error.args else str(error)
        print(f"mamp: error: {message}", file=sys.stderr)
        return 2
