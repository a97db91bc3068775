# Sourced by the pipeline tests: expect_refusal NAME PATTERN SCENE runs discretize on SCENE into
# $W/bad and fails (through the caller's fail()) unless it exits non-zero, names PATTERN on
# stderr and writes no 1.dat.
expect_refusal() {
  rm -rf "$W/bad"
  if "$B/discretize" "$3" -o "$W/bad" 2>"$W/err"; then fail "$1: accepted"; fi
  grep -q "$2" "$W/err" || { cat "$W/err"; fail "$1: message lacks '$2'"; }
  test ! -e "$W/bad/1.dat" || fail "$1: 1.dat written"
  echo "refused ($1): $(head -1 "$W/err")"
}
