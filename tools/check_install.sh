#!/usr/bin/env bash
# Does the package install and work outside this repository's environment? (issue 17)
#
# Copies the tracked files of the working tree to a temporary folder, creates a new virtual
# environment there, runs `pip install .` without the lock (only pyproject.toml's ranges), imports
# every module under mamp (pkgutil.walk_packages) from the installed copy, runs examples/nmpc_swap.py
# from outside the source tree and `pip check`, and prints a summary. With --learning, torch==2.13.0
# (the lock's CPU build; a plain `torch` would download gigabytes of CUDA wheels) is installed first
# and then `.[learning]`, and torch must import.
#
#   tools/check_install.sh [--learning]      (also: make check-install)
#
# It needs pip's package index (or the machine's local one) and takes about a minute or two; the
# test suite does not run it.
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
PYTHON=${PYTHON:-python3.11}
LEARNING=0
[[ "${1:-}" == "--learning" ]] && LEARNING=1
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

mkdir "$WORK/src"
(cd "$ROOT" && git ls-files -z --cached --others --exclude-standard | xargs -0 tar -cf - ) | tar -xf - -C "$WORK/src"
"$PYTHON" -m venv "$WORK/venv"
PY="$WORK/venv/bin/python"
pip_install() {   # quiet; the warnings of an unused local index location are dropped
    "$PY" -m pip install --quiet "$@" 2> >(grep -v "is ignored: it is neither a file nor a directory" >&2)
}
start=$(date +%s)
if [[ $LEARNING == 1 ]]; then
    pip_install "torch==2.13.0"
    pip_install "$WORK/src[learning]"
else
    pip_install "$WORK/src"
fi
installed=$(( $(date +%s) - start ))

cd "$WORK"   # not the source tree: the installed package is the one imported
MPLBACKEND=Agg "$PY" - "$LEARNING" <<'PY'
import importlib, pkgutil, sys, traceback
import mamp

assert "site-packages" in mamp.__file__, f"imported from {mamp.__file__}, not the installed copy"
# mamp.__main__ is the `python -m mamp` script (importing it runs the CLI): checked below through the entry point
names = [m.name for m in pkgutil.walk_packages(mamp.__path__, "mamp.") if not m.name.endswith("__main__")]
failed = {}
for name in names:
    try:
        importlib.import_module(name)
    except Exception:
        failed[name] = traceback.format_exc(limit=1).strip().splitlines()[-1]
print(f"mamp {mamp.__version__} from {mamp.__file__}")
print(f"imported {len(names) - len(failed)} of {len(names)} modules under mamp")
for name, error in failed.items():
    print(f"  FAILED {name}: {error}")
if sys.argv[1] == "1":
    import torch
    print(f"torch {torch.__version__} imports")
sys.exit(1 if failed else 0)
PY
"$WORK/venv/bin/mamp" --help > /dev/null && "$PY" -m mamp --help > /dev/null && echo "the mamp command and python -m mamp start"
MPLBACKEND=Agg "$PY" "$WORK/src/examples/nmpc_swap.py" --json > "$WORK/swap.json"
"$PY" - "$WORK/swap.json" <<'PY'
import json, sys
s = json.loads(open(sys.argv[1]).read().strip().splitlines()[-1])
print(f"examples/nmpc_swap.py: arrived {s['arrived']} in {s['steps']} steps, min distance "
      f"{s['min_distance_sampled_m']:.3f} m (d_min {s['d_min_m']} m), solver failures {s['solver_failures']}")
sys.exit(0 if s["arrived"] and s["solver_failures"] == 0 else 1)
PY
"$PY" -m pip check
echo "check-install: OK (pip install took ${installed} s; $("$PY" -m pip list --format=freeze | wc -l) distributions)"
