# Shared helpers of the bench and figure scripts (sourced).
# run_scene BUILD SCENEFILE DIR [KEY=VALUE ...]: discretize + fc + dlsph in DIR on a copy of
# the scene with the given scene keys replaced or added (e.g. spacing=0.0025 steps=1200).
run_scene() {
  _b=$1; _scene=$2; _dir=$3; shift 3
  mkdir -p "$_dir"
  cp "$_scene" "$_dir/scene.txt"
  # Rasters a terrain scene names beside itself.
  for _r in "$(dirname "$_scene")"/*.tif "$(dirname "$_scene")"/*.asc; do
    [ -f "$_r" ] && cp "$_r" "$_dir/"
  done
  for kv in "$@"; do set_key "$_dir/scene.txt" "${kv%%=*}" "${kv#*=}"; done
  "$_b/discretize" "$_dir/scene.txt" -o "$_dir" 2>"$_dir/discretize.log"
  "$_b/fc" -C "$_dir" 2>"$_dir/fc.log"
  "$_b/dlsph" -C "$_dir" 2>"$_dir/dlsph.log"
}
# set_key FILE KEY VALUE: replaces (or adds) a 'KEY value' line of a scene file.
set_key() {
  if grep -q "^$2 " "$1"; then sed -i "s|^$2 .*|$2 $3|" "$1"; else echo "$2 $3" >> "$1"; fi
}
# summary_field DIR NAME: a number from the dlsph summary line ('wall', 'particle-steps/s', ...)
summary_field() {
  grep '^summary:' "$1/dlsph.log" | sed "s|.*  $2 \([-+0-9.e]*\)[ ].*|\1|"
}
# median of the arguments
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{print (NR%2)?a[(NR+1)/2]:(a[NR/2]+a[NR/2+1])/2}'; }
# stale BUILD SCENEFILE DIR: true when DIR holds no run, or one older than the scene file or
# the tools (then the caller runs it again).
stale() {
  [ ! -f "$3/MOVE.MGF" ] || [ "$2" -nt "$3/MOVE.MGF" ] || [ "$1/dlsph" -nt "$3/MOVE.MGF" ] ||
    [ "$1/discretize" -nt "$3/MOVE.MGF" ]
}
# ensure_run BUILD OUT SCENE: the run of data/SCENE in OUT/SCENE, made when missing or older
# than the scene file or the tools.
ensure_run() {
  _root=$(cd "$(dirname "$0")/../.." 2>/dev/null && pwd)
  [ -f "$_root/data/$3/scene.txt" ] || _root=$(cd "$(dirname "$0")/.." && pwd)
  if stale "$1" "$_root/data/$3/scene.txt" "$2/$3"; then
    if ! run_scene "$1" "$_root/data/$3/scene.txt" "$2/$3"; then
      echo "the run of data/$3 failed:"; tail -3 "$2/$3"/*.log; return 1
    fi
  fi
}
# check_case VERDICTS LABEL BOUND CMD...: runs a validation tool with --max-error BOUND (none
# when BOUND is '-'), shows its output and appends 'PASS LABEL' or 'FAIL LABEL' to the file
# VERDICTS; a tool that fails for another reason (exit status other than 0 and 3) stops.
check_case() {
  _v=$1; _label=$2; _bound=$3; shift 3
  if [ "$_bound" = - ]; then "$@"; echo "   -> reported only (no bound)"; return 0; fi
  _st=0; "$@" --max-error "$_bound" || _st=$?
  case $_st in
    0) echo "   -> PASS (bound $_bound)"; echo "PASS $_label" >> "$_v" ;;
    3) echo "   -> FAIL (bound $_bound)"; echo "FAIL $_label" >> "$_v" ;;
    *) echo "   -> the tool failed (status $_st)"; return 1 ;;
  esac
}
# bench_point RUNS BUILD SCENEFILE DIR KEY=VALUE...: runs the scene RUNS times into DIR and
# sets W (median wall time [s]), NP (particles), RATE (particle-steps/s over STEPS, which the
# caller sets) and ITS (solver iterations per step).
bench_point() {
  _runs=$1; shift
  _walls=""
  for _r in $(seq "$_runs"); do
    run_scene "$@"
    _walls="$_walls $(summary_field "$3" wall)"
  done
  W=$(median $_walls)
  NP=$(grep -m1 ' N ' "$3/2.dat" | awk '{print $1}')
  RATE=$(awk -v np="$NP" -v n="${STEPS:-0}" -v w="$W" 'BEGIN{printf "%.3g", (w > 0) ? np*n/w : 0}')
  ITS=$(grep '^summary:' "$3/dlsph.log" | sed 's|.*solver iterations/step \([^ ]*\).*|\1|')
}
# check_measure VERDICTS LABEL BOUND MEASURE FIELD CMD...: runs a validation tool, shows its
# output and judges field FIELD of its line MEASURE against BOUND (PASS / FAIL into VERDICTS).
check_measure() {
  _v=$1; _label=$2; _bound=$3; _measure=$4; _field=$5; shift 5
  _out=$("$@") || { echo "$_out"; echo "   -> the tool failed"; return 1; }
  echo "$_out"
  _val=$(echo "$_out" | awk -v m="$_measure" -v f="$_field" '$1 == m {print $f}')
  if awk -v x="$_val" -v b="$_bound" 'BEGIN{exit !(x != "" && x <= b)}'; then
    echo "   -> PASS ($_measure $_val, bound $_bound)"; echo "PASS $_label" >> "$_v"
  else
    echo "   -> FAIL ($_measure $_val, bound $_bound)"; echo "FAIL $_label" >> "$_v"
  fi
}
# restart_pair BUILD SCENE DIR N1 N2: DIR/one runs N1 + N2 steps at once; DIR/two runs N1, then
# N2 more from its RESTART.DAT (kept as DIR/two/R.DAT). The caller compares the two.
restart_pair() {
  for _d in one two; do
    "$1/discretize" "$2" -o "$3/$_d" 2>/dev/null
    "$1/fc" -C "$3/$_d" 2>/dev/null
  done
  "$1/dlsph" -C "$3/one" -q --steps $(($4 + $5))
  "$1/dlsph" -C "$3/two" -q --steps "$4"
  mv "$3/two/RESTART.DAT" "$3/two/R.DAT"
  "$1/dlsph" -C "$3/two" -q --steps "$5" --restart R.DAT
}
# same_data A B: the data lines (not the comment lines) of two files are identical.
same_data() {
  grep -v '^#' "$1" > "$1.data"; grep -v '^#' "$2" > "$2.data"
  cmp -s "$1.data" "$2.data"
}
