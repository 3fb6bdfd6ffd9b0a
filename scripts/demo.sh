#!/usr/bin/env bash
# The one-command demo (README "Demo"): set up the environment (as the tests do), then replay the
# shipped bags through the real nodes and write a report. Extra arguments go to c2f_demo
# (e.g. --mode tracking, --masks segmenter once segmenter weights are shipped).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/setup_env.sh
source scripts/setup_env.sh
exec "$VENV/bin/c2f_demo" --bags test/data/bags/* --out demo_report "$@"
