#!/usr/bin/env python3
"""Mutation check: does the test suite catch each deliberate fault of tests/mutants/mutants.ini?

  tools/mutants.py --check                 each mutant applies (its `find` occurs exactly once)
  tools/mutants.py [--only a,b] [--jobs N] [--fresh]
                                           make mutants: copy the tree to build/mutants/src,
                                           build once and run the tests (they must pass), then for
                                           each mutant apply it, rebuild, run the tests until the
                                           first failure, restore it. Exit 1 if any survives.

Each mutant's test runs first: the CTest entry that caught it last time (build/mutants/journal.json),
or else the one docs/reliability.md's table names; if it fails the mutant is caught, otherwise every
test runs. A run is resumable: the journal keeps each verdict with a fingerprint of the tree (every
tracked file's path and content, but the Markdown docs', whose checks can only catch more, and this
tool's and its list's), and a run on the same tree skips each mutant it has a verdict for as the
mutant is defined now (--fresh: none), so that the whole list can be run in parts.

The scratch build is Release at -O1 through ccache, with the Python module (python/'s mutants are
caught by python.pytest) and without the benchmarks. Results go to
build/mutants/report.md and standard output; progress with the time left, estimated from the
mutants so far, goes to standard error.
"""
import argparse
import configparser
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import time

SRC = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
LIST = os.path.join(SRC, "tests", "mutants", "mutants.ini")
WORK = os.path.join(SRC, "build", "mutants")
MAX_MUTANTS = 300  # a bound on the work: each mutant is a rebuild (a full run is hours; --only runs a part)


def fail(message):
    print(f"impctl: error: {message}", file=sys.stderr)
    sys.exit(2)


def load(root):
    parser = configparser.ConfigParser(interpolation=None, comment_prefixes=("#",), empty_lines_in_values=False)
    parser.optionxform = str
    with open(LIST, encoding="utf-8") as f:
        parser.read_file(f)
    mutants = []
    for name in parser.sections():
        m = parser[name]
        for key in ("file", "find", "replace", "why"):
            if key not in m or not m[key].strip():
                fail(f"{os.path.relpath(LIST, SRC)}: [{name}] has no '{key}'")
        mutants.append({"name": name, "file": m["file"].strip(), "find": m["find"], "replace": m["replace"],
                        "why": m["why"].strip()})
    if len(mutants) > MAX_MUTANTS:
        fail(f"{os.path.relpath(LIST, SRC)}: {len(mutants)} mutants, more than the bound of {MAX_MUTANTS}")
    problems = []
    for m in mutants:
        path = os.path.join(root, m["file"])
        if not os.path.isfile(path):
            problems.append(f"[{m['name']}] file = {m['file']}: no such file")
            continue
        with open(path, encoding="utf-8") as f:
            count = f.read().count(m["find"])
        if count != 1:
            problems.append(f"[{m['name']}] find = {m['find']!r}: occurs {count} times in {m['file']}, expected once")
        if m["find"] == m["replace"]:
            problems.append(f"[{m['name']}]: replace is the same as find")
    return mutants, problems


def tracked_files():
    out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=SRC,
                         check=True, capture_output=True).stdout
    return [p for p in out.decode().split("\0") if p and os.path.isfile(os.path.join(SRC, p))]


def copy_tree(dest):
    """Copies the tracked files; returns the tree's fingerprint (their paths and contents)."""
    if os.path.isdir(dest):
        shutil.rmtree(dest)
    for rel in sorted(tracked_files()):
        target = os.path.join(dest, rel)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        # new times, not the originals: an object built from a mutant of an interrupted run must
        # never look newer than its restored source (ccache makes the full rebuild cheap)
        shutil.copy(os.path.join(SRC, rel), target)
    return fingerprint(dest)


# what a verdict does not depend on: prose (the docs' checks can only catch more), this tool and
# its list (each verdict keeps its mutant's own file, find and replace)
UNFINGERPRINTED = (os.path.join("tools", "mutants.py"), os.path.join("tests", "mutants", "mutants.ini"))


def fingerprint(tree):
    """sha256 over the paths and contents of the tree's files under test (tracked in SRC)"""
    digest = hashlib.sha256()
    for rel in sorted(tracked_files()):
        if rel.endswith(".md") or rel in UNFINGERPRINTED or not os.path.isfile(os.path.join(tree, rel)):
            continue
        with open(os.path.join(tree, rel), "rb") as f:
            digest.update(rel.encode() + b"\0" + hashlib.sha256(f.read()).digest())
    return digest.hexdigest()


JOURNAL = os.path.join(WORK, "journal.json")


def read_journal():
    """{"fingerprint": the tree's, "results": {name: result}, "caught_by": {name: CTest entry}}"""
    try:
        with open(JOURNAL, encoding="utf-8") as f:
            journal = json.load(f)
        if isinstance(journal.get("results"), dict) and isinstance(journal.get("caught_by"), dict):
            return journal
    except (OSError, ValueError):
        pass
    return {"fingerprint": "", "results": {}, "caught_by": {}}


def write_journal(journal):
    temporary = JOURNAL + ".part"
    with open(temporary, "w", encoding="utf-8") as f:
        json.dump(journal, f, indent=1, sort_keys=True)
        f.flush()
        os.fsync(f.fileno())
    os.replace(temporary, JOURNAL)


def documented_catchers():
    """{mutant: the first failing test} from docs/reliability.md's table of the mutation check"""
    found = {}
    try:
        with open(os.path.join(SRC, "docs", "reliability.md"), encoding="utf-8") as f:
            for line in f:
                # | `name` | what it breaks | `Test` [(by hand ...)] | seconds |
                m = re.match(r"^\| `([\w.-]+)` \|.*\| `([^`]+)`[^|`]* \| [^|]*\|\s*$", line)
                if m:
                    found.setdefault(m.group(1), m.group(2))
    except OSError:
        pass
    return found


def ctest_entry(test, entries):
    """The CTest entry that runs `test`: itself, or its GoogleTest suite (Suite.Case, Prefix/Suite.Case/param)"""
    if test in entries:
        return test
    suite = test.split(".", 1)[0]
    return suite if suite in entries else None


def run(cmd, cwd, log):
    with open(log, "w", encoding="utf-8") as out:
        return subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT).returncode


def first_failure(log):
    with open(log, encoding="utf-8", errors="replace") as f:
        for line in f:
            if "***Failed" in line or "***Exception" in line or "***Timeout" in line:
                return line.split(":", 1)[-1].split("...")[0].strip()
    return "?"


# What a mutant rebuilds: the test executables and the command they run. The fuzz-corpus
# replays and the examples are left out (they would rebuild the guarded controllers three times
# more for each mutant, and the unit tests test the same code), and so are their tests.
# impctl_cli_extras: the man page and the completion, which install.staged installs
# _impctl: the Python module, for the mutants of python/ (python.pytest catches them)
TARGETS = ["impctl_tests", "impctl_cli_tests", "impctl_no_allocation_tests", "impctl_robot_model_tests",
           "impctl_plant_tests", "impctl_thread_tests", "impctl_soak", "impctl", "impctl_cli_extras", "_impctl"]
EXCLUDED_TESTS = "^(tools[.]mutants_apply|fuzz[.]replay[.].*|examples[.].*)$"


def build_and_test(build, jobs, log_prefix, first=None):
    """"passed", "failed" or "build-failed", and the entry that failed first when it is `first`"""
    if run(["cmake", "--build", build, "-j", str(jobs), "--target"] + TARGETS, build, log_prefix + ".build.log") != 0:
        return "build-failed", None
    # every program is rebuilt, so that a test that runs another (the CLI's) never runs a stale one
    if first is not None:
        if run(["ctest", "--test-dir", build, "--timeout", "300", "-R", "^" + re.escape(first) + "$"], build,
               log_prefix + ".first.log") != 0:
            return "failed", first
    # -j: parallel; --stop-on-failure: the first failing test kills the mutant. tools.mutants_apply
    # is left out: in the scratch copy it fails for every mutant (its `find` is gone), which
    # would count every mutant as caught
    rc = run(["ctest", "--test-dir", build, "-j", str(jobs), "--stop-on-failure", "--timeout", "300",
              "-E", EXCLUDED_TESTS], build, log_prefix + ".test.log")
    return ("passed", None) if rc == 0 else ("failed", None)


def write_report(results, total):
    """build/mutants/report.md: the verdicts so far; returns it and whether any mutant survived or did not build"""
    survived = [r for r in results if r["outcome"] == "passed"]
    broken = [r for r in results if r["outcome"] == "build-failed"]
    lines = ["| mutant | what it breaks | first failing test | s |", "|---|---|---|---|"]
    for r in results:
        first = {"failed": f"`{r['caught_by']}`", "passed": "**survived**", "build-failed": "**does not build**"}[r["outcome"]]
        lines.append(f"| `{r['name']}` | {r['why']} | {first} | {r['seconds']:.0f} |")
    summary = (f"{len(results) - len(survived) - len(broken)} of {len(results)} mutants caught, "
               f"{len(survived)} survived, {len(broken)} do not build"
               + (f"; {total - len(results)} not yet run" if len(results) < total else ""))
    report = "\n".join(lines) + "\n\n" + summary + "\n"
    with open(os.path.join(WORK, "report.md"), "w", encoding="utf-8") as f:
        f.write(report)
    return report, bool(survived or broken)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="only check that every mutant applies")
    ap.add_argument("--only", default="", help="comma-separated mutant names")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--fresh", action="store_true", help="forget the verdicts of earlier runs on the same tree")
    args = ap.parse_args()

    mutants, problems = load(SRC)
    if problems:
        for p in problems:
            print(f"impctl: error: {os.path.relpath(LIST, SRC)}: {p}", file=sys.stderr)
        sys.exit(2)
    if args.check:
        print(f"{len(mutants)} mutants, each applies exactly once")
        return 0
    if shutil.which("ccache") is None:
        fail("ccache is not installed (tools/ensure-deps.sh --mutants installs it)")
    if args.only:
        wanted = args.only.split(",")
        unknown = [w for w in wanted if w not in {m["name"] for m in mutants}]
        if unknown:
            fail(f"--only: unknown mutant(s) {', '.join(unknown)}; see {os.path.relpath(LIST, SRC)}")
        by_name = {m["name"]: m for m in mutants}
        mutants = [by_name[w] for w in wanted]  # in the order given

    src, build, logs = os.path.join(WORK, "src"), os.path.join(WORK, "build"), os.path.join(WORK, "logs")
    print(f"mutants: copying the tree to {os.path.relpath(src, SRC)}", file=sys.stderr)
    fingerprint = copy_tree(src)
    journal = read_journal()
    if journal["fingerprint"] != fingerprint or args.fresh:
        journal["fingerprint"], journal["results"] = fingerprint, {}
    # a mutant caught stays caught, as it was defined then; one that survived or did not build runs again
    done = {name: r for name, r in journal["results"].items() if r.get("outcome") == "failed" and
            any(m["name"] == name and all(m[k] == r.get(k) for k in ("file", "find", "replace")) for m in mutants)}
    if done:
        print(f"mutants: {sum(m['name'] in done for m in mutants)} of these have a verdict on this tree "
              f"(build/mutants/journal.json; --fresh to run them again)", file=sys.stderr)
    # a fresh build directory each run: an interrupted run can leave a half-linked executable
    # behind that make then takes as up to date (ccache makes the rebuild cheap)
    if os.path.isdir(build):
        shutil.rmtree(build)
    os.makedirs(build, exist_ok=True)
    os.makedirs(logs, exist_ok=True)
    # -O1: each mutant is a rebuild, and -O1 compiles Eigen-heavy code about twice as fast as -O2;
    # the tests and their verdicts are the same; the test programs' own code at -O0, as under the
    # sanitizers (tests/CMakeLists.txt), where BuildFlags tells whether they run the libraries' copies
    # ccache: restoring a mutated file brings back the baseline's objects from the cache, so each
    # mutant costs one rebuild of what depends on its file, not two; no unity build, so that a
    # mutant recompiles its own file and not the seven batched with it
    configure = ["cmake", "-S", src, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG",
                 "-DIMPCTL_BUILD_PYTHON=ON", "-DIMPCTL_BUILD_BENCH=OFF", "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache",
                 "-DIMPCTL_UNITY_BUILD=OFF", "-DIMPCTL_TESTS_OPTIMIZATION=-O0"]
    if run(configure, src, os.path.join(logs, "configure.log")) != 0:
        fail(f"configure failed: {os.path.join(logs, 'configure.log')}")
    print("mutants: building and testing the unmutated tree", file=sys.stderr)
    baseline, _ = build_and_test(build, args.jobs, os.path.join(logs, "baseline"))
    if baseline != "passed":
        fail(f"the unmutated tree does not pass its tests ({baseline}): see {logs}/baseline.*.log")

    listed = subprocess.run(["ctest", "--test-dir", build, "--show-only=json-v1"], check=True, capture_output=True).stdout
    entries = {t["name"] for t in json.loads(listed)["tests"]}
    documented = documented_catchers()
    results = []
    started = time.monotonic()
    ran = 0
    todo = sum(m["name"] not in done for m in mutants)
    for i, m in enumerate(mutants):
        if m["name"] in done:
            results.append(done[m["name"]])
            continue
        hint = journal["caught_by"].get(m["name"]) or documented.get(m["name"])
        first = ctest_entry(hint, entries) if hint else None
        if first is not None and re.match(EXCLUDED_TESTS, first):
            first = None  # an excluded entry (tools.mutants_apply fails for every mutant) never decides
        path = os.path.join(src, m["file"])
        with open(path, encoding="utf-8") as f:
            original = f.read()
        with open(path, "w", encoding="utf-8") as f:
            f.write(original.replace(m["find"], m["replace"], 1))
        t0 = time.monotonic()
        outcome, first_failed = build_and_test(build, args.jobs, os.path.join(logs, m["name"]), first)
        seconds = time.monotonic() - t0
        with open(path, "w", encoding="utf-8") as f:
            f.write(original)
        caught_by = ""
        if outcome == "failed":
            caught_by = first_failed or first_failure(os.path.join(logs, m["name"] + ".test.log"))
            if caught_by in entries:
                journal["caught_by"][m["name"]] = caught_by
        result = {**m, "outcome": outcome, "caught_by": caught_by, "seconds": seconds}
        results.append(result)
        done[m["name"]] = result
        write_journal(journal)  # after each mutant: an interrupted run resumes here
        write_report(results, len(mutants))
        ran += 1
        elapsed = time.monotonic() - started
        left = elapsed / ran * (todo - ran)
        verdict = {"failed": f"caught by {caught_by}", "passed": "SURVIVED", "build-failed": "DOES NOT BUILD"}[outcome]
        print(f"mutants: {i + 1}/{len(mutants)} {m['name']}: {verdict} ({seconds:.0f} s; about {left / 60:.0f} min left)",
              file=sys.stderr)

    report, bad = write_report(results, len(mutants))
    print(report)
    return 1 if bad else 0

if __name__ == "__main__":
    sys.exit(main())
