#!/usr/bin/env python3
"""Every GoogleTest case of the build's test programs runs under CTest (tests/cmake/gtest_suites.cmake).

For each program: the suites it lists (--gtest_list_tests) are exactly the CTest entries that run
it, one per suite, each named by its suite, running --gtest_filter=SUITE.* and keeping the skip
rule (a case that calls GTEST_SKIP marks its entry skipped, which tools/check-skips.sh names).
And no suite is among tests/allowed-skips.txt's allowed skips: the entry of a suite one of whose
cases skips is skipped as a whole, so allowing it would let its other cases' failures pass.
  test_suites_registered.py BUILD_DIR PROGRAM...
"""
import json
import os
import re
import subprocess
import sys


def listed_suites(program):
    out = subprocess.run([program, "--gtest_list_tests"], check=True, capture_output=True, text=True).stdout
    # "Suite." or "Instance/Suite.  # TypeParam = ...", its cases indented below (gtest_main's
    # "Running main() from ..." is no suite)
    return [m.group(1) for m in (re.match(r"^([^ #][^ ]*)\.( .*)?$", line) for line in out.splitlines()) if m]


def main():
    build, programs = sys.argv[1], sys.argv[2:]
    shown = subprocess.run(["ctest", "--test-dir", build, "--show-only=json-v1"], check=True,
                           capture_output=True, text=True).stdout
    entries = {}
    for t in json.loads(shown)["tests"]:
        command = t.get("command") or []
        if command and os.path.basename(command[0]) in {os.path.basename(p) for p in programs}:
            props = {p["name"]: p["value"] for p in t.get("properties", [])}
            entries[t["name"]] = (command, props)
    allowed = set()
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "allowed-skips.txt"), encoding="utf-8") as f:
        for line in f:
            fields = line.strip().split("|")
            if not line.startswith("#") and len(fields) >= 3 and fields[0] == "ctest":
                allowed.add(fields[2])
    problems = []
    registered = 0
    for program in programs:
        suites = listed_suites(program)
        if not suites:
            problems.append(f"{program} lists no suite")
        for suite in suites:
            entry = entries.pop(suite, None)
            if entry is None:
                problems.append(f"{os.path.basename(program)}: suite {suite} has no CTest entry")
                continue
            command, props = entry
            if os.path.realpath(command[0]) != os.path.realpath(program) or command[1:] != [f"--gtest_filter={suite}.*"]:
                problems.append(f"{suite}: runs {command}, not {program} --gtest_filter={suite}.*")
            if "SKIPPED" not in str(props.get("SKIP_REGULAR_EXPRESSION", "")):
                problems.append(f"{suite}: no SKIP_REGULAR_EXPRESSION (a skipped case would pass unseen)")
            if suite in allowed:
                problems.append(f"{suite}: allowed to skip by tests/allowed-skips.txt, which would let the failures of "
                                "its other cases pass as the suite's skip (allow no GoogleTest suite there)")
        registered += len(suites)
    for name in entries:
        problems.append(f"CTest entry {name} runs a program but no suite of it")
    for p in problems:
        print("FAIL:", p)
    if problems:
        return 1
    print(f"ok: {registered} suites of {len(programs)} programs, each one CTest entry")
    return 0


if __name__ == "__main__":
    sys.exit(main())
