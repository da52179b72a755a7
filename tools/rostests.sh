#!/usr/bin/env bash
# Run every test/*.test with rostest (make test's second half). Each test's output is shown as it
# runs and kept in build/rostest/<name>.log; at the end, one line for the totals and, for every test
# that failed, its failure messages again, so that the end of the output says what went wrong.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mkdir -p build/rostest
ok=0
failed=()
for t in test/*.test; do
  [[ -e "$t" ]] || continue
  log="build/rostest/$(basename "$t" .test).log"
  echo "hrc_tree test: rostest $t"
  if tools/with-env rostest "$t" 2>&1 | tee "$log"; then
    ok=$((ok + 1))
  else
    failed+=("$t")
    echo "hrc_tree test: FAILED $t" >&2
  fi
done
for t in "${failed[@]}"; do
  echo "---- $t: what failed (whole output: build/rostest/$(basename "$t" .test).log)"
  grep -E -A3 '\]\[(FAILURE|ERROR)\]|^(FAIL|ERROR):|Traceback|\[FATAL\]|roots not DONE' \
    "build/rostest/$(basename "$t" .test).log" | head -40 || true
done
echo "rostest: $ok passed, ${#failed[@]} failed${failed[*]:+: ${failed[*]}}"
((${#failed[@]} == 0))
