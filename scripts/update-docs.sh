#!/usr/bin/env bash
# Rewrites the generated part of docs/configuration.md (between its BEGIN and END markers) from
# the binary: `tribosph config --markdown`. tests/docs (python.docs) fails when they differ.
#   BIN=build/tribosph scripts/update-docs.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/tribosph}
/usr/bin/python3 - "$BIN" docs/configuration.md <<'PY'
import subprocess, sys
binary, path = sys.argv[1], sys.argv[2]
table = subprocess.run([binary, "config", "--markdown"], check=True, capture_output=True,
                       text=True).stdout.rstrip("\n")
lines = open(path).read().split("\n")
begin = next(i for i, l in enumerate(lines) if l.startswith("<!-- BEGIN generated"))
end = next(i for i, l in enumerate(lines) if l.startswith("<!-- END generated"))
open(path, "w").write("\n".join(lines[: begin + 1] + [table] + lines[end:]))
print(f"{path}: {table.count(chr(10)) - 1} keys from {binary} config --markdown")
PY
