#!/usr/bin/env bash
# The installed impctl: `cmake --install` into a staging directory (DESTDIR), then, with nothing
# of the build tree on any path:
#  - the files a user gets are there (the command, headers, libraries, CMake package, .pc, share/);
#  - examples/ builds as a project of its own against the staged CMake package, and runs as in
#    the build tree (test_examples.sh);
#  - the staged command and Python package report the project's version, and the Python package
#    runs the 1-D analysis from its staged place;
#  - pkg-config finds the core in the staged prefix;
#  - the .deb that make package builds (CPack) holds exactly the staged files, is named
#    impctl_<version>_<arch>.deb, and its Depends names the libraries the command and the
#    Python module load and the packages the CMake package needs.
# Usage: test_install.sh SOURCE BUILD VERSION [PYTHON]
set -euo pipefail
src=$1 build=$2 version=$3 python=${4:-}
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
DESTDIR=$stage cmake --install "$build" --prefix /usr > "$stage/install.log"
prefix=$stage/usr
fail() { echo "FAIL: $*"; exit 1; }

config=$(find "$prefix" -name impctlConfig.cmake)
[[ -n $config ]] || fail "no impctlConfig.cmake under the staged prefix"
for f in bin/impctl include/impctl/version.hpp include/impctl/control/guarded_controller.hpp \
         include/impctl/yaml/scenario_sweep.hpp include/impctl/kdl/kdl_robot_model.hpp \
         share/impctl/configs/paper-2d-nominal.yaml share/impctl/models/panda.urdf \
         share/impctl/examples/CMakeLists.txt; do
  [[ -e $prefix/$f ]] || fail "the staged install has no $f"
done
for lib in core yaml json kdl mujoco robot_files; do
  [[ -n $(find "$prefix" -name "libimpctl_$lib.a") ]] || fail "no libimpctl_$lib.a"
done
grep -q "$version" "$(dirname "$config")/impctlConfigVersion.cmake" || fail "the CMake package is not version $version"
for f in share/man/man1/impctl.1 share/bash-completion/completions/impctl share/doc/impctl/CHANGELOG.md \
         share/doc/impctl/docs/install.md; do
  [[ -e $prefix/$f ]] || fail "the staged install has no $f"
done
# the man page: every subcommand's help, and the version
for sub in analyze simulate sweep tune paper robot parameters; do
  grep -q "^\.SS $sub\$" "$prefix/share/man/man1/impctl.1" || fail "the man page has no section for $sub"
done
grep -q "$version" "$prefix/share/man/man1/impctl.1" || fail "the man page does not name version $version"
# the bash completion: subcommands, a subcommand's options, file names after an option's value
completes() {  # the words typed (the last one being completed) -> what bash offers
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _impctl; echo "${COMPREPLY[*]}"' \
    _ "$prefix/share/bash-completion/completions/impctl" "$@"
}
[[ $(completes impctl sw) == sweep ]] || fail "completion of 'impctl sw': $(completes impctl sw)"
[[ $(completes impctl sweep --po) == --points ]] || fail "completion of 'impctl sweep --po'"
[[ -z $(completes impctl simulate --po) ]] || fail "completion of 'impctl simulate --po' offers sweep's option"
[[ $(cd "$prefix/share/impctl" && completes impctl sweep --points configs/paper-2d-nom) == configs/paper-2d-nominal.yaml ]] \
  || fail "completion of a file after --points"

# the command, from its staged place
out=$("$prefix/bin/impctl" --version)
[[ $out == "$version ("* ]] || fail "impctl --version printed '$out', not $version"
(cd "$prefix/share/impctl" && "$prefix/bin/impctl" simulate configs/paper-2d-nominal.yaml --controller db \
   --set simulation.duration=0.5 > "$stage/simulate.txt") || fail "the staged impctl cannot simulate"

# examples/ against the staged package only (no path of the source or build tree in its build)
cmake -S "$prefix/share/impctl/examples" -B "$stage/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" > "$stage/configure.log" || { cat "$stage/configure.log"; fail "examples/ does not configure"; }
if grep -q -e "$src/include" -e "$src/adapters" "$stage/examples/build.ninja"; then
  fail "the examples' build reads the source tree"
fi
cmake --build "$stage/examples" -j 2 > "$stage/build.log" || { cat "$stage/build.log"; fail "examples/ does not build"; }
bash "$src/tests/tools/test_examples.sh" "$src" "$stage/examples" > "$stage/examples.log" \
  || { cat "$stage/examples.log"; fail "the examples built against the staged package do not run as in the build tree"; }

# pkg-config: the core's flags point into the staged prefix
pc=$(find "$prefix" -name impctl.pc)
[[ -n $pc ]] || fail "no impctl.pc"
flags=$(PKG_CONFIG_PATH=$(dirname "$pc") PKG_CONFIG_LIBDIR=/usr/share/pkgconfig:/usr/lib/x86_64-linux-gnu/pkgconfig \
        pkg-config --cflags --libs impctl)
include_dir=$(grep -o -- '-I[^ ]*impctl[^ ]*\|-I[^ ]*pkgconfig[^ ]*' <<<"$flags" | head -1 | cut -c3-)
lib_dir=$(grep -o -- '-L[^ ]*' <<<"$flags" | head -1 | cut -c3-)
[[ -n $include_dir && $(realpath "$include_dir") == $(realpath "$prefix/include") ]] || fail "pkg-config --cflags: $flags"
[[ -n $lib_dir && -f $lib_dir/libimpctl_core.a ]] || fail "pkg-config --libs: $flags"
[[ $flags == *"-limpctl_core"* && $flags == *"-I/usr/include/eigen3"* ]] || fail "pkg-config: $flags"
[[ $(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --modversion impctl) == "$version" ]] || fail "pkg-config --modversion"

# the Python package, with only the staged dist-packages on its path
if [[ -n $python ]]; then
  site=$(dirname "$(find "$prefix" -path '*dist-packages/impctl/__init__.py')")
  [[ -n $site ]] || fail "no staged Python package"
  (cd "$stage" && env -u PYTHONPATH PYTHONDONTWRITEBYTECODE=1 PYTHONPATH="$(dirname "$site")" "$python" -c "
import impctl, sys
assert impctl.__file__.startswith('$prefix'), impctl.__file__
assert impctl.__version__ == '$version', impctl.__version__
r = impctl.analyze()
assert [m['method'] for m in r['methods']] == ['DB-IC', 'PB-IC', 'IM-IC'], r['methods']
# the building blocks, on the shipped configs and models
parts = impctl.load_scenario('$prefix/share/impctl/configs/paper-2d-nominal.yaml')
im = parts.controller('im')
im.reset(parts.q_start, [0, 0], [0, 0])
out = im.update(parts.q_start, [0, 0], [0, 0], 0.0)
assert out.has_reference and len(out.tau) == 2, out.tau
panda = impctl.RobotModel('$prefix/share/impctl/models/panda.urdf', tip='panda_link8')
assert panda.compute([0] * 7, [0] * 7)['H'].shape == (7, 7)
print('python', impctl.__version__, impctl.__file__)
") || fail "the staged Python package"
fi
# the .deb: the same files, its name, its Depends
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$stage/pkg" -D CPACK_OUTPUT_FILE_PREFIX="$stage/pkg" \
  > "$stage/cpack.log" 2>&1 || { cat "$stage/cpack.log"; fail "cpack"; }
arch=$(dpkg --print-architecture)
deb=$stage/pkg/impctl_${version}_${arch}.deb
[[ -f $deb ]] || { ls "$stage/pkg"; fail "no $(basename "$deb")"; }
(cd "$stage" && find usr -type f | sort) > "$stage/staged.txt"
dpkg-deb -c "$deb" | awk '$1 !~ /^d/ {print $6}' | sed 's|^\./||' | sort > "$stage/deb.txt"
diff "$stage/staged.txt" "$stage/deb.txt" > "$stage/diff.txt" || { cat "$stage/diff.txt"; fail "the .deb's files are not the staged install's"; }
depends=$(dpkg-deb -f "$deb" Depends)
for p in libyaml-cpp0.7 liborocos-kdl1.5 libkdl-parser1d liburdfdom-model3.0 libmujoco2.2.2 libtinyxml2-9 \
         'python3 (>= 3.11)' python3-numpy libeigen3-dev libyaml-cpp-dev liborocos-kdl-dev libmujoco-dev; do
  [[ $depends == *"$p"* ]] || fail "the .deb's Depends has no $p: $depends"
done
[[ $(dpkg-deb -f "$deb" Version) == "$version" ]] || fail "the .deb's version"
echo "ok: installed into $prefix and used from there; $(basename "$deb"): $(wc -l < "$stage/deb.txt") files, Depends: $depends"
