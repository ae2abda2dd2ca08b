#!/usr/bin/env bash
# bare-root-check.sh [BUNDLE]: run a bundle's `run.sh --quick` in a bare Debian
# 12 root that has nothing installed but pocl-opencl-icd, once with the
# machine's loader and once with the bundle's own, so that nothing is picked
# up from the machine that built it; before pocl-opencl-icd is installed, it
# must exit 3 (no driver) within a minute; at the end PoCL's library stands in
# for NVIDIA's where the container runtime mounts it, without an ICD file.
# Run as root from the project's root:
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
# The driver where NVIDIA's container runtime mounts it, with no ICD file: PoCL's
# library stands in for libnvidia-opencl.so.1 in /usr/local/nvidia/lib64, and
# pocl.icd is moved away, so only run.sh's own ICD file can find it. (PoCL
# finds its device drivers in pocl/ beside its library and its headers in
# ../../share/pocl from there: links to both.)
echo "== run.sh --quick with the driver in /usr/local/nvidia/lib64 and no ICD file"
chroot "$root" /bin/bash -c 'mkdir -p /usr/local/nvidia/lib64 && cp -L "$(ls /usr/lib/x86_64-linux-gnu/libpocl.so.2* | head -n 1)" \
  /usr/local/nvidia/lib64/libnvidia-opencl.so.1 && ln -s /usr/lib/x86_64-linux-gnu/pocl /usr/local/nvidia/lib64/pocl &&
  mkdir -p /usr/local/share && ln -s /usr/share/pocl /usr/local/share/pocl && mv /etc/OpenCL/vendors/pocl.icd /root/'
if chroot "$root" /usr/bin/env -i bash /bundle/run.sh --quick /out-mounted-driver > "$results/mounted-driver.log" 2>&1 &&
   grep -q "NVIDIA OpenCL library: /usr/local/nvidia/lib64/libnvidia-opencl.so.1" "$results/mounted-driver.log" &&
   grep -q "ICDs: nvidia.icd -> /usr/local/nvidia/lib64/libnvidia-opencl.so.1;" "$results/mounted-driver.log"; then
  echo "bare-root-check.sh: the mounted driver was found and used: passed"
else
  echo "bare-root-check.sh: the mounted driver: FAILED"; status=1
fi
grep -E "^(NVIDIA|ICDs|loader|-- )" "$results/mounted-driver.log"
cp -a "$root/out-mounted-driver" "$results/" 2>/dev/null || true
echo "bare-root-check.sh: $([ "$status" = 0 ] && echo PASSED || echo FAILED); outputs in $results"
exit $status
