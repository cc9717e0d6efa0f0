#!/usr/bin/env bash
# Re-renders the golden images of tests/golden/suite.toml that are missing or over their tolerance (wrinkle check
# --update prints each one it writes and by how much it changed). Look at each one before committing it.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
scripts/build.sh release >/dev/null
build/release/wrinkle check tests/golden/suite.toml --update "$@"
echo "goldens written to tests/golden/ — inspect them (git diff --stat tests/golden) before committing"
