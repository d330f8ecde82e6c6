#!/usr/bin/env bash
# Error-handling audit of the nusselt command line (issue 7): every user-facing error prints
# one line "nusselt <cmd>: error: ..." on stderr and exits 2; output files are never
# half-written (nothing is created on error, an existing file is left untouched, no
# temporary files are left behind).
#
#   cli_errors.sh NUSSELT CASE     run one case (ctest runs each as its own test)
#   cli_errors.sh NUSSELT --list   print the case names
set -u
bin=$1
case_name=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/nusselt-cli-errors.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failed=0

# expect CODE STDERR_REGEX ARGS...: runs nusselt ARGS, checks the exit code and that stderr
# is exactly one line matching the regex (extended, case-sensitive).
expect() {
  local code=$1 regex=$2
  shift 2
  "$bin" "$@" > out.txt 2> err.txt
  local rc=$?
  local lines
  lines=$(wc -l < err.txt)
  if [ "$rc" != "$code" ]; then
    echo "FAIL: nusselt $*: exit code $rc, expected $code; stderr: $(cat err.txt)"
    failed=1
  elif ! grep -Eq -- "$regex" err.txt; then
    echo "FAIL: nusselt $*: stderr does not match /$regex/: $(cat err.txt)"
    failed=1
  elif [ "$code" = 2 ] && [ "$lines" != 1 ]; then
    echo "FAIL: nusselt $*: expected one line on stderr, got $lines: $(cat err.txt)"
    failed=1
  else
    echo "ok: nusselt $* -> $rc: $(head -1 err.txt)"
  fi
}

# no_leftovers DIR: no temporary files (*.tmp*) in DIR.
no_leftovers() {
  local left
  left=$(find "$1" -maxdepth 1 -name '*.tmp*' | head -5)
  if [ -n "$left" ]; then
    echo "FAIL: temporary files left behind: $left"
    failed=1
  fi
}

unchanged() { # unchanged FILE CONTENT
  if [ "$(cat "$1")" != "$2" ]; then
    echo "FAIL: $1 was modified on error: $(head -c 200 "$1")"
    failed=1
  fi
}

L='--alpha 0.3 --beta 0.2'
cases=(sample_no_map sample_bad_map sample_bad_type sample_bad_pattern sample_no_mode
  sample_two_modes sample_alpha_without_beta sample_world_no_normal sample_sphere_no_point
  sample_sphere_arity sample_sphere_unparsable sample_sphere_radius sample_zero_normal
  sample_inf_point sample_sun_zero_dir sample_sun_angle sample_alpha_range sample_beta_range
  sample_alpha_nan sample_count_text sample_count_negative sample_unknown_option
  sample_bad_extension sample_missing_dir sample_output_is_dir sample_existing_untouched
  sample_existing_untouched_npy sample_write_ok cap_missing cap_alpha_range cap_beta_range
  cap_type cap_unparsable cap_extra main_unknown_command main_no_command selftest_samples
  selftest_threads)

run_case() {
  case $1 in
  sample_no_map) expect 2 'nusselt sample: error: --map is required' sample $L ;;
  sample_bad_map) expect 2 "nusselt sample: error: unknown map 'bogus'" sample --map bogus $L ;;
  sample_bad_type) expect 2 'nusselt sample: error: --type' sample --map cone --type half $L ;;
  sample_bad_pattern) expect 2 "unknown pattern 'x'" sample --map cone $L --pattern x ;;
  sample_no_mode) expect 2 'give exactly one of --alpha/--beta, --sphere' sample --map radial ;;
  sample_two_modes) expect 2 'give exactly one of' sample --map radial $L --sun 0,0,1,0.1 --normal 0,0,1 ;;
  sample_alpha_without_beta) expect 2 '--alpha and --beta go together' sample --map radial --alpha 0.1 ;;
  sample_world_no_normal) expect 2 '--normal is required' sample --map radial --sphere 0,0,2,1 --point 0,0,0 ;;
  sample_sphere_no_point) expect 2 '--sphere needs --point' sample --map radial --sphere 0,0,2,1 --normal 0,0,1 ;;
  sample_sphere_arity) expect 2 "--sphere: expected 4 comma-separated numbers, got '0,0,2'" sample --map radial --sphere 0,0,2 --point 0,0,0 --normal 0,0,1 ;;
  sample_sphere_unparsable) expect 2 "--sphere: cannot parse" sample --map radial --sphere a,b,c,d --point 0,0,0 --normal 0,0,1 ;;
  sample_sphere_radius) expect 2 'radius must be positive' sample --map radial --sphere 0,0,2,-1 --point 0,0,0 --normal 0,0,1 ;;
  sample_zero_normal) expect 2 'normal has zero length' sample --map radial --sphere 0,0,2,1 --point 0,0,0 --normal 0,0,0 ;;
  sample_inf_point) expect 2 '--point: value is NaN or infinite' sample --map radial --sphere 0,0,2,1 --point 0,0,inf --normal 0,0,1 ;;
  sample_sun_zero_dir) expect 2 'light direction has zero length' sample --map radial --sun 0,0,0,0.1 --normal 0,0,1 ;;
  sample_sun_angle) expect 2 'must be in \[0, pi/2\]' sample --map radial --sun 0,0,1,2 --normal 0,0,1 ;;
  sample_alpha_range) expect 2 'alpha \(cap half-angle\) must be in \[0, pi/2\]' sample --map cone --alpha 2 --beta 0 ;;
  sample_beta_range) expect 2 'beta \(elevation of the cap centre\) must be in' sample --map cone --alpha 0.1 --beta -2 ;;
  sample_alpha_nan) expect 2 'NaN or infinite' sample --map cone --alpha nan --beta 0 ;;
  sample_count_text) expect 2 '--count' sample --map cone $L --count abc ;;
  # A negative count must be a usage error naming --count, not a wrapped-around reserve().
  sample_count_negative) expect 2 '--count' sample --map cone $L --count -5 ;;
  sample_unknown_option) expect 2 'not expected: --bogus' sample --map cone $L --bogus ;;
  sample_bad_extension)
    expect 2 "-o: output must end in .csv or .npy, got 'x.txt'" sample --map cone $L -o x.txt
    [ -e x.txt ] && { echo "FAIL: x.txt created"; failed=1; } ;;
  sample_missing_dir)
    expect 2 "cannot write 'nodir/x.csv'" sample --map cone $L -o nodir/x.csv
    [ -e nodir ] && { echo "FAIL: nodir created"; failed=1; } ;;
  sample_output_is_dir)
    mkdir d.csv
    expect 2 "d.csv" sample --map cone $L -o d.csv
    no_leftovers . ;;
  sample_existing_untouched)
    echo KEEP > keep.csv
    expect 2 'alpha \(cap half-angle\)' sample --map cone --alpha 3 --beta 0 -o keep.csv
    unchanged keep.csv KEEP
    expect 2 'unknown map' sample --map nope $L -o keep.csv
    unchanged keep.csv KEEP
    no_leftovers . ;;
  sample_existing_untouched_npy)
    echo KEEP > keep.npy
    expect 2 'normal has zero length' sample --map radial --sun 0,0,1,0.1 --normal 0,0,0 -o keep.npy
    unchanged keep.npy KEEP
    no_leftovers . ;;
  sample_write_ok)
    echo OLD > ok.csv
    "$bin" sample --map radial $L --count 100 -o ok.csv 2> err.txt || { echo "FAIL: write: $(cat err.txt)"; failed=1; }
    [ "$(wc -l < ok.csv)" = 101 ] || { echo "FAIL: ok.csv has $(wc -l < ok.csv) lines, expected 101"; failed=1; }
    "$bin" sample --map radial $L --count 100 -o ok.npy 2> err.txt || { echo "FAIL: write npy: $(cat err.txt)"; failed=1; }
    [ "$(head -c 6 ok.npy | tail -c 5)" = NUMPY ] || { echo "FAIL: ok.npy is not .npy"; failed=1; }
    no_leftovers . ;;
  cap_missing) expect 2 'nusselt cap: error: --alpha is required' cap ;;
  cap_alpha_range) expect 2 'nusselt cap: error: alpha \(cap half-angle\) must be in' cap --alpha 2 --beta 0 ;;
  cap_beta_range) expect 2 'nusselt cap: error: beta' cap --alpha 0.1 --beta 3 ;;
  cap_type) expect 2 'nusselt cap: error: --type' cap --alpha 0.1 --beta 0 --type x ;;
  cap_unparsable) expect 2 'nusselt cap: error: .*--alpha' cap --alpha x --beta 0 ;;
  cap_extra) expect 2 'nusselt cap: error: .*extra' cap --alpha 0.1 --beta 0 extra ;;
  main_unknown_command) expect 2 "nusselt: error: unknown command 'bogus'" bogus ;;
  main_no_command)
    "$bin" > out.txt 2> err.txt
    rc=$?
    [ $rc = 2 ] && grep -q 'usage: nusselt <command>' err.txt || { echo "FAIL: no command: exit $rc"; failed=1; } ;;
  selftest_samples) expect 2 'nusselt selftest: error: --samples' selftest --samples 0 ;;
  selftest_threads) expect 2 'nusselt selftest: error: --threads' selftest --threads 5000 ;;
  *) echo "unknown case $1"; exit 2 ;;
  esac
}

if [ "$case_name" = --list ]; then
  printf '%s\n' "${cases[@]}"
  exit 0
fi
run_case "$case_name"
exit $failed
