#!/usr/bin/env bash
# run.sh: the GPU run of the bundle (gpu/bundle/README.md) in one visit of at
# most 8 minutes: find the OpenCL driver, check the device's buffers and
# images against the reference's SHA-256s, then measure the thesis' tables.
#
#   bash run.sh [--quick] [--budget SECONDS] [--loader auto|system|bundle] [--device D]
#               [--steps 2,3,4,5,6] [--scenes bunny,cornell,teapot,sponza,dragon_full] [OUT]
#
#   --quick    the quick checks (cornell) and one small bench: proves the bundle
#              works (on PoCL, here), measures nothing worth reporting
#   --budget   wall time for all steps (default 450; --quick 300); a step that
#              would start after it is skipped and says so
#   --loader   system: the machine's glibc; bundle: lib/glibc's loader and
#              libraries; auto (default): the bundle's where the machine's
#              glibc is older than the binary needs (bundle.txt), or where
#              the system's cannot start it
#   --device   the OpenCL device (index or name, see devices.json); default:
#              the first GPU
#   --steps    which of steps 2-6 below to run (default all; step 1 always runs)
#   --scenes   the scenes of steps 3, 5 and 6, in this order (default: all five,
#              the bunny first; --quick: cornell)
#   OUT        at most 8 files: summary.json (rewritten after every step, so a
#              run cut short still leaves one), run.log, a few PNGs. Default:
#              $OUT, else the folder out/ beside run.sh
#
# Steps, the most important first: 1 driver search (exit 3 within a minute when
# there is no OpenCL driver or device, with the evidence), 2 the quick
# equivalence checks, 3 Table 1 (build time and memory at the thesis'
# settings and the defaults, with the unsorted fps; the bunny first), 4 the
# other equivalence checks, 5 Tables 6-10 (fps of each approximate method and
# sort), 6 play orbit:36 with both --opencl-passes. Exit status: 0 when every
# check was identical and every step ran; 1 when a check differed, failed or
# a step was skipped or failed; 3 without a driver.
set -uo pipefail
B=$(cd "$(dirname "$0")" && pwd)
export PATH=${PATH:-/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin}:/usr/local/nvidia/bin
start=$(date +%s)
quick=0 budget="" loader=auto device="" steps=2,3,4,5,6 scene_names=""
out=${OUT:-$B/out}
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --budget) budget=$2; shift ;;
    --loader) loader=$2; shift ;;
    --device) device=$2; shift ;;
    --steps) steps=$2; shift ;;
    --scenes) scene_names=$2; shift ;;
    -h|--help) sed -n '2,36p' "$0"; exit 0 ;;
    -*) echo "run.sh: unknown option $1" >&2; exit 2 ;;
    *) out=$1 ;;
  esac
  shift
done
case "$loader" in auto|system|bundle) ;; *) echo "run.sh: --loader takes auto, system or bundle" >&2; exit 2 ;; esac
[ -n "$budget" ] || budget=$([ "$quick" = 1 ] && echo 300 || echo 450)
[ -n "$scene_names" ] || scene_names=$([ "$quick" = 1 ] && echo cornell || echo bunny,cornell,teapot,sponza,dragon_full)
scenes=()
for name in ${scene_names//,/ }; do
  if [ "$name" = cornell ]; then scenes+=(cornell)
  elif [ -f "$B/scenes/$name.json" ]; then scenes+=("scenes/$name.json")
  else echo "run.sh: no scene '$name' in this bundle (cornell or scenes/*.json)"; exit 2; fi >&2
done
mkdir -p "$out" || { echo "run.sh: cannot make $out" >&2; exit 2; }
out=$(cd "$out" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export HOME=${HOME:-$tmp/home}  # the OpenCL drivers' kernel caches
mkdir -p "$HOME" "$tmp/json/equivalence" "$tmp/json/table1" "$tmp/json/tables6_10" "$tmp/json/play" "$tmp/json/steps"
exec > >(tee "$out/run.log") 2>&1
status=0

# ---------------------------------------------------------------------------
# The summary: JSON written from its parts after every step.
json_str() {
  local s=$1
  s=${s//\\/\\\\}; s=${s//\"/\\\"}; s=${s//$'\n'/\\n}; s=${s//$'\t'/\\t}; s=${s//$'\r'/}
  printf '"%s"' "$s"
}
json_list() {  # the JSON values in the files of folder $1, as one array
  local first=1 f
  printf '['
  for f in "$1"/*.json; do
    [ -e "$f" ] || continue
    [ "$first" = 1 ] || printf ','
    first=0
    cat "$f"
  done
  printf ']'
}
entry=0
add_entry() {  # add_entry PART JSON: one more value of a list
  entry=$((entry + 1))
  printf '%s\n' "$2" > "$tmp/json/$1/$(printf '%05d' "$entry").json"
}
machine_json='{}' devices_json='null'
write_summary() {
  {
    printf '{"bundle": {'
    local first=1 key value
    while read -r key value; do
      [ "$first" = 1 ] || printf ', '
      first=0
      printf '%s: %s' "$(json_str "$key")" "$(json_str "$value")"
    done < "$B/bundle.txt"
    printf '},\n"machine": %s,\n"opencl": %s,\n' "$machine_json" "$devices_json"
    printf '"seconds": %s, "quick": %s,\n' "$(($(date +%s) - start))" "$([ "$quick" = 1 ] && echo true || echo false)"
    printf '"steps": '; json_list "$tmp/json/steps"; printf ',\n'
    printf '"equivalence": '; json_list "$tmp/json/equivalence"; printf ',\n'
    printf '"table1": '; json_list "$tmp/json/table1"; printf ',\n'
    printf '"tables6_10": '; json_list "$tmp/json/tables6_10"; printf ',\n'
    printf '"play": '; json_list "$tmp/json/play"; printf '}\n'
  } > "$out/.summary.json.tmp" && mv "$out/.summary.json.tmp" "$out/summary.json"
}

# Seconds left for one command: what the budget leaves, at most 150.
seconds_left() {
  local left=$((start + budget - $(date +%s)))
  [ "$left" -gt 150 ] && left=150
  echo "$left"
}
# step NAME FUNCTION: run a step unless the budget is spent; record it either way.
step() {
  local name=$1 fn=$2 t0 result
  t0=$(date +%s)
  if [[ ",$steps," != *",${name%%.*},"* ]]; then
    return 0
  elif [ "$(seconds_left)" -lt 10 ]; then
    echo "== $name: skipped (the budget of $budget s is spent)"
    add_entry steps "{\"step\": $(json_str "$name"), \"status\": \"skipped: budget spent\"}"
    status=1
  else
    echo "== $name"
    if "$fn"; then result=done; else result=failed; status=1; fi
    add_entry steps "{\"step\": $(json_str "$name"), \"status\": \"$result\", \"seconds\": $(($(date +%s) - t0))}"
  fi
  write_summary
}

# ---------------------------------------------------------------------------
# 1. The driver: glibc, the GPU, NVIDIA's OpenCL library, an ICD file naming it.
evidence() {
  echo "run.sh: $1"
  echo "-- /usr/local/nvidia:"; ls -lR /usr/local/nvidia 2>&1 | head -n 40
  echo "-- ldconfig -p | grep -i nvidia:"; ldconfig -p 2>/dev/null | grep -i nvidia || echo "(none)"
  echo "-- /etc/OpenCL/vendors:"; ls -l /etc/OpenCL/vendors 2>&1
  machine_json="{\"error\": $(json_str "$1")}"
  write_summary
  exit 3
}
is_elf64() { [ "$(od -An -tx1 -j4 -N1 "$1" 2>/dev/null | tr -d ' ')" = 02 ]; }
glibc_line=$(ldd --version 2>/dev/null | head -n 1)
machine_glibc=$(getconf GNU_LIBC_VERSION 2>/dev/null | awk '{print $2}')
echo "== 1. OpenCL driver"
echo "glibc: ${glibc_line:-unknown} (getconf: ${machine_glibc:-unknown}); the bundle needs GLIBC_$(awk '$1 == "glibc_needed" {print $2}' "$B/bundle.txt")"
smi_line="(no nvidia-smi)"
if command -v nvidia-smi >/dev/null 2>&1; then
  smi_line=$(nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1 | head -n 1)
fi
echo "nvidia-smi: $smi_line"
nvidia_lib=""
for candidate in $(ldconfig -p 2>/dev/null | awk '/libnvidia-opencl\.so/ && /x86-64/ {print $NF}') \
                 /usr/local/nvidia/lib64/libnvidia-opencl.so* /usr/local/nvidia/lib/libnvidia-opencl.so* \
                 /usr/lib/x86_64-linux-gnu/libnvidia-opencl.so*; do
  if [ -f "$candidate" ] && is_elf64 "$candidate"; then nvidia_lib=$candidate; break; fi
done
vendors=$tmp/vendors
mkdir -p "$vendors"
cp /etc/OpenCL/vendors/*.icd "$vendors/" 2>/dev/null || true
driver_dirs=""
if [ -n "$nvidia_lib" ]; then
  echo "NVIDIA OpenCL library: $nvidia_lib"
  echo "$nvidia_lib" > "$vendors/nvidia.icd"  # the full path: the loader needs no search
  driver_dirs=$(dirname "$nvidia_lib")
else
  echo "NVIDIA OpenCL library: not found (ldconfig -p, /usr/local/nvidia/lib64, /usr/local/nvidia/lib, /usr/lib/x86_64-linux-gnu)"
fi
ls "$vendors"/*.icd >/dev/null 2>&1 || evidence "no OpenCL driver: no NVIDIA OpenCL library and no ICD in /etc/OpenCL/vendors"
export OCL_ICD_VENDORS=$vendors
echo "ICDs: $(for f in "$vendors"/*.icd; do printf '%s -> %s; ' "$(basename "$f")" "$(cat "$f")"; done)"

# The loader: the machine's, or the bundle's own glibc where the machine's is older.
needed=$(awk '$1 == "glibc_needed" {print $2}' "$B/bundle.txt")
older() { [ "$1" != "$2" ] && [ "$(printf '%s\n%s\n' "$1" "$2" | sort -V | head -n 1)" = "$1" ]; }
if [ "$loader" = auto ]; then
  loader=system
  if [ -z "$machine_glibc" ] || older "$machine_glibc" "$needed"; then loader=bundle; fi
fi
if [ "$loader" = system ]; then
  [ -n "$driver_dirs" ] && export LD_LIBRARY_PATH=$driver_dirs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
  LS=("$B/linespace")
  if ! "${LS[@]}" --help >/dev/null 2>&1; then
    echo "run.sh: the system's loader cannot start linespace; the bundle's own instead"
    loader=bundle
  fi
fi
if [ "$loader" = bundle ]; then
  LS=("$B/lib/glibc/ld-linux-x86-64.so.2" --library-path "$B/lib/glibc:$B/lib${driver_dirs:+:$driver_dirs}" "$B/linespace")
fi
echo "loader: $loader"
linespace() {
  local left
  left=$(seconds_left)
  [ "$left" -ge 5 ] || { echo "run.sh: no time left for: linespace $*" >&2; return 124; }
  timeout -k 5 "$left" "${LS[@]}" "$@"
}
device_option=()
[ -n "$device" ] && device_option=(--device "$device")

machine_json="{\"glibc\": $(json_str "${machine_glibc:-unknown}"), \"ldd\": $(json_str "$glibc_line"), \
\"loader\": \"$loader\", \"nvidia_smi\": $(json_str "$smi_line"), \"nvidia_opencl_library\": $(json_str "$nvidia_lib"), \
\"icds\": $(json_str "$(cat "$vendors"/*.icd | tr '\n' ' ')"), \"device_option\": $(json_str "$device")}"
if ! linespace devices --json "$tmp/devices.json" || ! grep -q '"name"' "$tmp/devices.json"; then
  # Why the ICD loader found nothing: ocl-icd's own account of each ICD it tried.
  echo "-- OCL_ICD_DEBUG=7 linespace devices:"
  OCL_ICD_DEBUG=7 linespace devices 2>&1 | head -n 40
  evidence "an OpenCL driver but no platform or device"
fi
devices_json=$(cat "$tmp/devices.json")
write_summary

# ---------------------------------------------------------------------------
# Equivalence: a check of checks.txt on the device against the reference's SHA-256s.
source "$B/checks.sh"
equivalence() {  # equivalence quick|rest
  local name command scene options folder differing identical=0 total=0
  while read -r name command scene options; do
    if [ "$1" = rest ] && check_lines "$B/checks.txt" quick | grep -q "^$name "; then continue; fi
    total=$((total + 1))
    folder=$tmp/check/$name
    # shellcheck disable=SC2086
    if ! (cd "$B" && run_check opencl "$folder" "$command" "$scene" $options "${device_option[@]}"); then
      echo "FAILED    $name: $(tail -n 1 "$folder.log")"
      add_entry equivalence "{\"check\": $(json_str "$name"), \"identical\": null, \"error\": $(json_str "$(tail -n 1 "$folder.log")")}"
      status=1
    else
      hash_folder "$folder" > "$tmp/actual.sha256"
      differing=$(diff "$B/expected/$name.sha256" "$tmp/actual.sha256" | awk '/^[<>]/ {print $3}' | sort -u)
      if [ -z "$differing" ]; then
        echo "identical $name"
        identical=$((identical + 1))
        add_entry equivalence "{\"check\": $(json_str "$name"), \"identical\": true}"
      else
        echo "DIFFERS   $name:" $differing
        local files="" file
        for file in $differing; do files+="${files:+, }$(json_str "$file")"; done
        add_entry equivalence "{\"check\": $(json_str "$name"), \"identical\": false, \"differing_files\": [$files]}"
        status=1
      fi
      # Keep one image per scene to look at (at most 5 PNGs in OUT).
      local picture=$out/${name%%.*}.png
      if [ "$command" = render ] && [ ! -e "$picture" ]; then cp "$folder/image.png" "$picture"; fi
    fi
    rm -rf "$folder" "$folder.log"
    write_summary
  done < <(check_lines "$B/checks.txt" "$([ "$1" = quick ] && echo quick)")
  echo "-- $identical of $total identical"
  [ "$identical" = "$total" ]
}
equivalence_quick() { equivalence quick; }
equivalence_rest() { equivalence rest; }

# ---------------------------------------------------------------------------
# bench on the device: one entry of PART per run, its JSON as bench wrote it.
# Why a command failed: its last line, or that the budget cut it off.
failure() {  # failure STATUS LOG
  if [ "$1" = 124 ] || [ "$1" = 137 ]; then echo "cut off: the budget of $budget s was spent"; else tail -n 1 "$2"; fi
}
bench_entry() {  # bench_entry PART LABEL SCENE OPTIONS...
  local part=$1 label=$2 scene=$3 rc=0
  shift 3
  (cd "$B" && linespace bench "$scene" --backends opencl "${device_option[@]}" "$@" --json "$tmp/bench.json" \
     > /dev/null 2> "$tmp/bench.log") || rc=$?
  if [ "$rc" = 0 ]; then
    grep 'frame' "$tmp/bench.log" | sed 's/^/  /'
    add_entry "$part" "{\"label\": $(json_str "$label"), \"bench\": $(cat "$tmp/bench.json")}"
  else
    echo "  bench $label failed: $(failure "$rc" "$tmp/bench.log")"
    add_entry "$part" "{\"label\": $(json_str "$label"), \"error\": $(json_str "$(failure "$rc" "$tmp/bench.log")")}"
  fi
  write_summary
  return "$rc"
}
name_of() { basename "$1" .json; }
thesis=(--layout thesis --line-space all)
defaults=(--grid auto --patches auto)
table1() {
  local scene ok=0
  for scene in "${scenes[@]}"; do
    bench_entry table1 "$(name_of "$scene") thesis" "$scene" "${thesis[@]}" --frames 20 || ok=1
    bench_entry table1 "$(name_of "$scene") defaults" "$scene" "${defaults[@]}" --frames 20 || ok=1
  done
  return $ok
}
tables6_10() {
  local scene sort ok=0
  for scene in "${scenes[@]}"; do
    for sort in intersection projection mean-projection; do
      bench_entry tables6_10 "$(name_of "$scene") $sort" "$scene" "${thesis[@]}" --frames 20 --sort "$sort" \
        --traces first-candidate,first-candidate+plane,first-nk,first-nk+plane,first-hit || ok=1
    done
  done
  return $ok
}
play_orbits() {
  local scene passes ok=0
  for scene in "${scenes[@]}"; do
    for passes in wavefront fused; do
      local rc=0
      (cd "$B" && linespace play "$scene" --backend opencl "${device_option[@]}" "${thesis[@]}" --path orbit:36 \
         --opencl-passes "$passes" --json "$tmp/play.json" > /dev/null 2> "$tmp/play.log") || rc=$?
      if [ "$rc" = 0 ]; then
        echo "  $(name_of "$scene") $passes: $(tail -n 1 "$tmp/play.log")"
        add_entry play "{\"label\": $(json_str "$(name_of "$scene") $passes"), \"play\": $(cat "$tmp/play.json")}"
      else
        echo "  play $(name_of "$scene") $passes failed: $(failure "$rc" "$tmp/play.log")"
        add_entry play "{\"label\": $(json_str "$(name_of "$scene") $passes"), \"error\": $(json_str "$(failure "$rc" "$tmp/play.log")")}"
        ok=1
      fi
      write_summary
    done
  done
  return $ok
}
quick_bench() { bench_entry table1 "cornell quick" cornell --size 64x64 --frames 1; }

if [ "$quick" = 1 ]; then
  step "2. equivalence (quick checks)" equivalence_quick
  step "3. bench (quick)" quick_bench
else
  step "2. equivalence (quick checks)" equivalence_quick
  step "3. Table 1: build, memory, unsorted fps" table1
  step "4. equivalence (the other checks)" equivalence_rest
  step "5. Tables 6-10: fps of the approximate methods" tables6_10
  step "6. play orbit:36, both --opencl-passes" play_orbits
fi
echo "== done in $(($(date +%s) - start)) s, status $status; $out/summary.json"
exit $status
