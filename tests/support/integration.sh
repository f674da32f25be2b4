# Shared by the scripts in tests/integration (sourced, not run): the failure count, the steel block
# the fault tests run, and the closing verdict.

failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# finish MESSAGE: exits 1 after any failure, else prints MESSAGE and exits 0.
finish() {
  if ((failures > 0)); then
    echo "$failures failure(s)"
    exit 1
  fi
  echo "$1"
}

# steel_block EDGE_MM [TOML...]: a deck of an elastic steel cube of EDGE_MM millimetres (1 mm
# particles) drifting at 1 m/s, with a history row every step, one field output at t = 0 and the
# extra TOML lines given (e.g. a [checkpoint] table).
steel_block() {
  local edge=$1
  shift
  printf '%s\n' "[run]" "end_time = 1.0" "[output]" "history_interval = 0" "interval = 1.0" "$@" \
    "[[material]]" 'name = "steel"' 'include = "materials/steel_elastic.toml"' \
    "[[body]]" 'name = "block"' 'material = "steel"' "spacing = 1e-3" \
    "shape = { kind = \"box\", min = [0, 0, 0], max = [${edge}e-3, ${edge}e-3, ${edge}e-3] }" "velocity = [0, 0, 1]"
}
