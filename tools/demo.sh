#!/usr/bin/env bash
# hrc_tree demo: the paper's tea-table run in simulation, headless, to its end (make demo).
# Writes build/demo/: events.log, summary.json, run.bag, fig5.png (the timing diagram), fig5.csv.
# Exit status 0 when the task was done.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/build/demo"
rm -rf "$out"
mkdir -p "$out"
echo "hrc_tree demo: the paper's tea-table run in PyBullet (headless; gui:=true opens the window)"
# roslaunch's own lines are dropped; the nodes' logs go to ~/.ros/log; the run's log is run_report's
# (run_report ends the launch when the task is done: roslaunch then reports the required node gone).
"$root/tools/with-env" roslaunch --skip-log-check hrc_tree tea_table_sim.launch report:=true record:=true \
  output:=log out:="$out" "$@" 2>&1 | sed -u -e 's/\x1b\[[0-9;]*m//g' -e 's/\x1b\]2;[^\x07]*\x07//g' \
  | grep --line-buffered -v -E -e '^\s*$' -e '^(\.\.\. logging|started roslaunch|auto-starting|process\[|setting /run_id|ROS_MASTER_URI|\[[a-z_0-9-]+\] killing|shutting down|\.\.\. shutting|done|SUMMARY|=|PARAMETERS| \* /|NODES|  /|    [a-z_]+ \(|Checking log|Done checking|Press Ctrl-C|REQUIRED process|process has died|log file:|Initiating shutdown|started core service|process has finished cleanly|pybullet build time|\[ WARN\] \[[0-9.]*\]: /use_sim_time)' \
  || true
[[ -f "$out/summary.json" ]] || { echo "hrc_tree demo: the run ended without a summary (see ~/.ros/log/latest)" >&2; exit 1; }
"$root/tools/with-env" rosrun hrc_tree timeline "$out/run.bag" -o "$out/fig5.png" --csv "$out/fig5.csv" \
  --title "The paper's tea-table run in simulation (make demo)"
echo "hrc_tree demo: wrote $out/fig5.png, $out/events.log, $out/summary.json"
"$root/tools/with-env" python -c 'import json, sys; sys.exit(0 if json.load(open(sys.argv[1]))["completed"] else 1)' \
  "$out/summary.json"
