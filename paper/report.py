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
slow, fast, asu = metrics["regulation_slow"], metrics["regulation_fast"], metrics["asu"]
overshooting = [i for i in range(1, 6) if fast[f"overshoot_link_{i}"] > 0.05]
import numpy as np

with np.load(paths.scenario_dir("consensus", "regulation_fast") / "data.npz") as saved:
    fifth = saved["lengths"][:, -1]
fifth_motion = "contracts" if fifth.min() < fifth[0] - 1e-9 and fifth.max() <= fifth[0] + 1e-9 else "elongates"
display(Markdown(f"""
**Observations beyond the claims.**

- K = 0.0382: every link first shortens towards the common length and dips
  {100 * slow['overshoot_max_rel']:.1f} % below its final value before settling, under the
  5 % that counts as an overshoot; the text's "converge without overshoot" holds in that sense.
- K = 0.764: the links that leave the range between their initial and final lengths by more than
  5 % of the final length are {", ".join(f"{i} ({100 * fast[f'overshoot_link_{i}']:.0f} %)" for i in overshooting)}.
  With our target the fifth link first *{fifth_motion}* (from {100 * fifth[0]:.2f} cm to between
  {100 * fifth.min():.2f} and {100 * fifth.max():.2f} cm); the dissertation's fifth link elongates. Its
  direction of motion depends on where the target lies relative to the initial tip, which the
  dissertation does not give.
- ASU: {asu['n_points']} points, {asu['total_time_s']:.0f} s, average RMSE
  {asu['rmse_mean_cm']:.4f} cm ({asu['rmse_mean_percent_of_length']:.3f} % of 15 cm) against the
  paper's 0.024 cm (0.16 %). The spacing table shows that our letters give the paper's value at a
  spacing between 5 and 10 mm. Link lengths range over [{100 * asu['min_link_length_m']:.3g},
  {100 * asu['max_link_length_m']:.3g}] cm during the run, so the lower limit of 0.2 cm chosen for
  the reachability check is briefly crossed in a transient: Eq. (2.8) has no joint limits.
"""))

# %% [markdown]
# ## Errata: ambiguities and the readings chosen

# %%
display(HTML(R.errata_html()))
