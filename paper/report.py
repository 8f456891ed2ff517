# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Reproduction report
#
# *Decentralized Motion Planning for Autonomous Multi-Agent Systems: Multi-Segment
# Manipulators and Mobile Robot Collectives* (Salimi Lafmejani, Arizona State University).
#
# Every figure and table below was regenerated from source by `snakemake all`; every
# number the dissertation reports is checked against a band written before the result was
# seen (`paper/claims.yaml`; each claim shows the commit that wrote its band). Kinds and
# statuses:
#
# - a **dissertation value** is **reproduced** (inside the band) or **failed**;
# - a **dissertation statement** checked as a predicate that can fail is **qualitative** or **failed**;
# - **not-computational**: a physical experiment; listed, never faked;
# - an **identity** of the implementation (true by construction) **holds** or fails: a sanity check,
#   shown in its own table and never counted as a reproduction;
# - a **project target** (performance, beyond the dissertation, an author's script) is **met** or fails:
#   its own table, not the scorecard.
#
# A failed claim whose mechanism the project has shown (a test demonstrates why the statement does not
# hold, and the metric lies in the range that explanation predicts) is still failed, and required to stay
# so; it says whose failure it is. **failed (dissertation)** is a [not-Re] finding: the statement fails under
# every reasonable reading, shown by a route independent of the failing run (a closed form, another code
# path, the author's own code). **failed (reproduction)** is ours: a reading, start, layout, threshold,
# run length or solver we chose, with its repair beside it. **failed (undecided)**: the evidence does not
# settle whose it is (the claim says what would). Only the first are the dissertation's failures. A
# **plain failed** claim nobody has explained stops the check. A missing or non-finite metric is an
# **error** of the pipeline. An ambiguous quantity has one primary reading, picked by the written rule of
# `docs/architecture.md` (definitions, equations and figures outweigh a descriptive remark); another
# documented reading or method runs as its own row `<claim>@<reading>` beside the claim, judged with the
# same band and never counted in the scorecard, and other readings' values are shown as a spread.

# %% tags=["whatif_only"]
# A what-if report (`mamp report --results DIR`): only the cells tagged whatif/whatif_only run.
import os
from pathlib import Path

from IPython.display import HTML, Markdown, display

from mamp.repro import paths
from mamp.repro import report as R
from mamp.repro.claims import others_line, whatif_claims
from mamp.repro.config import load_config
from mamp.repro.provenance import git_revision, package_versions
from mamp.studies import all_studies, tier_studies

os.chdir(paths.project_root())
whatif_root = Path(os.environ[R.RESULTS_VARIABLE])
tier = os.environ.get(R.TIER_VARIABLE, "all")
config = load_config()
claims, affected = whatif_claims(whatif_root, (tier, tier_studies(config, tier)), config)
display(HTML(R.CSS))
display(Markdown(
    f"# {R.whatif_title(whatif_root)}\n\n"
    f"The runs in `{whatif_root}` (`python -m mamp run STUDY SCENARIO [--set KEY=VALUE] --outdir {whatif_root}`), "
    "not the registered ones of `results/`: this is no reproduction of the dissertation (that is "
    "`paper/report.html`). Each claim's band was written for the registered parameters; a claim on a run with "
    "other parameters is **not-applicable** in the claims table, and its value on the what-if runs is shown "
    "beside the band with where it lies (*inside* with the status a pass gets, or *outside (failed)*).\n\n"
    f"Git revision `{git_revision()}`; " + ", ".join(f"{k} {v}" for k, v in package_versions().items())))

# %% tags=["whatif_only"]
display(Markdown("## Claims on the what-if runs"))
display(HTML(R.whatif_claims_html(affected, others_line(claims, affected, whatif_root))))

# %% tags=["whatif_only"]
display(Markdown("## Figures and tables of the what-if runs"))
studies = sorted(all_studies(), key=lambda s: tuple(int(x) for x in s.section.split(".")))
display(HTML(R.whatif_outputs_html(whatif_root, studies, config)))

# %%
import os
from pathlib import Path

from IPython.display import HTML, Markdown, display

from mamp.repro import paths
from mamp.repro import report as R
from mamp.repro.claims import (
    dissertation_claims,
    errors,
    failed_claims,
    machine_dependent_failures,
    not_in_tier,
    unexplained_failures,
)
from mamp.repro.config import load_config
from mamp.repro.provenance import git_revision, package_versions
from mamp.studies import all_studies, tier_studies

root = paths.project_root()
os.chdir(root)
claims = R.claims_frame()
tier = os.environ.get(R.TIER_VARIABLE, "all")   # the tier the pipeline built (`mamp report --tier`)
built = tier_studies(load_config(), tier)
display(HTML(R.CSS))
versions = package_versions()
display(Markdown(
    f"Git revision `{git_revision()}`; " + ", ".join(f"{k} {v}" for k, v in versions.items())
))
studies = sorted(all_studies(), key=lambda s: tuple(int(x) for x in s.section.split(".")))
left_out = [s.id for s in studies if s.id not in built]
display(HTML(R.toc_html(studies, [f"campaigns/{name}" for name in load_config()["campaigns"]], left_out)))
if left_out:
    display(Markdown(
        f"**This report covers tier `{tier}`**: the studies {', '.join(f'`{s}`' for s in left_out)} were not built, "
        f"so their {len(not_in_tier(claims))} claims are **not-in-tier** (not judged: neither reproduced nor failed) "
        "and their figures and tables are not shown. `snakemake all` (`make test-all`, `make reproduce`) builds "
        "every study. The campaigns are in every tier."))

# %% [markdown]
# ## Scorecard
# The dissertation's values and statements, by study and status. Identities and project targets are
# counted in their own tables below it.

# %%
display(HTML(R.scorecard_html(claims)))
failed = failed_claims(dissertation_claims(claims))
timed = machine_dependent_failures(failed)
unexplained = unexplained_failures(claims)
explained = failed[failed["explained"].astype(str) == "True"]
explained = explained[~explained["id"].isin(timed["id"])]
if len(errors(claims)):
    display(Markdown("**Errors (metric missing or not finite):** " + ", ".join(f"`{i}`" for i in errors(claims)["id"])))
if len(timed):
    display(Markdown(
        "**Failed measured-time claims** (machine-dependent: a solve time against Ts, a speed-up or a success "
        "under a CPU cap, measured on this machine; reported, never gating, see `tables/nmpc_timing`): "
        + ", ".join(f"`{i}`" for i in timed["id"])))
if len(unexplained):
    display(Markdown("**Failed claims (unexplained):** " + ", ".join(f"`{i}`" for i in unexplained["id"])))
for _cause, _words in (("dissertation", "the dissertation's ([not-Re] findings, with independent evidence)"),
                       ("reproduction", "ours (a choice of this project, repaired beside it)"),
                       ("undecided", "undecided (what would settle each is in its claim)")):
    _rows = explained[explained["cause"].astype(str) == _cause]
    if len(_rows):
        display(Markdown(f"**Failed claims whose cause is {_words}:** " + ", ".join(f"`{i}`" for i in _rows["id"])
                         + " ([errata](#errata))."))
if not len(failed):
    display(Markdown("No claim of the dissertation failed."))

# %% [markdown]
# ### Identities of the implementation
# Quantities our code makes true by construction (a radius computed from a volume, a closed form the
# integrator follows): a failure would be a bug. Sanity checks, never counted as reproductions.

# %%
display(HTML(R.kind_counts_html(claims, "identity")))

# %% [markdown]
# ### Project targets
# Performance and beyond-the-dissertation targets (real-time margins, the author's published scripts,
# sweeps the dissertation does not report). Measured times among them are machine-dependent.

# %%
display(HTML(R.kind_counts_html(claims, "target")))

# %%
def show_study(study):
    display(HTML(R.study_heading_html(study)))
    display(Markdown(study.summary))
    display(HTML(R.study_figures_html(study, claims=claims)))
    for spec in study.tables + study.benchmarks:
        display(Markdown(f"**{spec.name}**: {spec.title}"))
        display(HTML(R.table_html(spec.name)))
    display(Markdown("### Claims"))
    display(HTML(R.study_claims_html(claims, study.id, study.figures)))
    if study.observations is not None:
        display(Markdown(study.observations(paths.results_dir())))


def show_left_out(study):
    display(HTML(R.study_heading_html(study)))
    display(Markdown(study.summary))
    left = not_in_tier(claims)
    display(Markdown(f"*Not built in tier `{tier}`*: {int((left['study'] == study.id).sum())} claims not judged; "
                     "`snakemake all` builds this study's runs, figures and tables."))


for study in studies:
    if study.id in built:
        show_study(study)
    else:
        show_left_out(study)

from mamp.studies import PENDING_STUDIES

if PENDING_STUDIES:
    display(Markdown(
        "## Studies in progress\n\nCode and unit tests present, not yet in the pipeline, claims not yet checked: "
        + ", ".join(f"`{name}`" for name in PENDING_STUDIES) + " (see `paper/pending/README.md`)."
    ))

# %% [markdown]
# <h2 id="author-code">The author's code</h2>
#
# The author's published scripts, replayed without ROS (issue 27): each replay keeps the script's numbers, logic
# and order of operations, and every way the script departs from the dissertation is a switch whose default is
# what the script does. Per replayed scenario, side by side: the author's script, the text's method on the same
# problem (ours), and the registered repair of the failure they share (if any); then the study's list of script
# defects and what each changes. The replays are judged in the claims as reading rows (`@author_code`,
# `@author_script`, `@author_eta`) and project targets, never in the scorecard.

# %%
from mamp.repro.author import author_modules

_lmi_file = paths.scenario_dir("omni", "lmi") / "metrics.json"
if "omni" in built and _lmi_file.is_file():
    import json

    _lmi = json.loads(_lmi_file.read_text())
    _omni = load_config()["omni"]["scenarios"]["lmi"]
    _eq = _omni["gains"]["hinf_eq_3_20"]
    display(Markdown(
        "**Sec. 3.1 (`omni`): the author's LMI script is a design, not a run.** "
        "`Hinf_holonomic_robot_trajTrack.m` solves min gamma of Eq. 3.16 with a floor Y >= eta I, "
        f"eta = {_omni['design']['author_p_floor']:g}, that the text does not state (config `author_p_floor`); its "
        f"gains are the reading rows `omni.eq_3_20_k_*@author_eta`: K_xx = {_lmi['author_eta_k_xx']:.3g} and "
        f"K_xx' = {_lmi['author_eta_k_xxd']:.3g} (gamma = {_lmi['author_gamma']:.4g}; `lmi:author_eta_*`), where "
        f"Eq. 3.20 prints {_eq[0][0]:g} and {_eq[0][3]:g} (errata omni, Eq. 3.16 and Eq. 3.20)."))
else:
    display(Markdown(f"**Sec. 3.1 (`omni`)**, the author's LMI design row: "
                     + (f"not built in tier `{tier}`." if "omni" not in built else f"`{_lmi_file}` missing.")))
_modules = author_modules()
_titles = {s.id: f"Sec. {s.section}: {s.title}" for s in studies}
display(HTML(R.author_code_html(_modules, built, tier, titles=_titles)))

# %% [markdown]
# <h2 id="campaigns">Robustness campaigns</h2>
#
# Beyond the dissertation, which shows each method on a few hand-picked starts: many seeded runs of one
# study's method on random problems (`campaigns` in `workflow/config/config.yaml`; run i of every variant uses
# seed + i, so the variants meet the same problems). Success rates carry the Wilson 95 % interval; a run that
# raised or exceeded its time limit counts as a failed run (a non-success), never as a pipeline error. These
# are the small campaigns of `snakemake all`; `--config campaign=full` runs the full ones (meant for a cluster,
# see the README).

# %%
from mamp.repro.campaign import campaign_cpu_seconds, campaign_from_config

_config = load_config()
for _name in _config["campaigns"]:
    _c = campaign_from_config(_config, _name)
    _cpu = campaign_cpu_seconds(paths.results_dir(), _name, _config["campaign"])
    display(Markdown(f"### `{_name}` (study `{_c.study}`): {_c.title}\n\n{_c.runs} runs per variant, seeds "
                     f"{_c.seed} to {_c.seed + _c.runs - 1}; {_cpu:.0f} CPU-seconds of runs on this machine."))
    _md = paths.table_file(f"campaigns/{_name}", "md")
    display(Markdown(_md.read_text() if _md.is_file() else f"`{_md}` missing"))
    display(HTML(R.figure_html(f"campaigns/{_name}", "Rates per run with Wilson 95 % intervals (bars) and the "
                               "empirical CDF of each distribution over the completed runs, by variant. Full table: "
                               f"tables/campaigns/{_name}.csv, every run: tables/campaigns/{_name}_runs.csv.")))

# %% [markdown]
# <h2 id="sensitivity">Sensitivity to the machine</h2>
#
# The same runs under other numeric personalities of this machine (config `sensitivity`): OpenBLAS kernels
# (`OPENBLAS_CORETYPE`), numpy's SIMD paths (`NPY_DISABLE_CPU_FEATURES`), torch's kernels
# (`ATEN_CPU_CAPABILITY`), thread counts, and a 1e-12 relative perturbation of the initial state. A claim whose
# outcome changes with them would pass on one CPU and fail on another; measured times move by nature and are
# listed apart. `snakemake sensitivity --config sensitivity_set=full` (`make sensitivity`) sweeps every run.

# %%
import pandas as pd

_path = paths.table_file("sensitivity_claims", "csv")
if not _path.is_file():
    display(Markdown(f"`{_path}` missing: run `snakemake sensitivity`."))
else:
    _spread = pd.read_csv(_path)
    _moved = _spread[_spread["status_changed"].astype(bool)] if len(_spread) else _spread
    _timed = _moved[_moved["machine_dependent"].astype(bool)] if len(_moved) else _moved
    _depends = _moved[~_moved["machine_dependent"].astype(bool)] if len(_moved) else _moved
    display(Markdown(
        "**Claims whose outcome depends on the machine:** "
        + (", ".join(f"`{i}`" for i in _depends["id"]) if len(_depends) else "none")
        + (f". Measured times whose outcome moved (machine-dependent by nature): "
           + ", ".join(f"`{i}`" for i in _timed["id"]) if len(_timed) else "") + "."))
    for _name in ("sensitivity_claims", "sensitivity_trajectories"):
        _md = paths.table_file(_name, "md")
        display(Markdown(_md.read_text() if _md.is_file() else f"`{_md}` missing"))

# %% [markdown]
# ## Errata: ambiguities and the readings chosen
# The failures by whose they are first: the dissertation's ([not-Re] findings), then this project's open
# work. Then every ambiguity of the text, with the reading chosen.

# %%
display(HTML(R.findings_html(claims)))
display(HTML(R.errata_html()))
