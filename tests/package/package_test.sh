#!/usr/bin/env bash
# Package test: `cpack` builds the .deb; it installs into a private dpkg root and is removed and
# purged cleanly (no file left behind); the systemd unit's exposure is checked.
# usage: package_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d /tmp/radreg-pkg.XXXXXX)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. the unit's exposure (systemd-analyze is there on Debian 12 even when PID 1 is not systemd)
if command -v systemd-analyze >/dev/null; then
  exposure=$(systemd-analyze security --offline=true "$src/systemd/radregd.service" 2>/dev/null |
             sed -n 's/.*Overall exposure level for radregd.service: \([0-9.]*\).*/\1/p')
  echo "systemd-analyze security --offline=true: exposure $exposure"
  [ -n "$exposure" ] || fail "no exposure figure from systemd-analyze"
  awk -v e="$exposure" 'BEGIN { exit !(e <= 2.0) }' || fail "exposure $exposure > 2.0"
  systemd-analyze verify "$src/systemd/radregd.service" 2>&1 | grep -v -e "radregd: command not found" \
    -e "is not executable" -e "Failed to prepare filename" || true
else
  echo "systemd-analyze not installed: exposure not checked"
fi

# 2. cmake --install into a staging tree: the FHS places
DESTDIR="$work/stage" cmake --install "$build" --prefix /usr >/dev/null
for f in usr/sbin/radregd usr/bin/radreg-sim usr/bin/radreg-eval usr/bin/radreg-mon usr/bin/radreg-record \
         etc/radreg/radregd.json etc/radreg/fastdds-production.xml lib/systemd/system/radregd.service \
         usr/share/doc/radreg/README.md; do
  [ -e "$work/stage/$f" ] || [ -e "$work/stage/usr/$f" ] || fail "cmake --install did not place $f"
done
# --check-config also checks what the config points at (profiles, state_dir): point those at the
# staged files, as they would be on the installed host
mkdir -p "$work/state"
sed -e "s|/etc/radreg/|$work/stage/etc/radreg/|g" -e "s|/var/lib/radreg|$work/state|g" \
  "$work/stage/etc/radreg/radregd.json" >"$work/stage/etc/radreg/radregd-check.json"
"$work/stage/usr/sbin/radregd" --config "$work/stage/etc/radreg/radregd-check.json" --check-config ||
  fail "the installed default config does not validate"

# 3. the .deb: build, install into a private dpkg root, remove, purge
(cd "$build" && cpack -G DEB -B "$work/cpack" >/dev/null)
deb=$(ls "$work"/cpack/radreg_*.deb)
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
root="$work/root"
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates" "$root/var/lib/dpkg/triggers"
touch "$root/var/lib/dpkg/status"
dpkg_r() { dpkg --root="$root" --force-not-root --force-depends --force-script-chrootless "$@" >/dev/null 2>&1; }
dpkg_r -i "$deb" || fail "dpkg -i failed"
[ -x "$root/usr/sbin/radregd" ] || fail "radregd not installed"
[ -f "$root/etc/radreg/radregd.json" ] || fail "config not installed"
grep -q "^/etc/radreg/radregd.json$" "$root/var/lib/dpkg/info/radreg.conffiles" || fail "config is not a conffile"
dpkg_r -r radreg || fail "dpkg -r failed"
[ ! -e "$root/usr/sbin/radregd" ] || fail "radregd left after removal"
[ -f "$root/etc/radreg/radregd.json" ] || fail "conffile removed by -r (it must stay until purge)"
dpkg_r -P radreg || fail "dpkg -P failed"
left=$(find "$root" -path "$root/var/lib/dpkg" -prune -o -type f -print | head -5)
[ -z "$left" ] || fail "files left after purge: $left"
echo "package installs, removes and purges cleanly"
