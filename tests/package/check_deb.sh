#!/bin/sh
# Makes the two .deb packages with cpack from a build tree and checks what they declare and
# hold, that the binary runs (and is static when built so), and lintian's verdict when
# lintian is installed. With ORIENT_APT_TEST=1, as root (.ci/run sets it), both are
# installed with apt-get, a C++17-default project is built against the installed
# liborient-dev, and both are removed again.
#   check_deb.sh BUILD_DIR SOURCE_DIR
set -eu
build=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
for tool in cpack dpkg-deb dpkg-shlibdeps; do
  command -v "$tool" > /dev/null 2>&1 || { echo "skipped: $tool is not installed (dpkg-dev)"; exit 77; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" > cpack.log 2>&1) ||
  { cat "$tmp/cpack.log"; exit 1; }
bin=$(ls "$tmp"/orient_*.deb)
dev=$(ls "$tmp"/liborient-dev_*.deb)
fail() { echo "$*"; exit 1; }

# orient: the binary, its man page gzipped, completions, copyright; no -dev dependency.
info=$(dpkg-deb -I "$bin")
printf '%s\n' "$info" | grep -q "Package: orient" || fail "not the orient package: $info"
printf '%s\n' "$info" | grep -q "libglm-dev" && fail "the binary's package depends on libglm-dev: $info"
if ldd "$build/orient" > /dev/null 2>&1; then  # a dynamic binary declares what it loads
  for want in libc6 libstdc++6; do
    printf '%s\n' "$info" | grep -q "$want" || fail "the package does not declare $want: $info"
  done
else
  printf '%s\n' "$info" | grep -q "Depends:" && fail "the static binary's package declares dependencies: $info"
fi
contents=$(dpkg-deb -c "$bin")
for file in ./usr/bin/orient ./usr/share/man/man1/orient.1.gz ./usr/share/doc/orient/copyright \
            ./usr/share/bash-completion/completions/orient ./usr/share/zsh/vendor-completions/_orient; do
  printf '%s\n' "$contents" | grep -q " $file\$" || fail "orient does not hold $file"
done
printf '%s\n' "$contents" | grep -q "include/orient" && fail "orient holds headers"

# liborient-dev: headers, the static library, the CMake package; depends on libglm-dev.
dpkg-deb -I "$dev" | grep -q "Depends: libglm-dev" || fail "liborient-dev does not depend on libglm-dev"
contents=$(dpkg-deb -c "$dev")
for file in ./usr/include/orient/core/quaternion.hpp ./usr/lib/liborient_core.a ./usr/lib/cmake/orient/orientConfig.cmake \
            ./usr/lib/cmake/orient/orientTargets.cmake ./usr/share/doc/liborient-dev/copyright; do
  printf '%s\n' "$contents" | grep -q " $file\$" || fail "liborient-dev does not hold $file"
done
dpkg-deb -x "$dev" "$tmp/dev"
grep -q "warnings" "$tmp/dev/usr/lib/cmake/orient/orientTargets.cmake" && fail "the CMake package exports the warnings target"
grep -q "cxx_std_20" "$tmp/dev/usr/lib/cmake/orient/orientTargets.cmake" || fail "orient::core does not require C++20"

dpkg-deb -x "$bin" "$tmp/root"
"$tmp/root/usr/bin/orient" --version
[ "$("$tmp/root/usr/bin/orient" euler2quat 0 0 90)" = "0.7071067811865476 0 0 0.7071067811865476" ] ||
  fail "the packaged orient does not run"
if ! ldd "$build/orient" > /dev/null 2>&1; then
  file "$tmp/root/usr/bin/orient" | grep -q "statically linked" || fail "file does not call the binary static: $(file "$tmp/root/usr/bin/orient")"
fi
echo "$(basename "$bin"), $(basename "$dev"): declared, complete, runs"

if command -v lintian > /dev/null 2>&1; then
  # Errors fail the test; warnings are printed. Overridden, with the reason: a static
  # binary is the point of the package (it runs on older cluster images).
  lintian --tag-display-limit 0 --suppress-tags statically-linked-binary \
    "$bin" "$dev" > "$tmp/lintian.log" 2>&1 || true
  cat "$tmp/lintian.log"
  grep -q "^E: " "$tmp/lintian.log" && fail "lintian reports errors"
  echo "lintian: no errors"
else
  echo "lintian is not installed: not run"
fi

if [ "${ORIENT_APT_TEST:-}" = 1 ] && [ "$(id -u)" = 0 ] && command -v apt-get > /dev/null 2>&1; then
  if dpkg-query -W orient liborient-dev > /dev/null 2>&1; then
    fail "orient or liborient-dev is installed already: not replaced by a test"
  fi
  trap 'apt-get remove -y -qq orient liborient-dev > /dev/null 2>&1 || true; rm -rf "$tmp"' EXIT
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$bin" "$dev" > "$tmp/apt.log" 2>&1 ||
    { cat "$tmp/apt.log"; fail "apt-get install failed"; }
  [ "$(/usr/bin/orient euler2quat 0 0 90)" = "0.7071067811865476 0 0 0.7071067811865476" ] || fail "the installed orient does not run"
  man -w orient > /dev/null 2>&1 || [ -f /usr/share/man/man1/orient.1.gz ] || fail "the man page is not installed"
  cmake -S "$source_dir/tests/package/consumer" -B "$tmp/consumer" -G Ninja > "$tmp/configure.log" 2>&1 ||
    { cat "$tmp/configure.log"; fail "the consumer does not configure against the installed package"; }
  cmake --build "$tmp/consumer" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "the consumer does not build"; }
  [ "$("$tmp/consumer/consumer")" = "0.844623 0.191342 0.461940 0.191342" ] || fail "the consumer prints the wrong rotation"
  echo "apt-get installed both; a project with the default C++ standard builds against /usr's orient::core"
else
  echo "not installed with apt-get (set ORIENT_APT_TEST=1, as root, to)"
fi
