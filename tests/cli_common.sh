# Shared by the command-line test scripts (sourced): they set $pixsrp, $work and fail=0 first.

# expect_bad DESCRIPTION PATTERN OUTPUT ARGS...: `pixsrp ARGS` must exit with status 2, print one
# line on stderr matching PATTERN, write no OUTPUT (give "" for none) and leave no temporary file.
expect_bad() {
  local what=$1 pattern=$2 output=$3
  shift 3
  "$pixsrp" "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL $what: exit status $rc, expected 2"; fail=1; fi
  if [ "$(wc -l <"$work/err")" -ne 1 ]; then echo "FAIL $what: stderr is not one line:"; cat "$work/err"; fail=1; fi
  if ! grep -qE -- "$pattern" "$work/err"; then echo "FAIL $what: stderr does not match '$pattern':"; cat "$work/err"; fail=1; fi
  if [ -n "$output" ] && [ -e "$output" ]; then echo "FAIL $what: an output file was written"; fail=1; rm -f "$output"; fi
  if ls "$work" | grep -q tmp; then echo "FAIL $what: a temporary file was left"; fail=1; fi
}
