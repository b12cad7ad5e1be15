#!/usr/bin/env bash
# The shipped arms' table of docs/robots.md (tools/contact_tables.py arms). Usage: tools/arms-table.sh IMPCTL
set -euo pipefail
impctl=$(realpath "$1")
cd "$(dirname "$0")/.."
exec /usr/bin/python3 tools/contact_tables.py "$impctl" arms
