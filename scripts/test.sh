#!/usr/bin/env bash
# The one test command (README "Test"): create the virtual environment if it is missing, install the
# pinned dependencies when they changed, install this package, set up ROS, and run pytest.
# Idempotent; extra arguments go to pytest (e.g. scripts/test.sh -k camera).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/setup_env.sh
source scripts/setup_env.sh
echo "== running tests"
cd "$ROOT"
exec "$VENV/bin/python" -P -m pytest "$@"
