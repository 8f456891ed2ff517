"""Write workflow/envs/mamp.yaml from environment.lock (run after every change of the lock):

    python workflow/envs/make_env.py
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
HEADER = """\
# The software environment of every rule on a cluster (`--software-deployment-method conda`, set by
# workflow/profiles/slurm): Python 3.11 and exactly the pins of environment.lock, written by
# workflow/envs/make_env.py (tests/test_campaign_cluster.py checks they agree). Locally the rules run
# in .venv (the Makefile builds it from environment.lock). The package itself is imported from the
# project's src/ (common.smk puts it on PYTHONPATH in this environment).
name: mamp
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - pip
  - pip:
      - --extra-index-url https://download.pytorch.org/whl/cpu   # torch's CPU build (environment.lock's torch)
"""


def pins(lock: Path) -> list[str]:
    return [line.strip() for line in lock.read_text().splitlines()
            if "==" in line and not line.lstrip().startswith("#")]


def main() -> None:
    body = "".join(f"      - {pin}\n" for pin in pins(HERE.parents[1] / "environment.lock"))
    (HERE / "mamp.yaml").write_text(HEADER + body)


if __name__ == "__main__":
    main()
