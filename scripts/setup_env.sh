#!/usr/bin/env bash
# Sourced by scripts/test.sh and scripts/demo.sh: create the virtual environment if it is missing,
# install the pinned dependencies when they changed, install this package, and set up ROS.
# Expects to be sourced from the repository root; sets ROOT and VENV.
ROOT=$(pwd)
VENV=${C2F_VENV:-$ROOT/.venv}
PYTHON=${PYTHON:-python3}

if [ ! -x "$VENV/bin/python" ]; then
  echo "== creating virtual environment $VENV"
  "$PYTHON" -m venv "$VENV"
fi
# Open3D (the ICP baseline) links libusb-1.0, which a bare Debian lacks.
if ! ldconfig -p 2>/dev/null | grep -q "libusb-1.0.so.0"; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "== installing libusb-1.0-0 (Debian) for Open3D"
    apt-get install -y -q libusb-1.0-0 >/dev/null 2>&1 || { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q libusb-1.0-0 >/dev/null; }
  else
    echo "== WARNING: libusb-1.0 is missing and cannot be installed here (need root + apt): the ICP tests will fail; install libusb-1.0-0"
  fi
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
