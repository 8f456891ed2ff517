# The two entry points: `make reproduce` (everything, then the report) and `make test`; `make docs` builds the site.
# Both create .venv from environment.lock when it is missing or older than the lock (--no-compile: modules
# are byte-compiled when first imported, not all of torch up front: 104 s against 189 s measured here).
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CORES ?= all
TEST_WORKERS ?= auto

.PHONY: reproduce test test-all sensitivity check report docs venv clean check-install

reproduce: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) all
	$(BIN)/snakemake --cores 1 check

# The pipeline first, on its own (its timing jobs claim the whole machine), then the tests on every core
# (pytest-xdist, one worker per file; the claim tests find the results up to date). Between the two, where
# the pipeline's wall time went (tools/pipeline_time.py), for the log of CI.
# `make test` builds tier quick (workflow/config/config.yaml: tiers): every study but Secs. 3.3-3.5, every
# campaign, claims and report, about 30 min on a quiet 2-core machine since session 10 (pipeline 1,039 s alone; the aim is 20: issue 28); the claims of the studies it leaves
# out are not-in-tier and the tests of their saved results are skipped, with the reason shown.
# `make test-all` builds every study (tier all, as `make reproduce`) and runs every test. CI runs `make test` only:
# `make test-all` takes about 95 min here since session 10, past CI's 90-min limit (issue 28; .ci/run says why).
test: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) all --config tier=quick
	$(BIN)/python tools/pipeline_time.py --latest --top 10
	MAMP_TIER=quick $(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadfile --durations=15

test-all: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) all
	$(BIN)/python tools/pipeline_time.py --latest --top 10
	$(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadfile --durations=15

# Sensitivity to the machine, the full sweep: every run of the tier under every numeric personality (config
# sensitivity.sets.full) into results/sensitivity/<name>/, then the tables, the claims and the report; `all` itself
# builds the quick set (two personalities, the runs whose claims moved most). Tier quick by default: with
# SENSITIVITY_TIER=all the NMPC studies' timed runs come seven times over (hours on 2 cores).
SENSITIVITY_TIER ?= quick
sensitivity: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) all --config tier=$(SENSITIVITY_TIER) sensitivity_set=full
	$(BIN)/python tools/pipeline_time.py --latest --top 10
	$(BIN)/snakemake --cores 1 check --config tier=$(SENSITIVITY_TIER) sensitivity_set=full

check: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) check

report: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) report

# the documentation site: build/docs/index.html (warnings are errors, as in tests/test_docs.py)
docs: $(STAMP)
	$(BIN)/python -m sphinx -W --keep-going -b html docs build/docs

venv: $(STAMP)

$(STAMP): environment.lock pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "make: $(PYTHON) not found (set PYTHON=...)"; exit 1; }
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --no-compile -r environment.lock
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	$(BIN)/python -m pip check
	touch $(STAMP)

clean:
	rm -rf results logs .snakemake build/docs docs/studies docs/api docs/gallery.md docs/gallery figures/*.pdf figures/*.png figures/*.csv tables/*.csv tables/*.md paper/report.html

# `python -m build` (sdist, then the wheel from it), the wheel into a fresh virtual environment (--no-deps --no-index:
# the lock's packages are .venv's), then outside the source tree every file and module of the package, mamp --help,
# mamp list, an NMPC example (offline, about 30 s). tools/check_install.sh --resolve: pyproject's ranges instead of
# the lock, resolved from the package index (network; minutes).
check-install: $(STAMP)
	PYTHON=$(PYTHON) tools/check_install.sh
