#!/usr/bin/env bash
# hrc_tree setup: system packages, then a venv at build/venv with requirements.txt.
# Debian: apt-installs the missing packages of tools/debian-packages.txt.
# Ubuntu + ROS Noetic (/opt/ros/noetic): installs nothing system-wide.
# A second run with nothing changed is a no-op (stamp: build/setup.stamp).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/build/venv"
stamp="$root/build/setup.stamp"
noetic=/opt/ros/noetic/setup.bash

die() { echo "hrc_tree setup: $*" >&2; exit 1; }

hash="$(cat "$root/requirements.txt" "$root/tools/debian-packages.txt" "$root/tools/noetic-packages.txt" \
  "$root/tools/setup.sh" \
  | sha256sum | cut -d' ' -f1)"
if [[ -f "$stamp" && "$(cat "$stamp")" == "$hash" && -x "$venv/bin/python" ]]; then
  exit 0
fi

# apt-installs the packages of list file $1 that dpkg does not know as installed.
install_packages() {
  local p missing=()
  while read -r p; do
    [[ -z "$p" ]] && continue
    if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)" != "install ok installed" ]]; then
      missing+=("$p")
    fi
  done < <(sed 's/#.*//; s/[[:space:]]//g' "$1")
  ((${#missing[@]})) || return 0
  local sudo=()
  if ((EUID != 0)); then
    command -v sudo >/dev/null || die "not root and no sudo; install: ${missing[*]}"
    sudo=(sudo)
  fi
  echo "hrc_tree setup: installing system packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q || die "apt-get update failed"
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" \
    || die "apt-get install failed: ${missing[*]}"
}

if [[ -f "$noetic" ]]; then
  echo "hrc_tree setup: ROS Noetic at /opt/ros/noetic: only what it lacks (tools/noetic-packages.txt)"
  install_packages "$root/tools/noetic-packages.txt"
elif command -v dpkg-query >/dev/null && command -v apt-get >/dev/null; then
  install_packages "$root/tools/debian-packages.txt"
else
  die "neither /opt/ros/noetic nor apt-get found: unsupported system"
fi

# The venv: system python (sees the ROS and Debian python packages), PyPI on top.
if [[ -x "$venv/bin/python" ]] && ! "$venv/bin/python" -c '' 2>/dev/null; then
  rm -rf "$venv"   # broken (e.g. the system python changed): make it again
fi
if [[ ! -x "$venv/bin/python" ]]; then
  /usr/bin/python3 -m venv --system-site-packages "$venv" \
    || die "could not create $venv with /usr/bin/python3 (is python3-venv installed?)"
fi
pip=("$venv/bin/python" -m pip install --disable-pip-version-check -q)
"${pip[@]}" -r "$root/requirements.txt" || die "pip install -r requirements.txt failed"

if [[ -f "$noetic" ]]; then
  set +u
  # shellcheck source=/dev/null
  source "$noetic"
  set -u
  if ! command -v catkin_lint >/dev/null; then
    "${pip[@]}" catkin-lint==1.6.25 || die "pip install catkin-lint failed"
  fi
fi

mkdir -p "$(dirname "$stamp")"
echo "$hash" > "$stamp"
echo "hrc_tree setup: done ($venv)"
