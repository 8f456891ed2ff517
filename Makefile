# The two entry points: `make reproduce` (everything, then the report) and `make test`.
# Both create .venv from environment.lock when it is missing or older than the lock.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CORES ?= all

.PHONY: reproduce test check report venv clean

reproduce: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) all
	$(BIN)/snakemake --cores 1 check

test: $(STAMP)
	$(BIN)/python -m pytest

check: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) check

report: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) report

venv: $(STAMP)

$(STAMP): environment.lock pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "make: $(PYTHON) not found (set PYTHON=...)"; exit 1; }
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -r environment.lock
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	$(BIN)/python -m pip check
	touch $(STAMP)

clean:
	rm -rf results logs .snakemake figures/*.pdf figures/*.png figures/*.csv tables/*.csv tables/*.md paper/report.html
