# checks.sh: the checks of checks.txt, run and hashed the same way by make.sh
# (the expected answers, with the reference) and run.sh (the device's answers,
# with OpenCL). Sourced by both; the caller defines `linespace`, the command
# that runs the bundle's binary.

# The checks to run, one per line: name, command, scene, options (all of them,
# or with "quick" only those marked q).
check_lines() {
  local only_quick=${2:-}
  grep -v '^[[:space:]]*\(#\|$\)' "$1" | while read -r name quick command scene options; do
    if [ "$only_quick" = quick ] && [ "$quick" != q ]; then continue; fi
    echo "$name $command $scene $options"
  done
}

# run_check BACKEND FOLDER COMMAND SCENE OPTIONS...: one check into the empty FOLDER;
# its messages go to FOLDER.log.
run_check() {
  local backend=$1 folder=$2 command=$3 scene=$4
  shift 4
  mkdir -p "$folder"
  case "$command" in
    dump) linespace dump "$scene" "$@" --backend "$backend" -o "$folder" ;;
    render) linespace render "$scene" "$@" --backend "$backend" -o "$folder/image.png" --ids "$folder/ids.bin" \
              --lit "$folder/lit.bin" ;;
    *) echo "checks.sh: unknown command '$command'" >&2; return 2 ;;
  esac > "$folder.log" 2>&1
}

# The SHA-256 of every file in FOLDER, by name: "HASH  NAME" lines.
hash_folder() {
  (cd "$1" && find . -type f -printf '%P\n' | LC_ALL=C sort | xargs -r -d '\n' sha256sum)
}
