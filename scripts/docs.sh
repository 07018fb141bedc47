#!/usr/bin/env bash
# Build the documentation site offline into docs/_build/html (warnings are errors).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
export MPLBACKEND=Agg
.venv/bin/python -m sphinx -W --keep-going -b html docs "${1:-docs/_build/html}"
