#!/usr/bin/env bash
# hrc_tree build: catkin workspace build/ws whose src/hrc_tree is this repository.
# catkin_make is incremental: cmake runs again only when its inputs changed.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ws="$root/build/ws"
py="$root/build/venv/bin/python"

die() { echo "hrc_tree build: $*" >&2; exit 1; }

[[ -x "$py" ]] || die "no venv at build/venv: run tools/setup.sh (make setup) first"
mkdir -p "$ws/src"
# Relative link, so the workspace survives moving the repository.
[[ -L "$ws/src/hrc_tree" ]] || ln -s ../../.. "$ws/src/hrc_tree"

if [[ -f /opt/ros/noetic/setup.bash ]]; then
  set +u
  # shellcheck source=/dev/null
  source /opt/ros/noetic/setup.bash
  set -u
fi
command -v catkin_make >/dev/null || die "catkin_make not found (run tools/setup.sh)"
catkin_make -C "$ws" -DPYTHON_EXECUTABLE="$py" -DCATKIN_ENABLE_TESTING=ON \
  || die "catkin_make failed (see above)"
