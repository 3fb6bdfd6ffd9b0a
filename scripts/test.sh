#!/usr/bin/env bash
# The one test command (README "Test"): create the virtual environment if it is missing, install the
# pinned dependencies when they changed, install this package, set up ROS, and run pytest.
# Idempotent; extra arguments go to pytest (e.g. scripts/test.sh -k camera).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
VENV=${C2F_VENV:-$ROOT/.venv}
PYTHON=${PYTHON:-python3}

if [ ! -x "$VENV/bin/python" ]; then
  echo "== creating virtual environment $VENV"
  "$PYTHON" -m venv "$VENV"
fi
stamp="$VENV/.c2f-requirements.sha256"
want=$(cat requirements.txt constraints.txt | sha256sum | cut -d' ' -f1)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  echo "== installing pinned dependencies"
  "$VENV/bin/python" -m pip install --quiet -r requirements.txt -c constraints.txt
  echo "$want" > "$stamp"
fi
echo "== installing c2f_pose_ros"
"$VENV/bin/python" -m pip install --quiet --no-deps --no-build-isolation --force-reinstall .

# shellcheck source=scripts/ros_env.sh
source "$ROOT/scripts/ros_env.sh" "$VENV"
echo "== running tests"
cd "$ROOT"
exec "$VENV/bin/python" -P -m pytest "$@"
