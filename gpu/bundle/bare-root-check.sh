#!/usr/bin/env bash
# bare-root-check.sh [BUNDLE]: run a bundle's `run.sh --quick` in a bare Debian
# 12 root that has nothing installed but pocl-opencl-icd, once with the
# machine's loader and once with the bundle's own, so that nothing is picked
# up from the machine that built it; before pocl-opencl-icd is installed, it
# must exit 3 (no driver) within a minute. Run as root from the project's root:
#
#   bash gpu/bundle/bare-root-check.sh build/bundle-quick     (default: build/bundle)
#
# The bare root is the one ../shared/tools/fresh-machine-check keeps in
# /var/tmp/fresh-root.base (made with mmdebstrap the same way here if it is
# missing); each run works on a copy, removed afterwards. The run's output
# folders are copied to BUNDLE-bare-root/. Takes 2-3 minutes (apt-get).
set -euo pipefail
bundle=$(cd "${1:-build/bundle}" && pwd)
[ "$(id -u)" -eq 0 ] || { echo "bare-root-check.sh: run as root (it makes a chroot)" >&2; exit 2; }
[ -x "$bundle/run.sh" ] || { echo "bare-root-check.sh: $bundle is not a bundle (bash build.sh bundle)" >&2; exit 2; }
base=/var/tmp/fresh-root.base
if [ ! -f "$base/.ok" ]; then
  command -v mmdebstrap >/dev/null || { apt-get update -q >/dev/null; DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends mmdebstrap >/dev/null; }
  rm -rf "$base"
  src=/etc/apt/sources.list.d/debian.sources; [ -f "$src" ] || src=/etc/apt/sources.list
  mmdebstrap --quiet --variant=apt --include=ca-certificates bookworm "$base" "$src"
  touch "$base/.ok"
fi
root=$(mktemp -d /var/tmp/bundle-root.XXXXXX)
cleanup() { for m in proc sys dev; do umount -l "$root/$m" 2>/dev/null || true; done; rm -rf "$root"; }
trap cleanup EXIT
cp -a "$base/." "$root/"
for m in proc sys dev; do mount --bind "/$m" "$root/$m"; done
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
cp -a "$bundle" "$root/bundle"
results=$bundle-bare-root
rm -rf "$results"
mkdir -p "$results"
status=0
# Without any OpenCL driver: exit 3 with the evidence, within a minute.
echo "== run.sh --quick without an OpenCL driver"
t0=$(date +%s) rc=0
chroot "$root" /usr/bin/env -i bash /bundle/run.sh --quick /out-no-driver > "$results/no-driver.log" 2>&1 || rc=$?
tail -n 4 "$results/no-driver.log"
if [ "$rc" = 3 ] && [ $(($(date +%s) - t0)) -le 60 ]; then echo "bare-root-check.sh: no driver: exit 3 in $(($(date +%s) - t0)) s"
else echo "bare-root-check.sh: no driver: exit $rc after $(($(date +%s) - t0)) s, not 3 within a minute: FAILED"; status=1; fi
chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin bash -c \
  'apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends pocl-opencl-icd >/dev/null'
echo "bare-root-check.sh: bookworm root with $(chroot "$root" dpkg -l | grep -c '^ii') packages, pocl-opencl-icd among them"
for loader in system bundle; do
  echo "== run.sh --quick --loader $loader in the bare root"
  if chroot "$root" /usr/bin/env -i bash /bundle/run.sh --quick --loader "$loader" "/out-$loader"; then
    echo "bare-root-check.sh: --loader $loader passed"
  else
    echo "bare-root-check.sh: --loader $loader FAILED"; status=1
  fi
  cp -a "$root/out-$loader" "$results/"
done
echo "bare-root-check.sh: $([ "$status" = 0 ] && echo PASSED || echo FAILED); outputs in $results"
exit $status
