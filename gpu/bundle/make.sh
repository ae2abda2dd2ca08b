#!/usr/bin/env bash
# make.sh: the GPU bundle, a folder that runs the OpenCL backend on a machine
# with nothing installed but an OpenCL driver (gpu/bundle/README.md).
#
#   bash gpu/bundle/make.sh [--quick] [--build DIR] [--jobs J] [OUT]
#
#   --quick   the quick checks only (checks.txt's q column) and no meshes:
#             what `run.sh --quick` needs (the ctest test bundle_quick)
#   --build   the build folder holding linespace_bundle (default build)
#   --jobs    reference runs at once for the expected answers (default: cores)
#   OUT       the bundle (default build/bundle); made beside it and moved in
#             place when complete
#
# `bash build.sh bundle` builds and then runs this. The bundle holds:
#   linespace          linespace_bundle, stripped: render, bench, dump, devices,
#                      play; no Embree, OpenImageIO or viewer
#   lib/               every shared library it needs but glibc's, found through
#                      its RPATH $ORIGIN/lib (ocl-icd's libOpenCL.so.1 among them)
#   lib/glibc/         glibc's own libraries and loader, for machines whose
#                      glibc is older than the binary needs (run.sh decides)
#   scenes/            the scene files and the meshes they name
#   expected/NAME.sha256  the reference's answer to each check of checks.txt
#   checks.txt, checks.sh, run.sh, bundle.txt (what it was made from)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
quick=0 build=$top/build jobs=$(nproc 2>/dev/null || echo 2) out=$top/build/bundle
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --build) build=$(cd "$2" && pwd); shift ;;
    --jobs) jobs=$2; shift ;;
    -h|--help) sed -n '2,26p' "$0"; exit 0 ;;
    -*) echo "make.sh: unknown option $1" >&2; exit 2 ;;
    *) out=$1 ;;
  esac
  shift
done
binary=$build/linespace_bundle
[ -x "$binary" ] || { echo "make.sh: $binary not found: build it first (bash build.sh)" >&2; exit 1; }
out=$(mkdir -p "$(dirname "$out")" && cd "$(dirname "$out")" && pwd)/$(basename "$out")
work=$out.making
rm -rf "$work"
mkdir -p "$work/lib/glibc" "$work/scenes" "$work/expected"
trap 'rm -rf "$work"' EXIT

# 1. The binary, and every library it loads but glibc's beside it.
glibc_names='^(linux-vdso\.so|libc\.so|libm\.so|libpthread\.so|libdl\.so|librt\.so|ld-linux-x86-64\.so)'
cp "$binary" "$work/linespace"
strip "$work/linespace"
ldd "$binary" | awk '$2 == "=>" && $3 ~ /^\// { print $1, $3 }' | while read -r soname path; do
  if ! [[ $soname =~ $glibc_names ]]; then cp -L "$path" "$work/lib/$soname"; fi
done
# glibc itself, every library of Debian's libc6 and its loader, for run.sh's fallback.
libc_dir=$(dirname "$(ldd "$binary" | awk '$1 == "libc.so.6" { print $3 }')")
for f in $(dpkg -L libc6 | grep -E "^$libc_dir/[^/]+\.so(\.[0-9]+)*$" || true); do cp -L "$f" "$work/lib/glibc/"; done
cp -L /lib64/ld-linux-x86-64.so.2 "$work/lib/glibc/"

# 2. What the system's loader finds for it now: only lib/ and glibc's own.
bad=$(ldd "$work/linespace" | awk -v lib="$work/lib/" '
  $2 == "=>" { if (index($3, lib) != 1) print $1 " => " $3; next }')
bad=$(echo "$bad" | grep -Ev "$glibc_names" || true)
if [ -n "$bad" ]; then echo "make.sh: libraries from outside the bundle:"; echo "$bad"; exit 1; fi >&2
# The newest glibc symbol version any of it needs (run.sh compares the machine's).
newest_glibc() { objdump -T "$1" 2>/dev/null | grep -o 'GLIBC_[0-9][0-9.]*' | sed 's/GLIBC_//' | sort -V | tail -n 1; }
glibc_needed=0 glibc_needed_by=""
for f in "$work/linespace" "$work"/lib/*.so*; do
  v=$(newest_glibc "$f")
  if [ -n "$v" ] && [ "$(printf '%s\n%s\n' "$glibc_needed" "$v" | sort -V | tail -n 1)" = "$v" ]; then
    [ "$v" = "$glibc_needed" ] && glibc_needed_by+=" $(basename "$f")" || glibc_needed_by=$(basename "$f")
    glibc_needed=$v
  fi
done

# 3. Scenes: the scene files, the full dragon as one of them, and the meshes (not for --quick).
if [ "$quick" = 0 ]; then
  cp "$top"/scenes/{teapot,bunny,sponza}.json "$work/scenes/"
  sed 's/"dragon_vrip_res2.ply"/"dragon_full_draco11.ply"/' "$top/scenes/dragon.json" > "$work/scenes/dragon_full.json"
  for json in "$work"/scenes/*.json; do
    mesh=$(sed -n 's/.*"mesh": *"\([^"]*\)".*/\1/p' "$json")
    found=""
    for folder in ${LINESPACE_SCENE_PATH:+${LINESPACE_SCENE_PATH//:/ }} "$top/../shared/scenes"; do
      if [ -f "$folder/$mesh" ]; then found=$folder/$mesh; break; fi
    done
    [ -n "$found" ] || { echo "make.sh: mesh $mesh of $(basename "$json") not found (LINESPACE_SCENE_PATH, ../shared/scenes)" >&2; exit 1; }
    cp "$found" "$work/scenes/"
  done
fi
cp "$here/run.sh" "$here/checks.sh" "$here/checks.txt" "$work/"

# 4. The expected answers: each check by the bundle's own binary with the reference backend.
linespace() { "$work/linespace" "$@"; }
source "$here/checks.sh"
mode=""; [ "$quick" = 1 ] && mode=quick
lines=$(check_lines "$work/checks.txt" $mode)
total=$(echo "$lines" | wc -l)
echo "make.sh: $total expected answers with the reference, $jobs at a time"
answer() {
  local name=$1; shift
  local folder=$work/answers/$name
  if ! (cd "$work" && run_check reference "$folder" "$@"); then
    echo "make.sh: check $name failed with the reference:" >&2; tail -n 3 "$folder.log" >&2; return 1
  fi
  hash_folder "$folder" > "$work/expected/$name.sha256"
  rm -rf "$folder" "$folder.log"
  echo "  $name"
}
running=0 failed=0
while read -r name command scene options; do
  # shellcheck disable=SC2086
  answer "$name" "$command" "$scene" $options &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || failed=1; running=$((running - 1)); fi
done <<< "$lines"
while [ "$running" -gt 0 ]; do wait -n || failed=1; running=$((running - 1)); done
[ "$failed" = 0 ] || { echo "make.sh: some expected answers failed" >&2; exit 1; }
rmdir "$work/answers" 2>/dev/null || true

# 5. What it was made from, and its size.
{
  echo "commit $(git -C "$top" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$top" diff --quiet HEAD 2>/dev/null || echo +changes)"
  echo "made $(date -u +%Y-%m-%dT%H:%M:%SZ) on $(. /etc/os-release && echo "$PRETTY_NAME")"
  echo "glibc_needed $glibc_needed"
  echo "glibc_needed_by $glibc_needed_by"
  echo "glibc_needed_by_linespace $(newest_glibc "$work/linespace")"
  echo "quick $quick"
  echo "checks $total"
} > "$work/bundle.txt"
rm -rf "$out"
mv "$work" "$out"
trap - EXIT
size=$(du -sb "$out" | cut -f1)
echo "make.sh: $out: $((size / 1048576)) MiB, $total checks, newest glibc symbol GLIBC_$glibc_needed ($glibc_needed_by)"
if [ "$quick" = 0 ] && [ "$size" -gt $((40 * 1048576)) ]; then
  echo "make.sh: the bundle is over 40 MiB" >&2; exit 1
fi
