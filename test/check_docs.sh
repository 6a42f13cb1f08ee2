#!/bin/sh
# Builds the API documentation (doc/Doxyfile: the public headers of
# rlinterface/, agents/ and environments/, with doc/GUIDE.md as the main page)
# into OUTPUT_DIR/html and fails if doxygen printed any warning, e.g. an
# undocumented public class or member. Used by `make doc` and the api_docs test.
# Usage: check_docs.sh [OUTPUT_DIR]   (default: build-doc; relative to the
# current folder; doxygen itself runs from the repository root).
# DOXYGEN names the program (default: doxygen from PATH).
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-build-doc}
doxygen=${DOXYGEN:-doxygen}
if ! command -v "$doxygen" >/dev/null 2>&1; then
  echo "check_docs: $doxygen not found (Debian: apt-get install doxygen)" >&2
  exit 1
fi
mkdir -p "$out" || exit 1
out=$(cd "$out" && pwd)
log="$out/doxygen-warnings.log"
rm -rf "$out/html"
# The output folder overrides doc/Doxyfile's; every other path is relative
# to the repository root.
(cd "$root" && { cat doc/Doxyfile; echo "OUTPUT_DIRECTORY = \"$out\""; } | "$doxygen" - 2>"$log")
status=$?
if [ -s "$log" ]; then
  cat "$log" >&2
  echo "check_docs: doxygen printed $(wc -l <"$log" | tr -d ' ') warning line(s) (also in $log)" >&2
  exit 1
fi
if [ "$status" -ne 0 ] || [ ! -f "$out/html/index.html" ]; then
  echo "check_docs: doxygen failed (exit status $status)" >&2
  exit 1
fi
echo "API documentation: $out/html/index.html (no doxygen warnings)"
