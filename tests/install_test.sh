#!/usr/bin/env bash
# tests/install_test.sh BUILD SOURCE [sanitized|plain]: `cmake --install` into a temporary DESTDIR, the
# installed tree then moved to a second folder (so nothing can be found where it was
# built or installed), and the installed programs run from / there: --version, a render
# of an installed scene, the lesson list and a lesson, and the app headless under Xvfb on
# a lesson, each writing what it should. No installed binary may name the source tree.
set -euo pipefail
build=$1 source=$2 kind=${3:-plain}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

DESTDIR="$work/dest" cmake --install "$build" --prefix /opt/rasterstep-test >/dev/null
mv "$work/dest/opt/rasterstep-test" "$work/moved"
prefix="$work/moved"
for f in bin/rasterstep bin/rasterstep-cli share/rasterstep/scenes/teapot.json share/rasterstep/mandrill.bmp \
         share/rasterstep/lessons/02-tiler.json share/man/man1/rasterstep.1.gz share/man/man1/rasterstep-cli.1.gz \
         share/applications/rasterstep.desktop share/icons/hicolor/256x256/apps/rasterstep.png \
         share/doc/rasterstep/README.md share/doc/rasterstep/docs/scene-format.md share/doc/rasterstep/copyright; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
# Data are files, not links into the source tree.
[ -z "$(find "$prefix" -type l)" ] || fail "links installed: $(find "$prefix" -type l | head -3)"
cd /
unset RASTERSTEP_ASSETS RASTERSTEP_LESSONS
"$prefix/bin/rasterstep-cli" --version | grep -Eq '^rasterstep-cli [0-9]+\.[0-9]+ \(commit [^)]+\)$' || fail "rasterstep-cli --version"
"$prefix/bin/rasterstep" --version | grep -Eq '^rasterstep [0-9]+\.[0-9]+ \(commit [^)]+\)$' || fail "rasterstep --version"
"$prefix/bin/rasterstep-cli" render "$prefix/share/rasterstep/scenes/teapot.json" -o "$work/teapot.png" >/dev/null
[ "$(head -c 8 "$work/teapot.png" | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] || fail "render wrote no PNG"
# A scene's relative paths stay relative to the scene file: the textured cube's mandrill.bmp.
"$prefix/bin/rasterstep-cli" render "$prefix/share/rasterstep/scenes/textured-cube.json" -o "$work/cube.png" >/dev/null
"$prefix/bin/rasterstep-cli" lesson > "$work/list.txt"
grep -q "tiler" "$work/list.txt" || fail "the lesson list has no tiler: $(head -3 "$work/list.txt")"
"$prefix/bin/rasterstep-cli" lesson tiler > "$work/tiler.txt"
grep -q "ybott" "$work/tiler.txt" || fail "rasterstep-cli lesson tiler printed no step about ybott"
app() {
  RASTERSTEP_NO_PROGRESS=1 xvfb-run -a -s "-screen 0 1280x800x24" "$prefix/bin/rasterstep" --lesson tiler --step 3 \
    --screenshot "$work/app.png" --layout-report "$work/app.json" >/dev/null 2>"$work/app.err"
}
# (Under the sanitizers, LeakSanitizer's own tracer now and then crashes at exit, a report
# of no leak: that run is made once more, as tests/app_test.py does.)
if ! app; then
  grep -q "Tracer caught signal" "$work/app.err" && app || fail "the installed app: $(tail -3 "$work/app.err")"
fi
python3 -c "import json,sys; r=json.load(open(sys.argv[1])); sys.exit(0 if r['lesson']=='tiler' and r['step']==3 and r['lessonError']=='' else 1)" \
  "$work/app.json" || fail "the installed app did not open the tiler at step 3: $(head -c 300 "$work/app.json")"
# Nothing in an installed binary names the source tree (stripped, as the .deb is). (Under
# the sanitizers every check carries its source file's path: that build is not installed.)
[ "$kind" = sanitized ] || for b in rasterstep rasterstep-cli; do
  strip -o "$work/$b.stripped" "$prefix/bin/$b"
  ! grep -qaF "$source" "$work/$b.stripped" || fail "$b names the source tree $source"
done
echo "installed into a DESTDIR, moved, and run from /: --version, render, lesson, the app: ok"
