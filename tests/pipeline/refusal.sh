# Shared helpers of the pipeline tests (sourced). expect_refusal NAME PATTERN SCENE [OPTION...] runs discretize on
# SCENE (with the options) into $W/bad and fails (through the caller's fail()) unless it exits
# non-zero, names PATTERN on stderr and writes no 1.dat.
expect_refusal() {
  name=$1; pattern=$2; scene=$3; shift 3
  rm -rf "$W/bad"
  if "$B/discretize" "$scene" -o "$W/bad" "$@" 2>"$W/err"; then fail "$name: accepted"; fi
  grep -q "$pattern" "$W/err" || { cat "$W/err"; fail "$name: message lacks '$pattern'"; }
  test ! -e "$W/bad/1.dat" || fail "$name: 1.dat written"
  echo "refused ($name): $(head -1 "$W/err")"
}

# expect_failure PATTERN CMD...: CMD must exit non-zero and print PATTERN on stderr.
expect_failure() {
  pattern=$1; shift
  set +e; "$@" 2>"$W/err" >/dev/null; rc=$?; set -e
  [ "$rc" != 0 ] || fail "'$*' exited 0, expected a refusal"
  grep -q -- "$pattern" "$W/err" || fail "'$*': message lacks '$pattern': $(cat "$W/err")"
  echo "refused: $(head -1 "$W/err")"
}
