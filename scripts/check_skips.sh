#!/usr/bin/env bash
# check_skips.sh JUNIT.xml EXPECTED.txt: fails (exit 1) when a test in ctest's JUnit output did
# not run for a reason other than a skip message beginning with a line of EXPECTED.txt.
set -euo pipefail
junit="$1" expected="$2"
[ -f "$junit" ] || { echo "check_skips: $junit: not found (ctest --output-junit)" >&2; exit 1; }
# One line per test that did not run: "name<TAB>message" (the line after gtest's "Skipped").
notrun="$(awk '
  /<testcase / { name = $0; sub(/.*<testcase name="/, "", name); sub(/".*/, "", name);
                 skip = ($0 ~ /status="notrun"/); msg = ""; next_is_msg = 0; next }
  skip && next_is_msg { msg = $0; next_is_msg = 0 }
  skip && /: Skipped$/ { next_is_msg = 1 }
  skip && /<\/testcase>/ { printf "%s\t%s\n", name, msg; skip = 0 }
' "$junit")"
bad=0
while IFS=$'\t' read -r name msg; do
  [ -n "$name" ] || continue
  ok=0
  while IFS= read -r prefix; do
    case "$prefix" in ''|'#'*) continue ;; esac
    [[ "$msg" == "$prefix"* ]] && ok=1
  done < "$expected"
  if [ "$ok" = 1 ]; then
    echo "valvesph: skipped (declared in $(basename "$expected")): $name: $msg"
  else
    echo "valvesph: test did not run: $name: ${msg:-no skip message} (not a declared skip, see $expected)" >&2
    bad=1
  fi
done <<< "$notrun"
exit "$bad"
