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
# the band), **not-computational** (a physical experiment; listed, never faked).

# %%
import json
import os
from pathlib import Path

from IPython.display import HTML, Markdown, display

from mamp.repro import paths
from mamp.repro import report as R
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
failed = claims[claims["status"] == "failed"]
if len(failed):
    display(Markdown("**Failed claims:** " + ", ".join(f"`{i}`" for i in failed["id"])))
else:
    display(Markdown("No claim failed."))

# %% [markdown]
# ## Sec. 2.1: consensus control of a planar soft continuum robot
#
# A 5-segment robot regulated to a point with K = 0.0382 < lambda2 = 0.382 and
# K = 0.764 > lambda2 (Figs 2.4-2.8), a 15-segment robot tracking "ASU" (Fig. 2.9), and the
# K-versus-lambda2 sweep. The simulation integrates each segment's joint state under the
# decentralized law of Eq. (2.3); the tip and the global vectors are recomputed from the
# joint state, so the consensus dynamics of Eq. (2.19) are checked, not assumed.

# %%
studies = {study.id: study for study in all_studies()}
display(HTML(R.study_figures_html(studies["consensus"])))

# %% [markdown]
# ### Tables

# %%
for name in ("table_2_rates", "table_2_rmse_spacing"):
    display(Markdown(f"**{name}**"))
    display(HTML(R.table_html(name)))

# %% [markdown]
# ### Claims

# %%
display(HTML(R.claims_html(claims, "consensus")))
metrics = {name: json.loads((paths.scenario_dir("consensus", name) / "metrics.json").read_text())
           for name in ("regulation_slow", "regulation_fast", "asu")}
fast = metrics["regulation_fast"]
display(Markdown(
    "Observations beyond the claims: with our initial configuration the links that overshoot for "
    f"K = 0.764 are {', '.join(str(i) for i in range(1, 6) if fast[f'overshoot_link_{i}'] > 0.05)}; "
    f"the largest link length reached is {100 * fast['max_link_length_m']:.3g} cm (initial 1 cm). "
    f"During the ASU run the link lengths range over [{100 * metrics['asu']['min_link_length_m']:.3g}, "
    f"{100 * metrics['asu']['max_link_length_m']:.3g}] cm."
))

# %% [markdown]
# ## Errata: ambiguities and the readings chosen

# %%
display(HTML(R.errata_html()))
