#!/usr/bin/env bash
# The installed rfptbench on its own: `cmake --install BUILD --prefix P` into a temporary
# folder, the prefix moved elsewhere (the binary finds P/share/rfptbench from its own path),
# then list, a short sweep of a shipped sweep file by name and its report, run with the
# source tree hidden behind an empty mount (unshare; as root) so nothing can come from it.
# Then `cpack` makes the .deb, whose contents are checked (the plug-in SDK's too; the SDK in
# use is tests/install/test_sdk_install.py's).
#   tests/install/test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
work=$(mktemp -d /tmp/rfptbench-install.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "test_install: FAIL: $*" >&2; exit 1; }

# The Python module is in builds with RFPT_WITH_PYTHON (not the sanitizer and fuzz builds).
with_python=no
if grep -q "^RFPT_WITH_PYTHON:BOOL=ON" "$build/CMakeCache.txt" &&
   ! grep -Eq "^RFPT_(SANITIZE|FUZZ):BOOL=ON" "$build/CMakeCache.txt"; then
  with_python=yes
fi

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
mv "$work/prefix" "$work/moved"
bin="$work/moved/bin/rfptbench"
share="$work/moved/share/rfptbench"
for f in models/coupled_vdp.xml scenarios/noise.toml sweeps/noise-qd-quick.toml \
         tools/sweep_figures.py tools/leaderboard_figures.py tools/pareto_figure.py \
         tools/tune_figures.py tools/figures.py tools/figure_style.py; do
  [ -f "$share/$f" ] || fail "$share/$f was not installed"
done
# The installed figure scripts find what they import beside them.
for t in sweep_figures leaderboard_figures pareto_figure tune_figures figures; do
  /usr/bin/python3 "$share/tools/$t.py" --help > /dev/null ||
    fail "the installed tools/$t.py does not start"
done
mkdir -p "$work/empty" "$work/run"

# What runs with the source tree out of reach.
cat > "$work/steps.sh" <<STEPS
set -euo pipefail
cd "$work/run"
unset RFPTBENCH_DATA_DIR
"$bin" list > list.txt
"$bin" sweep noise-qd-quick --shard 0/21 --jobs 2 --db s.sqlite > sweep.txt
"$bin" sweep-report s.sqlite --metrics rms_e > /dev/null
if [ "$with_python" = yes ]; then
  PYTHONPATH="$work/moved/lib/python3/dist-packages" /usr/bin/python3 -c \
    'import rfptbench; r = rfptbench.run("nominal", "pd", duration=0.01); print(rfptbench._rfptbench.data_dir(), r.summary["cycles"])' > python.txt
fi
STEPS
hidden=no
if [ "$(id -u)" -eq 0 ] && unshare --mount true 2> /dev/null; then
  unshare --mount bash -c "mount --bind '$work/empty' '$source' && bash '$work/steps.sh'"
  hidden=yes
else
  echo "test_install: cannot hide the source tree (needs root and unshare); running anyway"
  bash "$work/steps.sh"
fi
grep -q "scenarios ($share/scenarios)" "$work/run/list.txt" ||
  fail "the installed binary does not use $share: $(grep scenarios "$work/run/list.txt")"
grep -q "shard 0/21: 3 runs" "$work/run/sweep.txt" || fail "sweep: $(cat "$work/run/sweep.txt")"
[ -f "$work/run/s/report.md" ] || fail "no report written"
# The Python module from the prefix, on the prefix's data (python/rfptbench/__init__.py).
if [ "$with_python" = yes ]; then
  [ "$(cat "$work/run/python.txt")" = "$share 100" ] ||
    fail "the installed Python module: $(cat "$work/run/python.txt")"
fi

# The Debian package.
if command -v dpkg-shlibdeps > /dev/null; then
  (cd "$build" && cpack -G DEB -B "$work/deb" > "$work/cpack.log") ||
    fail "cpack: $(tail -3 "$work/cpack.log")"
  deb=$(ls "$work"/deb/*.deb)
  dpkg-deb -c "$deb" > "$work/contents.txt"
  grep -q "usr/bin/rfptbench" "$work/contents.txt" || fail "$deb has no usr/bin/rfptbench"
  grep -q "usr/share/rfptbench/sweeps/noise.toml" "$work/contents.txt" ||
    fail "$deb has no sweeps"
  if [ "$with_python" = yes ]; then
    grep -q "usr/lib/python3/dist-packages/rfptbench/__init__.py" "$work/contents.txt" ||
      fail "$deb has no Python module"
    grep -q "usr/lib/python3/dist-packages/rfptbench/_rfptbench.*\.so" "$work/contents.txt" ||
      fail "$deb has no compiled Python module"
  fi
  for f in usr/include/rfptbench/plugin.h usr/include/rfptbench/plugin.hpp \
           usr/share/cmake/rfptbench/rfptbenchConfig.cmake \
           usr/share/cmake/rfptbench/rfptbenchTargets.cmake; do
    grep -q "$f" "$work/contents.txt" || fail "$deb has no $f (the plug-in SDK)"
  done
  depends=$(dpkg-deb -f "$deb" Depends)
  case "$depends" in *libmujoco*) ;; *) fail "$deb Depends lacks MuJoCo: $depends" ;; esac
  case "$depends" in *python3-matplotlib*) ;; *)
    fail "$deb Depends lacks the tools' python3-matplotlib: $depends" ;; esac
  if [ "$with_python" = yes ]; then
    case "$depends" in *python3-numpy*python3-pandas*) ;; *)
      fail "$deb Depends lacks the Python module's python3-numpy, python3-pandas: $depends" ;; esac
  fi
  echo "test_install: $(basename "$deb"), Depends: $depends"
fi
echo "test_install: PASS (source tree hidden: $hidden, Python module: $with_python)"
