#!/usr/bin/env bash
# Runs a command on a brand-new Debian bookworm machine: a throw-away minimal system
# (debootstrap --variant=minbase, as a container image or a minimal install gives it) with a
# clone of this repository's HEAD in /root/project, entered as root in a clean environment.
# Nothing of this machine's installed packages or build is seen there, so a command that
# works there works on any new machine. The system is removed afterwards.
#
# Usage: scripts/fresh_machine.sh [--out DIR] CMD...
#   e.g. scripts/fresh_machine.sh bash scripts/run_tests.sh
#   --out DIR   copy the clone's output/ and build/test_results/ into DIR before removal
# Environment: FRESH_MACHINE_MIRROR (default http://deb.debian.org/debian),
#   FRESH_MACHINE_SECURITY (default http://deb.debian.org/debian-security),
#   FRESH_MACHINE_DIR (where the system is built; default a new folder in /var/tmp).
# Needs root (debootstrap, chroot, mount; it asks sudo otherwise); installs debootstrap here if
# it is missing.
# Exits with CMD's exit code.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out=""
if [ "${1:-}" = "--out" ]; then out="$(realpath -m "$2")"; shift 2; fi
if [ $# -eq 0 ]; then echo "usage: $0 [--out DIR] CMD..." >&2; exit 2; fi
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null && exec sudo "$0" ${out:+--out "$out"} "$@"
  echo "fresh_machine: must run as root (debootstrap, chroot, mount)" >&2; exit 2
fi
mirror="${FRESH_MACHINE_MIRROR:-http://deb.debian.org/debian}"
security="${FRESH_MACHINE_SECURITY:-http://deb.debian.org/debian-security}"

if ! command -v debootstrap >/dev/null; then
  echo "fresh_machine: installing debootstrap on this machine"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap >/dev/null
fi

base="$(mktemp -d "${FRESH_MACHINE_DIR:-/var/tmp}/fresh_machine.XXXXXX")"
sys="$base/root"
cleanup() {
  # Processes the command left behind (a roscore, a browser) hold the mounts: end them first.
  local pid
  for pid in $(ls /proc | grep -E '^[0-9]+$'); do
    [ "$(readlink "/proc/$pid/root" 2>/dev/null)" = "$sys" ] && kill -9 "$pid" 2>/dev/null || true
  done
  sleep 0.5
  for mount in $(findmnt -rn -o TARGET | grep -F "$sys/" | sort -r); do
    umount -l "$mount" 2>/dev/null || true
  done
  if findmnt -rn -o TARGET | grep -qF "$sys/"; then
    echo "fresh_machine: $sys still has mounts; left in place" >&2
  else
    rm -rf --one-file-system "$base"
  fi
}
trap cleanup EXIT

started=$SECONDS
echo "fresh_machine: debootstrap --variant=minbase bookworm into $sys ($mirror)"
debootstrap --variant=minbase bookworm "$sys" "$mirror" >"$base/debootstrap.log" 2>&1 ||
  { tail -20 "$base/debootstrap.log" >&2; echo "fresh_machine: debootstrap failed" >&2; exit 1; }
cat >"$sys/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb $security bookworm-security main
EOF
# minbase has no /etc/hosts; roslaunch resolves localhost and the machine's own name.
printf '127.0.0.1\tlocalhost\n127.0.1.1\t%s\n::1\tlocalhost ip6-localhost ip6-loopback\n' \
  "$(hostname)" >"$sys/etc/hosts"
cp -L /etc/resolv.conf "$sys/etc/resolv.conf"
echo "fresh_machine: new system in $((SECONDS - started)) s, $(du -sm "$sys" | cut -f1) MB"

# A clone of HEAD: what is committed, as CI sees it (minbase has no git, so clone from here).
git clone -q --no-hardlinks "$root" "$sys/root/project"

mount -t proc proc "$sys/proc"
mount -t sysfs sysfs "$sys/sys"
mount --rbind /dev "$sys/dev"
mount --make-rslave "$sys/dev"
mount -t tmpfs -o mode=1777 tmpfs "$sys/tmp"

echo "fresh_machine: running '$*' in /root/project"
set +e
chroot "$sys" /usr/bin/env -i HOME=/root USER=root LOGNAME=root LANG=C.UTF-8 TERM=dumb \
  PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  /bin/bash -c 'cd /root/project && exec "$@"' fresh_machine "$@"
status=$?
set -e
if [ -n "$out" ]; then
  mkdir -p "$out"
  for folder in output build/test_results; do
    [ -d "$sys/root/project/$folder" ] && cp -a "$sys/root/project/$folder" "$out/" || true
  done
  echo "fresh_machine: output/ and test_results/ copied to $out"
fi
echo "fresh_machine: '$*' exited $status after $((SECONDS - started)) s"
exit $status
