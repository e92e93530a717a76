#!/bin/sh
# One line per conformance case from the last CTest run in BUILD_DIR
# (default: build): the case, PASS/FAIL and the metrics or the reason.
#   ctest --test-dir build -L conformance -j2; tests/conformance/summarize.sh build
log="${1:-build}/Testing/Temporary/LastTest.log"
[ -f "$log" ] || { echo "no $log: run ctest first" >&2; exit 2; }
awk '
  function flush() {
    if (name == "") return
    printf "%-58s %s %s\n", name, (passed ? "PASS" : "FAIL"), detail
    name = ""; detail = ""; passed = 0
  }
  /^[0-9]+\/[0-9]+ Test: conformance\./ { flush(); name = $3; sub(/^conformance\./, "", name) }
  name != "" && /^(PASS|FAIL) class=/ { $1 = ""; detail = $0 detail }
  name != "" && /does not export/ { detail = detail " " $0 }
  name != "" && /exited with/ { if (detail == "") detail = " Candela crashed or failed: " $0 }
  name != "" && /^Test Passed/ { passed = 1 }
  name != "" && /^line [0-9]+:/ { if (++lines <= 1) detail = detail " first diff at " $0 }
  name != "" && /^Test Failed/ { lines = 0 }
  END { flush() }
' "$log" | sort
