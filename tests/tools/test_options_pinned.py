#!/usr/bin/env python3
"""docs.every_option_pinned: every option that the shipped configs leave off has a test that pins it.

  test_options_pinned.py SOURCE_DIR GTEST_PROGRAM...

An option is left off when no shipped config (configs/*.yaml) sets its key, when every config that
sets it sets it to 0, false or none, or, for a key that takes one of several values, for each value
that neither its default nor any config names (as `key=value`). Each such option must be a row of
the table "Every option and the test that pins it" in docs/reliability.md, and each test a row
names must exist: `Suite.Case` among the GoogleTest programs' tests (parameterised ones without
their prefix and suffix), `file.py::test_name` among python/tests. Exit 1, naming what is missing.
"""
import glob
import os
import re
import subprocess
import sys

import yaml

NEUTRAL = {"0", "0.0", "False", "false", "none", "[0, 0]", "[0, 0, 0]"}
TABLE_TITLE = "## Every option and the test that pins it"


def flatten(node, prefix=""):
    out = {}
    for key, value in (node or {}).items():
        if isinstance(value, dict):
            out.update(flatten(value, f"{prefix}{key}."))
        else:
            out[prefix + str(key)] = str(value)
    return out


def parameter_rows(source):
    """[(key, type, default)] of every table of docs/parameters.md"""
    rows = []
    with open(os.path.join(source, "docs", "parameters.md"), encoding="utf-8") as f:
        for line in f:
            if not line.startswith("| `"):
                continue
            cells = [c.strip() for c in line.strip().strip("|").split(" | ")]
            rows.append((cells[0].strip("`"), cells[1], cells[3].strip("`")))
    return rows


def options_left_off(source):
    configs = [flatten(yaml.safe_load(open(p, encoding="utf-8"))) for p in sorted(glob.glob(os.path.join(source, "configs", "*.yaml")))]
    wanted = set()
    rows = parameter_rows(source)
    # a key both scenario tables have is one option: the arm's table shows no defaults ("-", they
    # depend on the arm), the planar one does
    known = {key: default for key, _, default in rows if default != "-"}
    for key, kind, default in rows:
        default = known.get(key, default)
        values = {c[key] for c in configs if key in c}
        if kind.startswith("one of "):
            for value in (v.strip() for v in kind[len("one of "):].split(",")):
                if value != default and value not in values:
                    wanted.add(f"{key}={value}")
        elif not values or values <= NEUTRAL:
            wanted.add(key)
    return wanted


def table(source):
    """{option: [tests]} from the table, and the line numbers of rows without a test"""
    with open(os.path.join(source, "docs", "reliability.md"), encoding="utf-8") as f:
        text = f.read()
    if TABLE_TITLE not in text:
        return None, []
    section = text.split(TABLE_TITLE, 1)[1].split("\n## ", 1)[0]
    rows, empty = {}, []
    for line in section.splitlines():
        if not line.startswith("| `"):
            continue
        cells = line.strip().strip("|").split(" | ")
        options = re.findall(r"`([^`]+)`", cells[0])
        tests = re.findall(r"`([^`]+)`", cells[-1])
        if not tests:
            empty.append(cells[0])
        for option in options:
            rows.setdefault(option, []).extend(tests)
    return rows, empty


def gtest_names(programs):
    names = set()
    for program in programs:
        listed = subprocess.run([program, "--gtest_list_tests"], check=True, capture_output=True, text=True).stdout
        suite = ""
        for line in listed.splitlines():
            if not line.startswith(" "):
                suite = line.split("#")[0].strip().rstrip(".").split("/")[-1]
            else:
                case = line.split("#")[0].strip().split("/")[0]
                names.add(f"{suite}.{case}")
    return names


def python_names(source):
    names = set()
    for path in glob.glob(os.path.join(source, "python", "tests", "test_*.py")):
        with open(path, encoding="utf-8") as f:
            for m in re.finditer(r"^def (test_\w+)", f.read(), re.M):
                names.add(f"{os.path.basename(path)}::{m.group(1)}")
    return names


def main():
    source, programs = sys.argv[1], sys.argv[2:]
    rows, empty = table(source)
    if rows is None:
        print(f"docs/reliability.md has no section '{TABLE_TITLE}'")
        return 1
    problems = [f"the row {r} names no test" for r in empty]
    missing = sorted(options_left_off(source) - set(rows))
    problems += [f"`{o}` is off in every shipped config and has no row" for o in missing]
    known = gtest_names(programs) | python_names(source)
    for option, tests in sorted(rows.items()):
        for test in tests:
            if test not in known:
                problems.append(f"`{option}`: no test `{test}` (neither a GoogleTest case nor a python/tests function)")
    for p in problems:
        print(f"docs/reliability.md: {p}")
    print(f"{len(rows)} options in the table, {len(options_left_off(source))} off in every shipped config, "
          f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
