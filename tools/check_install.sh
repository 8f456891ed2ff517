#!/usr/bin/env bash
# Does the built package install and work outside the source tree? (issues 17, 29)
#
# Copies the tracked (and untracked, not ignored) files of the working tree to a temporary folder and builds
# them with `python -m build` (the sdist, then the wheel from that sdist, so both must carry every file;
# --no-isolation: with .venv's setuptools, nothing downloaded), creates a new virtual environment there,
# installs the wheel into it and then, from outside the source tree:
#   - mamp imports from the new environment, with the wheel's version;
#   - every file of src/mamp is in the installed package (the templates of `mamp new-study` are its package
#     data) and every template renders; every module under mamp imports;
#   - `mamp --help` and `python -m mamp --help` start, and `mamp list` lists the studies of the copied
#     project (MAMP_ROOT: config, schema, claims and results live in the project, not in the package);
#   - examples/nmpc_swap.py solves its NMPC with the installed engine; `pip check`.
#
#   tools/check_install.sh              (make check-install) the wheel alone (pip --no-deps --no-index); its
#                                       dependencies are .venv's (environment.lock), seen through a .pth file
#                                       that leaves .venv's editable mamp out. Offline; about 30 s here.
#   tools/check_install.sh --resolve    the wheel with its dependencies, resolved by pip from pyproject.toml's
#                                       ranges alone (no lock), from the package index: network, minutes.
#   tools/check_install.sh --learning   as --resolve, with torch==2.13.0 (the lock's CPU build; a plain `torch`
#                                       would download gigabytes of CUDA wheels) first and the extra
#                                       [learning]; torch must import.
#
# BUILD_PYTHON (default .venv/bin/python, which has `build` from environment.lock) builds; PYTHON (default
# python3.11) makes the new environment. The test suite does not run this script (tests/test_install.py
# builds the wheel and checks its contents).
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
PYTHON=${PYTHON:-python3.11}
BUILD_PYTHON=${BUILD_PYTHON:-$ROOT/.venv/bin/python}
MODE=wheel
case "${1:-}" in
    "") ;;
    --resolve) MODE=resolve ;;
    --learning) MODE=learning ;;
    *) echo "usage: tools/check_install.sh [--resolve | --learning]" >&2; exit 2 ;;
esac
"$BUILD_PYTHON" -m build --version > /dev/null 2>&1 || {
    echo "check-install: $BUILD_PYTHON has no 'build' (pip install -r environment.lock, or make venv)" >&2; exit 1; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
now() { date +%s.%N; }
took() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
begin=$(now)

mkdir "$WORK/src"
(cd "$ROOT" && git ls-files -z --cached --others --exclude-standard | xargs -0 tar -cf - ) | tar -xf - -C "$WORK/src"
start=$(now)
"$BUILD_PYTHON" -m build --no-isolation --outdir "$WORK/dist" "$WORK/src" > "$WORK/build.log" 2>&1 || {
    cat "$WORK/build.log" >&2; exit 1; }
WHEEL=$(ls "$WORK"/dist/mamp-*-py3-none-any.whl)
SDIST=$(ls "$WORK"/dist/mamp-*.tar.gz)
built=$(took "$start")
echo "python -m build: $(basename "$SDIST") and $(basename "$WHEEL") in ${built} s"

start=$(now)
PY="$WORK/venv/bin/python"
pip_install() {   # quiet; the warnings of an unused local index location are dropped
    "$PY" -m pip install --quiet "$@" 2> >(grep -v "is ignored: it is neither a file nor a directory" >&2)
}
if [[ $MODE == wheel ]]; then
    same='import sys; print(sys.version_info[:2])'
    [[ $("$PYTHON" -c "$same") == $("$BUILD_PYTHON" -c "$same") ]] || {
        echo "check-install: $PYTHON and $BUILD_PYTHON are different Pythons (.venv's packages would not load)" >&2
        exit 1; }
    # .venv's packages without its mamp (the editable install): symlinks in one folder, which a .pth file of
    # the new environment puts on sys.path after the environment's own site-packages. pip is one of them.
    "$PYTHON" -m venv --without-pip "$WORK/venv"
    LOCK_SITE=$("$BUILD_PYTHON" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
    mkdir "$WORK/lock-packages"
    for entry in "$LOCK_SITE"/*; do
        case $(basename "$entry") in
            mamp-*|__editable__*|*.pth|__pycache__) ;;
            *) ln -s "$entry" "$WORK/lock-packages/" ;;
        esac
    done
    "$PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])' | {
        read -r site; echo "$WORK/lock-packages" > "$site/_mamp_lock_packages.pth"; }
    pip_install --no-deps --no-index "$WHEEL"
else
    "$PYTHON" -m venv "$WORK/venv"
    if [[ $MODE == learning ]]; then
        pip_install "torch==2.13.0"
        pip_install "$WHEEL[learning]"
    else
        pip_install "$WHEEL"
    fi
fi
installed=$(took "$start")
echo "new environment ($MODE) with the wheel installed in ${installed} s"

start=$(now)
cd "$WORK"   # not the source tree: the installed package is the one imported
MPLBACKEND=Agg "$PY" - "$WORK" "$(basename "$WHEEL")" "$MODE" <<'PY'
import importlib, importlib.metadata, pkgutil, sys, traceback
from importlib import resources
from pathlib import Path
import mamp

work, wheel, mode = Path(sys.argv[1]), sys.argv[2], sys.argv[3]
here = Path(mamp.__file__).resolve().parent
assert here.is_relative_to(work / "venv"), f"imported from {here}, not the new environment"
version = wheel.split("-")[1]
assert mamp.__version__ == importlib.metadata.version("mamp") == version, (mamp.__version__, version)
print(f"mamp {mamp.__version__} from {here}")

source = work / "src" / "src" / "mamp"
files = [p.relative_to(source) for p in source.rglob("*") if p.is_file() and "__pycache__" not in p.parts]
missing = sorted(str(p) for p in files if not (here / p).is_file())
data = [p for p in files if p.suffix != ".py"]
print(f"installed {len(files) - len(missing)} of the {len(files)} files of src/mamp ({len(data)} package data)")
for name in missing:
    print(f"  MISSING {name}")

from mamp.repro.newstudy import NewStudy, template
spec = NewStudy("wheel_check", "A study made from the installed templates", "9.9")
folder = resources.files("mamp.repro") / "study_template"
templates = sorted(t.name for t in folder.iterdir() if t.name.endswith(".tmpl")) if folder.is_dir() else []
rendered = [name for name in templates if template(name.removesuffix(".tmpl"), spec).strip()]  # raises on a bad key
print(f"mamp new-study's templates: {len(rendered)} of {len(templates)} render")

# mamp.__main__ is the `python -m mamp` script (importing it runs the CLI): checked below through the entry point
names = [m.name for m in pkgutil.walk_packages(mamp.__path__, "mamp.") if not m.name.endswith("__main__")]
failed = {}
for name in names:
    try:
        importlib.import_module(name)
    except Exception:
        failed[name] = traceback.format_exc(limit=1).strip().splitlines()[-1]
print(f"imported {len(names) - len(failed)} of {len(names)} modules under mamp")
for name, error in failed.items():
    print(f"  FAILED {name}: {error}")
if mode == "learning":
    import torch
    print(f"torch {torch.__version__} imports")
sys.exit(1 if failed or missing or len(rendered) != len(templates) or not templates else 0)
PY
"$WORK/venv/bin/mamp" --help > /dev/null
"$PY" -m mamp --help > /dev/null
echo "the mamp command and python -m mamp start"
MAMP_ROOT="$WORK/src" MPLBACKEND=Agg "$WORK/venv/bin/mamp" list > "$WORK/list.txt"
studies=$(grep -c '^[a-z]' "$WORK/list.txt" || true)
scenarios=$(grep -c '^  scenario ' "$WORK/list.txt" || true)
[[ $studies -gt 0 && $scenarios -gt 0 ]] || {
    cat "$WORK/list.txt" >&2; echo "check-install: mamp list listed nothing" >&2; exit 1; }
echo "mamp list on the project (MAMP_ROOT): $studies studies, $scenarios scenarios"
MPLBACKEND=Agg "$PY" "$WORK/src/examples/nmpc_swap.py" --json > "$WORK/swap.json"
"$PY" - "$WORK/swap.json" <<'PY'
import json, sys
s = json.loads(open(sys.argv[1]).read().strip().splitlines()[-1])
print(f"examples/nmpc_swap.py: arrived {s['arrived']} in {s['steps']} steps, min distance "
      f"{s['min_distance_sampled_m']:.3f} m (d_min {s['d_min_m']} m), solver failures {s['solver_failures']}")
sys.exit(0 if s["arrived"] and s["solver_failures"] == 0 else 1)
PY
"$PY" -m pip check
checked=$(took "$start")
echo "check-install: OK in $(took "$begin") s (build ${built} s, environment and install ${installed} s," \
     "checks ${checked} s; $("$PY" -m pip list --format=freeze 2>/dev/null | wc -l) distributions)"
