#!/usr/bin/env bash
# The one-command demo (README "Demo"): set up the environment (as the tests do), then replay the
# shipped bags through the real nodes (frame_replay -> segmentation_node -> pose_node -> grasp_node
# in sim) and write a report. Extra arguments go to c2f_demo (e.g. --masks ground_truth, --no-grasp).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/setup_env.sh
source scripts/setup_env.sh
exec "$VENV/bin/c2f_demo" --bags test/data/bags/* --out demo_report "$@"
