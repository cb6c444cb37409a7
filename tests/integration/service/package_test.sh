#!/usr/bin/env bash
# cpack -G DEB into a temporary directory, then the package's contents and maintainer scripts
# as dpkg-deb shows them: the binaries, the unit, /etc/motiond/*.yaml, a postinst that creates
# the system user the unit names. Usage: package_test.sh <build dir> <source dir>.
set -euo pipefail
build=$1
src=$2
command -v dpkg-deb >/dev/null || { echo "dpkg-deb missing"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/*.deb)
echo "package: $(basename "$deb")"
contents=$(dpkg-deb -c "$deb" | awk '{print $NF}')
for f in ./usr/bin/motiond ./lib/systemd/system/motiond.service; do
  grep -qx "$f" <<<"$contents" || { echo "missing $f in:"; echo "$contents"; exit 1; }
done
grep -Eq '^\./etc/motiond/[^/]+\.yaml$' <<<"$contents" || { echo "no /etc/motiond/*.yaml"; exit 1; }
# The packaged files are the ones in the tree.
mkdir "$work/x"
dpkg-deb -x "$deb" "$work/x"
cmp "$work/x/lib/systemd/system/motiond.service" "$src/systemd/motiond.service"
cmp "$work/x/etc/motiond/motiond.yaml" "$src/config/motiond.yaml"
"$work/x/usr/bin/motiond" --check-config "$work/x/etc/motiond/motiond.yaml"
# Maintainer scripts: the user the unit runs as is created by postinst.
dpkg-deb -e "$deb" "$work/control"
user=$(sed -n 's/^User=//p' "$src/systemd/motiond.service")
grep -q "adduser --system.* $user\$" "$work/control/postinst" || { echo "postinst does not create $user"; exit 1; }
grep -qx /etc/motiond/motiond.yaml "$work/control/conffiles"
sh -n "$work/control/postinst"
echo ok
