#!/bin/sh
# Makes the .deb with cpack from a build tree, then checks what it declares and holds, and
# that the binary it installs runs.
#   check_deb.sh BUILD_DIR
set -eu
build=$1
for tool in cpack dpkg-deb dpkg-shlibdeps; do
  command -v "$tool" > /dev/null 2>&1 || { echo "skipped: $tool is not installed (dpkg-dev)"; exit 77; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && cpack -G DEB --config "$(cd "$build" && pwd)/CPackConfig.cmake" -B "$tmp" > cpack.log 2>&1) ||
  { cat "$tmp/cpack.log"; exit 1; }
deb=$(ls "$tmp"/orient_*.deb)
info=$(dpkg-deb -I "$deb")
# A dynamic binary declares the libraries it loads; a static one (ORIENT_STATIC) none.
libraries="libc6 libstdc++6"
ldd "$build/orient" > /dev/null 2>&1 || libraries=
for want in "Package: orient" "libglm-dev" $libraries; do
  printf '%s\n' "$info" | grep -q "$want" || { echo "the package does not declare $want:"; echo "$info"; exit 1; }
done
if [ -z "$libraries" ] && printf '%s\n' "$info" | grep -q "libc6"; then
  echo "the static binary's package declares libc6:"; echo "$info"; exit 1
fi
contents=$(dpkg-deb -c "$deb")
for file in ./usr/bin/orient ./usr/share/man/man1/orient.1 ./usr/lib/cmake/orient/orientConfig.cmake \
            ./usr/include/orient/core/quaternion.hpp ./usr/share/bash-completion/completions/orient; do
  printf '%s\n' "$contents" | grep -q " $file" || { echo "the package does not hold $file"; exit 1; }
done
dpkg-deb -x "$deb" "$tmp/root"
"$tmp/root/usr/bin/orient" --version
[ "$("$tmp/root/usr/bin/orient" euler2quat 0 0 90)" = "0.7071067811865476 0 0 0.7071067811865476" ] ||
  { echo "the packaged orient does not run"; exit 1; }
echo "$(basename "$deb"): declared, complete, runs"
