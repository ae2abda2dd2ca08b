#!/usr/bin/env bash
# test-bundle.sh BUILD: the ctest test bundle_quick. Makes a quick bundle from
# BUILD's linespace_bundle (make.sh checks its ldd), runs `run.sh --quick`
# in an empty environment (env -i: no LD_LIBRARY_PATH, no HOME) through the
# bundle's own loader on this machine's OpenCL driver (PoCL), and checks what
# it wrote: every check identical, a bench entry, the loader it was told to
# use. Also: a command, backend or image format that the bundle leaves out
# is refused with one line and exit status 1. Exit 77 (skip) without an
# OpenCL device, unless CI=true or LINESPACE_REQUIRE_ALL=1 (then 1).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:?usage: test-bundle.sh BUILD}" && pwd)
bundle=$build/bundle-quick out=$build/bundle-quick-out
fail() { echo "test-bundle.sh: FAILED: $*" >&2; exit 1; }

bash "$here/make.sh" --quick --build "$build" "$bundle"
echo "-- ldd $bundle/linespace"
ldd "$bundle/linespace"
outside=$(ldd "$bundle/linespace" | awk -v lib="$bundle/lib/" '$2 == "=>" && index($3, lib) != 1 {print $1}' |
          grep -Ev '^(libc|libm|libpthread|libdl|librt)\.so' || true)
[ -z "$outside" ] || fail "libraries from outside the bundle: $outside"
[ -x "$bundle/lib/glibc/ld-linux-x86-64.so.2" ] || fail "no loader in lib/glibc"
[ -e "$bundle/lib/libOpenCL.so.1" ] || fail "no libOpenCL.so.1 in lib/"

# What the bundle leaves out: one line on stderr, exit status 1, no output file.
refused() {  # refused WHAT ARGS...
  local what=$1 err rc=0
  shift
  err=$("$bundle/linespace" "$@" 2>&1 >/dev/null) || rc=$?
  [ "$rc" = 1 ] || fail "'$*' exited $rc, not 1"
  [ "$(printf '%s\n' "$err" | wc -l)" = 1 ] || fail "'$*' said more than one line: $err"
  [[ $err == *"$what"* ]] || fail "'$*' did not name $what: $err"
  echo "refused: linespace $* -> $err"
}
refused "not in this build" view cornell
refused "not in this build" accuracy cornell --size 8x8
refused "embree" render cornell --size 8x8 --backend embree -o "$build/bundle-refused.png"
refused "PNG only" render cornell --size 8x8 --structure grid -o "$build/bundle-refused.exr"
[ ! -e "$build/bundle-refused.png" ] && [ ! -e "$build/bundle-refused.exr" ] || fail "a refused render wrote a file"

rm -rf "$out"
rc=0
env -i bash "$bundle/run.sh" --quick --loader bundle "$out" || rc=$?
if [ "$rc" = 3 ]; then
  echo "test-bundle.sh: no OpenCL driver or device here" >&2
  if [ "${CI:-}" = true ] || [ "${LINESPACE_REQUIRE_ALL:-}" = 1 ]; then exit 1; fi
  exit 77
fi
[ "$rc" = 0 ] || fail "run.sh --quick exited $rc"
summary=$out/summary.json
[ -s "$summary" ] || fail "no $summary"
python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$summary" || fail "summary.json is not JSON"
quick_checks=$(grep -c '^[^#].* q ' "$bundle/checks.txt")
[ "$(grep -o '"identical": true' "$summary" | wc -l)" = "$quick_checks" ] || fail "not all $quick_checks checks identical"
! grep -q '"identical": false\|"identical": null' "$summary" || fail "a check differed or failed"
grep -q '"loader": "bundle"' "$summary" || fail "run.sh did not use the bundle's loader"
grep -q '"label": "cornell quick", "bench"' "$summary" || fail "no bench entry"
grep -q '"driver_version"' "$summary" || fail "no device in the summary"
[ "$(find "$out" -type f | wc -l)" -le 8 ] || fail "more than 8 files in OUT"
echo "test-bundle.sh: passed"
