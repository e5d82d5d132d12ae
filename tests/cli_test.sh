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
expect missing-image-line one_line_error "none.png: cannot read the image"
expect no-temporaries bash -c "! ls '$work' | grep -q tmp-"

# An output that cannot be written is a failure (exit 1), with one line.
check output-under-a-file 1 "$cli" glref "$scene" -o "$work/b.png/out.png"
expect output-under-a-file-line one_line_error "b.png"
mkdir "$work/ro" && chmod 500 "$work/ro"
if [ "$(id -u)" != 0 ]; then
    check unwritable 1 "$cli" glref "$scene" -o "$work/ro/out.png"
    expect unwritable-empty test -z "$(ls "$work/ro")"
fi

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" = 0 ]
