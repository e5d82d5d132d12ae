#!/usr/bin/env bash
# `rasterstep-cli measure --quick` as CI runs it: every method of every family present,
# every number finite, a Pareto front in every family, the orderings the notes predict,
# the chart a well-formed SVG with a point per row, the CSV a row per point; bad input one
# line and exit 2, nothing written. Usage: measure_cli_test.sh CLI
set -euo pipefail
cli=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$cli" measure --quick --repeats 1 --json --svg "$work/chart.svg" --csv "$work/table.csv" --budget 2 \
    >"$work/out.json" 2>"$work/err"
grep -q "wrote the chart to $work/chart.svg" "$work/err"
grep -q "50/50\|done" "$work/err"  # the progress bar ran to its end
python3 - "$work/out.json" "$work/chart.svg" "$work/table.csv" <<'PY'
import csv, json, math, sys
import xml.etree.ElementTree as ET
out = json.load(open(sys.argv[1]))
points = out["points"]
methods = {
    "shading": {"flat", "gouraud", "phong", "phong, not renormalized", "flat (textbook)", "gouraud (textbook)", "phong (textbook)"},
    "stepping": {"affine", "affine, exact every 8", "affine, exact every 16", "affine, exact every 32", "hyperbolic"},
    "filtering": {"nearest", "bilinear", "nearest, mipmap level"},
    "shadows": {"projected", "buffer, no bias", "buffer, bias 0.0005 + slope 2", "buffer, bias 0.05 + slope 2"},
}
for family, wanted in methods.items():
    got = {p["method"] for p in points if p["family"] == family}
    assert got == wanted, (family, got ^ wanted)
    assert any(p["pareto"] for p in points if p["family"] == family), ("no Pareto front", family)
for p in points:
    for k in ("ms", "rmse", "max", "failureCount"):
        assert math.isfinite(p[k]), (p, k)
    assert p["ms"] > 0 and p["rmse"] >= 0 and p["max"] >= p["rmse"] - 1e-9, p
at = {(p["family"], p["method"], p["setting"]): p for p in points}
for n in ("8 segments", "32 segments", "128 segments"):
    assert at["shading", "phong", n]["rmse"] < at["shading", "gouraud", n]["rmse"] < at["shading", "flat", n]["rmse"], n
assert at["stepping", "hyperbolic", "60 deg"]["rmse"] < at["stepping", "affine", "60 deg"]["rmse"]
assert out["budget"] == 2 and any(c["point"] for c in out["cheapest"])
# The chart: well-formed, a circle per point, one panel title per family, axes with units.
svg = ET.parse(sys.argv[2]).getroot()
ns = "{http://www.w3.org/2000/svg}"
# (a circle per point on its family's error panel, and again on its failure panel)
assert len(svg.findall(f".//{ns}circle")) == len(points) + sum(1 for p in points if p["failure"])
texts = [t.text for t in svg.iter(f"{ns}text")]
for family in methods:
    assert family in texts, family
for title in ("shading: highlight peak lost", "stepping: (s, t) RMSE, texels", "filtering: pixels off by more than 2"):
    assert title in texts, title
# The points' labels never stack: no two of them (9 px, about 5.5 px a character) overlap.
boxes = [(float(t.get("x")), float(t.get("y")) - 9, float(t.get("x")) + 5.5 * len(t.text), float(t.get("y")))
         for t in svg.iter(f"{ns}text") if t.get("font-size") == "9"]
for i, a in enumerate(boxes):
    for b in boxes[i + 1:]:
        assert a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1], ("labels overlap", a, b)
assert "time per frame (ms, log)" in texts and "RMSE (0..255, log)" in texts
rows = list(csv.DictReader(open(sys.argv[3])))
assert len(rows) == len(points) and rows[0]["family"] == points[0]["family"]
# Each row says the image it measured: a quick run's sphere is 320 x 240, not the full run's 640 x 480.
assert all(r["image"] == "320x240" for r in rows if r["family"] == "shading"), {r["image"] for r in rows}
print(f"measure --quick: {len(points)} points, chart and table complete")
PY
# Bad input: one line naming it, exit 2, no chart written.
set +e
"$cli" measure --family colour --svg "$work/none.svg" >"$work/out" 2>"$work/err"
code=$?
set -e
[ "$code" = 2 ] || { echo "FAIL: --family colour exited $code"; exit 1; }
[ "$(wc -l <"$work/err")" = 1 ] && grep -q 'unknown family "colour"' "$work/err" || { echo "FAIL: $(cat "$work/err")"; exit 1; }
[ ! -e "$work/none.svg" ] || { echo "FAIL: a chart was written for bad input"; exit 1; }
set +e
"$cli" measure --budget nan --svg "$work/none.svg" >"$work/out" 2>"$work/err"
code=$?
set -e
[ "$code" = 2 ] && [ "$(wc -l <"$work/err")" = 1 ] && grep -q -- "--budget" "$work/err" || { echo "FAIL: --budget nan exited $code: $(cat "$work/err")"; exit 1; }
[ ! -e "$work/none.svg" ] || { echo "FAIL: a chart was written for --budget nan"; exit 1; }
echo "measure: bad input refused"
