#!/bin/bash
# Session 37: export the cup soup and rice ball runs' checkpoints and compare them with the shipped files on five
# held-out sets (../s38/after.sh, which session 38 generalised). Usage: docs/eval/segmenter/s37/after.sh [RUN_DIR]
# (default runs/s37seg); writes compare_P.txt here, the exported files to /tmp/w_s37.
exec "$(dirname "$0")/../s38/after.sh" "${1:-runs/s37seg}" docs/eval/segmenter/s37 cupsoup riceball
