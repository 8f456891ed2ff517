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
# seen (`paper/claims.yaml`). Statuses: **reproduced** (inside the band), **qualitative**
# (the paper leaves something out, a stated predicate holds instead), **failed** (outside
# the band), **not-computational** (a physical experiment; listed, never faked). A failed claim
# whose mechanism the project has shown (a test demonstrates why the dissertation's statement
# does not hold) is counted as **failed (explained)**: still failed, and required to stay so.

# %%
import os
from pathlib import Path

from IPython.display import HTML, Markdown, display

from mamp.repro import paths
from mamp.repro import report as R
from mamp.repro.claims import failed_claims, machine_dependent_failures, unexplained_failures
from mamp.repro.provenance import git_revision, package_versions
from mamp.studies import all_studies

root = paths.project_root()
os.chdir(root)
claims = R.claims_frame()
display(HTML(R.CSS))
versions = package_versions()
display(Markdown(
    f"Git revision `{git_revision()}`; " + ", ".join(f"{k} {v}" for k, v in versions.items())
))

# %% [markdown]
# ## Scorecard
# Claims by study and status.

# %%
display(HTML(R.scorecard_html(claims)))
failed = failed_claims(claims)
timed = machine_dependent_failures(claims)
unexplained = unexplained_failures(claims)
explained = failed[(failed["known_failure"] != "") & ~failed["id"].isin(timed["id"])]
if len(timed):
    display(Markdown(
        "**Failed measured-time claims** (machine-dependent: a solve time against Ts, a speed-up or a success "
        "under a CPU cap, measured on this machine; reported, never gating, see `tables/nmpc_timing`): "
        + ", ".join(f"`{i}`" for i in timed["id"])))
if len(unexplained):
    display(Markdown("**Failed claims (unexplained):** " + ", ".join(f"`{i}`" for i in unexplained["id"])))
if len(explained):
    display(Markdown(
        "**Failed claims the project explains** (the dissertation's statement does not hold; the reason and the "
        "test that shows it are in the claims tables below): " + ", ".join(f"`{i}`" for i in explained["id"])))
if not len(failed):
    display(Markdown("No claim failed."))

# %%
def show_study(study):
    display(Markdown(f"## Sec. {study.section}: {study.title}\n\n{study.summary}"))
    display(HTML(R.study_figures_html(study)))
    for spec in study.tables + study.benchmarks:
        display(Markdown(f"**{spec.name}**: {spec.title}"))
        display(HTML(R.table_html(spec.name)))
    display(Markdown("### Claims"))
    display(HTML(R.claims_html(claims, study.id)))
    if study.observations is not None:
        display(Markdown(study.observations(paths.results_dir())))


for study in sorted(all_studies(), key=lambda s: tuple(int(x) for x in s.section.split("."))):
    show_study(study)

from mamp.studies import PENDING_STUDIES

if PENDING_STUDIES:
    display(Markdown(
        "## Studies in progress\n\nCode and unit tests present, not yet in the pipeline, claims not yet checked: "
        + ", ".join(f"`{name}`" for name in PENDING_STUDIES) + " (see `paper/pending/README.md`)."
    ))

# %% [markdown]
# ## Errata: ambiguities and the readings chosen

# %%
display(HTML(R.errata_html()))
