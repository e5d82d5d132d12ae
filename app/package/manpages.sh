#!/usr/bin/env bash
# app/package/manpages.sh GUI CLI OUTDIR: the man pages of both programs, by Debian's
# help2man from their own --help and --version; rasterstep-cli's gets a section per verb
# (each verb's own --help), so every verb is covered. Written gzipped, as Debian ships them.
set -euo pipefail
gui=$1 cli=$2 out=$3
# (A sanitized build's programs: their --help is what is read; no leak report at exit.)
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# roff: a line that starts with . or ' would be a request; backslashes escape.
roff() { sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }
{
  echo "[VERBS]"
  for verb in render trace explain bench measure lesson glref compare; do
    echo ".SS $verb"
    echo ".nf"
    "$cli" "$verb" --help | roff
    echo ".fi"
  done
  echo "[FILES]"
  echo "Scenes, meshes, textures and lessons: ../share/rasterstep beside the program's folder"
  echo "(/usr/share/rasterstep from the package); \$RASTERSTEP_ASSETS and \$RASTERSTEP_LESSONS override."
} > "$work/cli.h2m"
{
  echo "[FILES]"
  echo "Scenes, meshes, textures and lessons: ../share/rasterstep beside the program's folder"
  echo "(/usr/share/rasterstep from the package). A student's progress:"
  echo "\$XDG_CONFIG_HOME/rasterstep/progress.json (~/.config/rasterstep/progress.json)."
} > "$work/gui.h2m"
help2man --no-info --no-discard-stderr --section=1 --name="step through the classic rendering pipeline, stage by stage" \
  --include="$work/gui.h2m" --output="$work/rasterstep.1" "$gui"
help2man --no-info --no-discard-stderr --section=1 --name="render, trace, explain, measure and check rasterstep scenes headlessly" \
  --include="$work/cli.h2m" --output="$work/rasterstep-cli.1" "$cli"
for page in rasterstep rasterstep-cli; do
  gzip -9n -c "$work/$page.1" > "$out/$page.1.gz.new"
  mv "$out/$page.1.gz.new" "$out/$page.1.gz"
done
