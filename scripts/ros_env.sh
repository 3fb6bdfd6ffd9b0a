# Source me: put the venv's ROS 2 Jazzy (PyPI wheels) and this package on the ROS paths.
#   source scripts/ros_env.sh [VENV]
_c2f_venv=${1:-${VIRTUAL_ENV:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/.venv}}
export PATH="$_c2f_venv/bin:$PATH"
# pip installs data_files (the ament index marker, package.xml, config/) under the venv's share/.
export AMENT_PREFIX_PATH="$_c2f_venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
# Full camera frames over shared memory need a larger segment than Fast DDS's 512 KiB default.
export FASTRTPS_DEFAULT_PROFILES_FILE=${FASTRTPS_DEFAULT_PROFILES_FILE:-$_c2f_venv/share/c2f_pose_ros/config/fastdds_large_frames.xml}
export RMW_IMPLEMENTATION=${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}
unset _c2f_venv
