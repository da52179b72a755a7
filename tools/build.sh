#!/usr/bin/env bash
# hrc_tree build: catkin workspace build/ws whose src/hrc_tree is this repository.
# catkin_make is incremental: cmake runs again only when its inputs changed.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ws="$root/build/ws"
py="$root/build/venv/bin/python"

die() { echo "hrc_tree build: $*" >&2; exit 1; }

[[ -x "$py" ]] || die "no venv at build/venv: run tools/setup.sh (make setup) first"
# The package directory is a real directory of links to the repository's top-level entries
# (not one link to the repository, which holds the workspace: rosrun and roslaunch search a
# package's directory recursively, and would loop).
pkg="$ws/src/hrc_tree"
[[ -L "$pkg" ]] && rm "$pkg"
mkdir -p "$pkg"
for entry in "$root"/*; do
  name="$(basename "$entry")"
  [[ "$name" == build || "$name" == baxter_core_msgs ]] && continue
  [[ "$(readlink "$pkg/$name" 2>/dev/null)" == "$entry" ]] || ln -sfn "$entry" "$pkg/$name"
done
for link in "$pkg"/*; do                     # entries removed from the repository
  [[ -L "$link" && ! -e "$link" ]] && rm "$link"
done

if [[ -f /opt/ros/noetic/setup.bash ]]; then
  set +u
  # shellcheck source=/dev/null
  source /opt/ros/noetic/setup.bash
  set -u
fi
command -v catkin_make >/dev/null || die "catkin_make not found (run tools/setup.sh)"

# Rethink's baxter_core_msgs: the package's own copy of the definitions (same md5sums) is built in
# the workspace only when no other baxter_core_msgs is on the package path: a lab's Baxter SDK wins.
msgs="$ws/src/baxter_core_msgs"
theirs="$(rospack find baxter_core_msgs 2>/dev/null || true)"
if [[ -n "$theirs" && "$(readlink -f "$theirs")" != "$(readlink -f "$root/baxter_core_msgs")" ]]; then
  [[ -L "$msgs" ]] && rm "$msgs"
  echo "hrc_tree build: using baxter_core_msgs from $theirs"
else
  [[ "$(readlink "$msgs" 2>/dev/null)" == "$root/baxter_core_msgs" ]] || ln -sfn "$root/baxter_core_msgs" "$msgs"
fi
log="$root/build/catkin_make.log"           # quiet when it works; the whole output when it fails
if ! catkin_make -C "$ws" -DPYTHON_EXECUTABLE="$py" -DCATKIN_ENABLE_TESTING=ON >"$log" 2>&1; then
  cat "$log" >&2
  die "catkin_make failed (see above; also in build/catkin_make.log)"
fi
