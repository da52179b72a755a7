# shellcheck shell=bash
# hrc_tree environment; source it from bash:  source tools/env.sh
# Order: ROS Noetic (if present), the workspace's devel space, then the venv,
# so the venv's python wins. No `set -euo pipefail` here: this file is sourced
# into the caller's shell and must not change its options.
_hrc_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ ! -f "$_hrc_root/build/ws/devel/setup.bash" || ! -f "$_hrc_root/build/venv/bin/activate" ]]; then
  echo "hrc_tree env: not built yet: run 'make build' in $_hrc_root" >&2
  unset _hrc_root
  # shellcheck disable=SC2317  # exit: only when executed instead of sourced
  return 1 2>/dev/null || exit 1
fi
if [[ -f /opt/ros/noetic/setup.bash ]]; then
  # shellcheck source=/dev/null
  source /opt/ros/noetic/setup.bash
fi
# shellcheck source=/dev/null
source "$_hrc_root/build/ws/devel/setup.bash"
# shellcheck source=/dev/null
VIRTUAL_ENV_DISABLE_PROMPT=1 source "$_hrc_root/build/venv/bin/activate"
export HRC_TREE_ROOT="$_hrc_root"
unset _hrc_root
