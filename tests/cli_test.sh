#!/usr/bin/env bash
# rasterstep-cli as a user runs it: help, outputs, exit codes 0/1/2, one-line errors,
# and nothing written when the input is bad. Usage: cli_test.sh CLI SOURCE_DIR
set -u
cli=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
checks=0

check() {  # check NAME EXPECTED_EXIT COMMAND...: runs it, keeps stdout/stderr
    local name=$1 expected=$2
    shift 2
    checks=$((checks + 1))
    "$@" >"$work/out" 2>"$work/err"
    local got=$?
    if [ "$got" != "$expected" ]; then
        echo "FAIL $name: exit $got, expected $expected; stderr: $(cat "$work/err")"
        failures=$((failures + 1))
        return 1
    fi
}

expect() {  # expect NAME CONDITION...: a shell test that must hold
    local name=$1
    shift
    checks=$((checks + 1))
    if ! "$@"; then
        echo "FAIL $name"
        failures=$((failures + 1))
    fi
}

one_line_error() {  # stderr is exactly one line and mentions $1
    [ "$(wc -l <"$work/err")" = 1 ] && grep -qF -- "$1" "$work/err"
}

# Help on every verb.
check help-top 0 "$cli" --help && expect help-lists-verbs grep -q glref "$work/out"
check help-glref 0 "$cli" glref --help && expect help-glref-size grep -q -- --size "$work/out"
check help-compare 0 "$cli" compare --help && expect help-compare-tolerance grep -q -- --tolerance "$work/out"

# glref writes a PNG of the scene's size, or of --size, and says where.
scene=$src/assets/scenes/topic6-triangle.json
check glref-renders 0 "$cli" glref "$scene" -o "$work/a/topic6.png"
expect glref-says-where grep -qF "wrote $work/a/topic6.png" "$work/out"
expect glref-file-exists test -s "$work/a/topic6.png"
check glref-again 0 "$cli" glref "$scene" -o "$work/b.png"
check compare-same 0 "$cli" compare "$work/a/topic6.png" "$work/b.png" --tolerance 0
expect compare-json grep -qxF '{"pixels":307200,"differing":0,"max":0,"mean":0.0}' "$work/out"
check glref-size 0 "$cli" glref "$scene" -o "$work/small.png" --size 320x240
check compare-size-mismatch 2 "$cli" compare "$work/small.png" "$work/b.png"
expect mismatch-one-line one_line_error "is 320x240 but"

# compare: the heat map, and --tolerance decides the exit code.
cat >"$work/flat.json" <<'JSON'
{ "width": 64, "height": 48, "shading": "flat",
  "objects": [{ "shape": "screen", "vertices": [[4, 4], [60, 4], [32, 44]],
                "colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }] }
JSON
sed 's/"flat"/"gouraud"/' "$work/flat.json" >"$work/smooth.json"
check glref-flat 0 "$cli" glref "$work/flat.json" -o "$work/flat.png"
check glref-smooth 0 "$cli" glref "$work/smooth.json" -o "$work/smooth.png"
check compare-differs-within 0 "$cli" compare "$work/flat.png" "$work/smooth.png" -o "$work/heat.png" --tolerance 255
expect heat-map-written test -s "$work/heat.png"
check compare-differs-beyond 1 "$cli" compare "$work/flat.png" "$work/smooth.png" --tolerance 3
check compare-no-tolerance 0 "$cli" compare "$work/flat.png" "$work/smooth.png"

# Bad input: exit 2, one line naming the file and field, nothing written.
echo '{"width": 64, "objects": [{"shape": "cube", "material": {"shininess": 0}}]}' >"$work/bad.json"
check bad-shininess 2 "$cli" glref "$work/bad.json" -o "$work/bad.png"
expect bad-shininess-line one_line_error "bad.json: objects[0].material.shininess: expected a specular exponent f with 0 < f <= 128"
expect bad-writes-nothing test ! -e "$work/bad.png"
echo '{"width": 64,' >"$work/broken.json"
check malformed 2 "$cli" glref "$work/broken.json" -o "$work/broken.png"
expect malformed-line one_line_error "broken.json: malformed JSON"
expect malformed-writes-nothing test ! -e "$work/broken.png"
check missing-scene 2 "$cli" glref "$work/none.json" -o "$work/none.png"
expect missing-line one_line_error "none.json: cannot open the scene file"
check bad-size 2 "$cli" glref "$scene" -o "$work/x.png" --size 10by10
expect bad-size-line one_line_error "--size: expected WxH"
expect bad-size-writes-nothing test ! -e "$work/x.png"
check missing-output 2 "$cli" glref "$scene"
expect missing-output-line one_line_error "--output"
check unknown-verb 2 "$cli" paint "$scene"
check missing-image 2 "$cli" compare "$work/none.png" "$work/b.png"
expect missing-image-line one_line_error "none.png: cannot open the image file"

# Images that once crashed compare: a PNG with damaged compressed data (stb gave a null
# reason), and a BMP 0 pixels wide (the PNG writer crashed, leaving the -o folder behind).
python3 - "$src/assets" "$work" <<'PY'
import sys
assets, work = sys.argv[1], sys.argv[2]
png = bytearray(open(assets + "/mandrill.png", "rb").read())
i = png.find(b"IDAT")
for k in range(i + 8, i + 200): png[k] ^= 0x5A
open(work + "/damaged.png", "wb").write(png)
bmp = bytearray(open(assets + "/mandrill.bmp", "rb").read())
bmp[18:22] = (0).to_bytes(4, "little")
open(work + "/zero.bmp", "wb").write(bmp)
PY
check damaged-png 2 "$cli" compare "$work/damaged.png" "$src/assets/mandrill.png" -o "$work/heat-dir/h.png"
expect damaged-png-line one_line_error "damaged.png: cannot read the PNG image: "
check zero-bmp 2 "$cli" compare "$work/zero.bmp" "$src/assets/mandrill.png" -o "$work/heat-dir/h.png"
expect zero-bmp-line one_line_error "zero.bmp: cannot read the BMP image: it declares 0 x 128 pixels"
expect zero-bmp-no-folder [ ! -e "$work/heat-dir" ]
expect no-temporaries bash -c "! ls '$work' | grep -q tmp-"

# An output that cannot be written is a failure (exit 1), with one line.
check output-under-a-file 1 "$cli" glref "$scene" -o "$work/b.png/out.png"
expect output-under-a-file-line one_line_error "b.png"
mkdir "$work/ro" && chmod 500 "$work/ro"
if [ "$(id -u)" != 0 ]; then
    check unwritable 1 "$cli" glref "$scene" -o "$work/ro/out.png"
    expect unwritable-empty test -z "$(ls "$work/ro")"
fi

# render: core's own pipeline; --shading all writes one image per mode, and the opengl
# convention's Gouraud image is the one OpenGL draws.
sphere=$src/assets/scenes/lit-sphere.json
check help-render 0 "$cli" render --help && expect help-render-shading grep -q -- --shading "$work/out"
check render-all 0 "$cli" render "$sphere" --shading all -o "$work/r/sphere.png"
for mode in flat gouraud phong; do
    expect "render-$mode-written" test -s "$work/r/sphere-$mode.png"
    expect "render-$mode-says" grep -qF "wrote $work/r/sphere-$mode.png" "$work/out"
done
check render-modes-differ 0 "$cli" compare "$work/r/sphere-flat.png" "$work/r/sphere-phong.png"
expect render-modes-differ-json bash -c "! grep -q '\"differing\":0,' '$work/out'"
check glref-sphere 0 "$cli" glref "$sphere" -o "$work/r/gl.png"
check render-matches-opengl 0 "$cli" compare "$work/r/sphere-gouraud.png" "$work/r/gl.png" --tolerance 1
check render-textbook 0 "$cli" render "$sphere" --convention textbook --size 160x120 -o "$work/r/tb.png"
expect render-textbook-size grep -qF "160 x 120" "$work/out"
check render-bad-shading 2 "$cli" render "$sphere" --shading toon -o "$work/r/x.png"
expect render-bad-shading-line one_line_error "--shading"
check render-bad-scene 2 "$cli" render "$work/bad.json" -o "$work/r/bad.png"
expect render-bad-scene-nothing test ! -e "$work/r/bad.png"

# trace: JSON lines, one record a line, with the notes' field names; --stage, --from, --count.
quad=$src/assets/scenes/tiler-quad.json
check trace-raster 0 "$cli" trace "$quad" --stage raster --count 40
expect trace-40-lines test "$(wc -l <"$work/out")" = 40
expect trace-is-json python3 -c "import json,sys; [json.loads(l) for l in open(sys.argv[1])]" "$work/out"
expect trace-has-polygon grep -q '"kind":"polygon".*"ybott"' "$work/out"
expect trace-has-scanline grep -q '"kind":"scanline".*"xleft".*"colorinc"' "$work/out"
expect trace-has-pixel grep -q '"kind":"pixel".*"newColor"' "$work/out"
check trace-from 0 "$cli" trace "$quad" --stage raster --from 5 --count 1
expect trace-from-step python3 -c "import json,sys; r=json.loads(open(sys.argv[1]).read()); assert r['stage']=='raster'" "$work/out"
check trace-vertex 0 "$cli" trace "$src/assets/scenes/topic6-triangle.json" --stage vertex
expect trace-vertex-three python3 -c "
import json,sys
rows=[json.loads(l) for l in open(sys.argv[1])]
v=[r for r in rows if r['kind']=='vertex']
assert len(v)==3, len(v)
assert v[0]['model']==[-1.0,0.0,0.0] and len(v[0]['clip'])==4" "$work/out"
check trace-bad-stage 2 "$cli" trace "$quad" --stage paint
# The shared diagonal: the notes' <= loops fill its 24 centers twice, OpenGL's rule once.
check trace-summary-opengl 0 "$cli" trace "$src/assets/scenes/shared-edge.json" --summary
expect trace-summary-once grep -q '"pixelsWritten":576,"pixelsWrittenTwiceOrMore":0,' "$work/out"
check trace-summary-textbook 0 "$cli" trace "$src/assets/scenes/shared-edge.json" --summary --convention textbook
expect trace-summary-twice grep -q '"pixelsWritten":576,"pixelsWrittenTwiceOrMore":24,' "$work/out"

# trace costs what it prints: 1,000 full-screen quads at 512 x 512 would record about a
# billion pixel steps (some 20 GB), but --count 5 streams five lines and stops, --from
# skips without keeping, and --summary only counts (the image's bytes and one byte a pixel).
python3 - "$work/quads.json" <<'PY'
import json, sys
quads = [{"shape": "screen", "vertices": [[-1, -1], [513, -1], [513, 513], [-1, 513]],
          "colors": [[i / 1000, 0, 0]] * 4} for i in range(1000)]
json.dump({"width": 512, "height": 512, "objects": quads}, open(sys.argv[1], "w"))
PY
peak_rss() {  # peak_rss COMMAND...: runs it (output to $work/out), prints its peak RSS in MB
    python3 -c "
import resource, subprocess, sys
with open(sys.argv[1], 'w') as out:
    code = subprocess.run(sys.argv[2:], stdout=out, stderr=subprocess.DEVNULL).returncode
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss // 1024 if code == 0 else -1)" "$work/out" "$@"
}
rss=$(peak_rss "$cli" trace "$work/quads.json" --count 5)
expect trace-count-streams [ "$(wc -l <"$work/out")" = 5 -a "$rss" -ge 0 -a "$rss" -lt 400 ]
rss=$(peak_rss "$cli" trace "$work/quads.json" --stage raster --from 300000 --count 2)
expect trace-from-skips-without-keeping [ "$(wc -l <"$work/out")" = 2 -a "$rss" -ge 0 -a "$rss" -lt 400 ]
expect trace-from-counts-from-the-stage python3 -c "
import json,sys
lines=[json.loads(l) for l in open(sys.argv[1])]
assert lines[0]['stage']=='raster' and lines[0]['step']==300001, lines[0]" "$work/out"

# explain: one JSON object for a pixel, (0,0) the top-left.
check explain-inside 0 "$cli" explain "$quad" --pixel 30,27
expect explain-inside-json python3 -c "
import json,sys
e=json.load(open(sys.argv[1]))
assert e['covered'] and e['pixel']==[30,27] and e['window']==[30,20]
f=e['fragments'][e['winner']]
assert f['scanline']['ys']==20 and f['scanline']['xleft']<=30<=f['scanline']['xright']
assert 0<=f['g']<=1" "$work/out"
check explain-lit 0 "$cli" explain "$sphere" --pixel 160,120
expect explain-lit-terms python3 -c "
import json,sys
e=json.load(open(sys.argv[1]))
c=e['cornerShading'][0]['shading']['lights'][0]
assert {'lambert','phong','phongf','s','m','v','r'} <= set(c)" "$work/out"
check explain-phong 0 "$cli" explain "$sphere" --shading phong --pixel 160,120
expect explain-phong-terms python3 -c "
import json,sys
e=json.load(open(sys.argv[1]))
assert e['pixelShading']['lights'][0]['lambert'] > 0" "$work/out"
expect explain-one-line [ "$(wc -l <"$work/out")" = 1 ]
check explain-pretty 0 "$cli" explain "$sphere" --shading phong --pixel 160,120 --pretty
expect explain-pretty-indented [ "$(wc -l <"$work/out")" -gt 50 ]
# A textured pixel: (s, t) by the stepping used and by both methods, and the texel read;
# the recorded texel is the one whose color the pixel shows (the cube's faces are decal).
cube="$src/assets/scenes/textured-cube.json"
check explain-textured 0 "$cli" explain "$cube" --pixel 320,200
expect explain-textured-st python3 -c "
import json,sys
e=json.load(open(sys.argv[1]))
t=e['fragments'][-1]['texture']
assert set(t) >= {'used', 'affine', 'hyperbolic', 'texture'}, t
assert t['used'] == t['hyperbolic'], t
assert all(0 <= v < 64 for v in t['used']['texel']), t" "$work/out"
check render-textured-affine 0 "$cli" render "$cube" --stepping affine -o "$work/cube-affine.png"
check render-textured 0 "$cli" render "$cube" -o "$work/cube.png"
check compare-steppings 0 "$cli" compare "$work/cube.png" "$work/cube-affine.png"
expect steppings-differ python3 -c "
import json,sys
assert json.load(open(sys.argv[1]))['differing'] > 100" "$work/out"
check render-bad-stepping 2 "$cli" render "$cube" --stepping diagonal -o "$work/x.png"
# Shadows (Topic 4): explain gives the shadow buffer's test at a pixel, and trace the
# projection stage's V -> V' records before any vertex of the eye pass.
buffered="$src/assets/scenes/shadow-buffer.json"
check explain-shadowed 0 "$cli" explain "$buffered" --pixel 230,250 --size 640x480
expect explain-shadowed-test python3 -c "
import json,sys
f=json.load(open(sys.argv[1]))
s=f['fragments'][f['winner']]['shadow']
assert s['inside'] and s['shadowed'] and s['d'] < s['D'] - s['bias'], s
assert abs(s['P'][1]) < 1e-3, ('P lies on the floor, the plane y = 0', s)" "$work/out"
check explain-lit-by-the-light 0 "$cli" explain "$buffered" --pixel 200,280
expect explain-lit-test python3 -c "
import json,sys
f=json.load(open(sys.argv[1]))
s=f['fragments'][f['winner']]['shadow']
assert s['inside'] and not s['shadowed'] and s['d'] >= s['D'] - s['bias'], s" "$work/out"
check trace-projection 0 "$cli" trace "$src/assets/scenes/shadow-box.json" --stage projection --count 4
expect trace-projection-records python3 -c "
import json,sys
lines=[json.loads(l) for l in open(sys.argv[1])]
assert [l['kind'] for l in lines] == ['stage'] + ['projection'] * 3, lines
assert lines[0]['stage'] == 'projection' and lines[0]['step'] == 0
v=lines[1]
assert v['outcome']=='hit' and abs(v['t'] - v['numerator'] / v['denominator']) < 1e-5, v" "$work/out"

check explain-background 0 "$cli" explain "$quad" --pixel 0,0
expect explain-background-says grep -q "no polygon covers this pixel" "$work/out"
check explain-outside 2 "$cli" explain "$quad" --pixel 64,10
expect explain-outside-line one_line_error "outside the 64 x 48 image"
check explain-bad-pixel 2 "$cli" explain "$quad" --pixel here
expect explain-bad-pixel-line one_line_error "--pixel: expected X,Y"

# render notes, on one line to stderr, a scene that models more than its image shows.
check render-notes-texture 0 "$cli" render "$src/assets/scenes/textured-cube.json" --size 64x48 -o "$work/tiny.png"
expect render-notes-one-line one_line_error "16 x 16 would do"
check render-no-note 0 "$cli" render "$src/assets/scenes/textured-cube.json" -o "$work/full.png"
expect render-no-note-quiet test ! -s "$work/err"

# render --shading all writes all three or none (issue 27: OUT-flat.png was left behind
# when OUT-gouraud.png could not be written); a pipe given as -o is refused, left a pipe.
mkdir -p "$work/all" "$work/all/out-gouraud.png"
check render-all-or-none 1 "$cli" render "$src/assets/scenes/lit-sphere.json" --shading all -o "$work/all/out.png"
expect render-all-or-none-line one_line_error "out-gouraud.png"
expect render-all-or-none-nothing-left test -z "$(ls "$work/all" | grep -v '^out-gouraud.png$')"
# trace's bounds read as whole numbers (a 309-digit bound before), 2^63 refused.
check trace-from-negative 2 "$cli" trace "$src/assets/scenes/tiler-quad.json" --from -1
expect trace-from-negative-line one_line_error "not in range 0 to 1125899906842624"
check trace-count-huge 2 "$cli" trace "$src/assets/scenes/tiler-quad.json" --count 9223372036854775808
expect trace-count-huge-line one_line_error "--count"
mkfifo "$work/pipe.png"
check render-onto-pipe 1 "$cli" render "$src/assets/scenes/tiler-quad.json" -o "$work/pipe.png"
expect render-onto-pipe-line one_line_error "not a regular file"
expect render-onto-pipe-still-a-pipe test -p "$work/pipe.png"

# lesson: the list, a lesson's steps and answers as core computes them; a bad id is one line.
check lesson-list 0 "$cli" lesson
expect lesson-list-eleven test "$(wc -l <"$work/out")" = 11
# A folder with one broken lesson: the good ones listed, the bad one named, exit 1.
mkdir -p "$work/lessons"
cp "$src/lessons/02-tiler.json" "$src/lessons/03-gouraud.json" "$work/lessons/"
echo '{"id": "broken", "title": ' >"$work/lessons/04-broken.json"
check lesson-list-one-broken 1 env RASTERSTEP_LESSONS="$work/lessons" "$cli" lesson
expect lesson-list-good-ones-listed test "$(wc -l <"$work/out")" = 2
expect lesson-list-bad-one-named one_line_error "04-broken.json"
# measure's shadows family on a scene with nothing to shadow: refused with why, not zeros.
check measure-shadow-scene-without-shadows 2 "$cli" measure --family shadows --quick --shadow-scene "$src/assets/scenes/teapot.json"
expect measure-shadow-scene-line one_line_error "no object receives shadows"
# --version: the version and the commit.
check version 0 "$cli" --version
expect version-line grep -Eq '^rasterstep-cli [0-9]+[.][0-9]+ [(]commit [^)]+[)]$' "$work/out"
# A step's place that points nowhere in its timeline (polygon 99999): the lesson's error.
sed 's/"at": "polygon 0"/"at": "polygon 99999"/' "$src/lessons/02-tiler.json" >"$work/nowhere.json"
check lesson-place-nowhere 2 "$cli" lesson "$work/nowhere.json"
expect lesson-place-nowhere-line one_line_error 'steps[0].at: "polygon 99999" is no place'
expect lesson-place-nowhere-prints-nothing test ! -s "$work/out"
check lesson-gouraud 0 "$cli" lesson gouraud
expect lesson-gouraud-answer grep -q "answer: -0.025 0.00423077 0.00576923" "$work/out"
check lesson-step 0 "$cli" lesson tiler --step 2
expect lesson-step-one grep -q "step 2 of 6, at scanline 0 20" "$work/out"
check lesson-unknown 2 "$cli" lesson no-such-lesson
expect lesson-unknown-line one_line_error 'no lesson "no-such-lesson"'
check lesson-step-past 2 "$cli" lesson tiler --step 9
expect lesson-step-past-line one_line_error "has 6 steps"

# bench: one JSON object with every renderer's speed and the ratios.
check bench 0 "$cli" bench "$quad" --frames 2
expect bench-json python3 -c "
import json,sys
b=json.load(open(sys.argv[1]))
assert set(b['megapixelsPerSecond']) == {'core','coreThreads','recorder','llvmpipe1','llvmpipeDefault'}
assert all(v > 0 for v in b['megapixelsPerSecond'].values())
assert b['recorder']['bytesPerPixelRecord'] <= 32 and b['recorder']['pixelRecords'] > 0" "$work/out"

# bench --suite: the classes asked for, each timed on core (1 and 2 threads) and llvmpipe.
check bench-suite 0 "$cli" bench --suite --only slivers full-screen-quad --frames 1
expect bench-suite-json python3 -c "
import json,sys
b=json.load(open(sys.argv[1]))
assert [r['class'] for r in b['suite']] == ['slivers', 'full-screen-quad'], b['suite']
for r in b['suite']:
    assert set(r['medianMilliseconds']) == {'core1','core2','llvmpipe1','llvmpipeDefault'}
    assert all(v > 0 for v in r['medianMilliseconds'].values())
    ms, q = r['medianMilliseconds'], r['ratios']
    assert abs(q['core1OverLlvmpipe1'] - ms['llvmpipe1'] / ms['core1']) < 1e-9
    assert abs(q['core2OverCore1'] - ms['core1'] / ms['core2']) < 1e-9" "$work/out"
check bench-suite-markdown 0 "$cli" bench --suite --only teapot --frames 1 --markdown
expect bench-suite-table test "$(grep -c '^| teapot, Gouraud + depth, 1024 x 1024 | ' "$work/out")" = 1
check bench-suite-unknown 1 "$cli" bench --suite --only no-such-class
expect bench-suite-unknown-line one_line_error 'no class "no-such-class"'
check bench-no-scene 1 "$cli" bench
expect bench-no-scene-line one_line_error 'give a scene file (or --suite)'

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" = 0 ]
