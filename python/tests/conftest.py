"""No silent skips: a test that pytest skips fails the session unless tests/allowed-skips.txt
allows it (a line "pytest|<where>|<node id>|<reason>"), naming it and the file to change."""
import os

_SKIPPED = []


def _allowed():
    src = os.environ.get("IMPCTL_SOURCE_DIR") or os.path.join(os.path.dirname(__file__), "..", "..")
    allowed = {}
    with open(os.path.join(src, "tests", "allowed-skips.txt"), encoding="utf-8") as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            runner, _where, test, reason = line.rstrip("\n").split("|", 3)
            if runner == "pytest":
                allowed[test] = reason
    return allowed


def pytest_runtest_logreport(report):
    if report.skipped:
        _SKIPPED.append(report.nodeid)


def pytest_sessionfinish(session, exitstatus):
    allowed = _allowed()
    refused = [n for n in _SKIPPED if n not in allowed]
    for nodeid in _SKIPPED:
        if nodeid in allowed:
            print(f"\nimpctl: skipped as allowed: {nodeid}: {allowed[nodeid]}")
    if refused:
        for nodeid in refused:
            print(f"\nimpctl: error: {nodeid} was skipped, and tests/allowed-skips.txt does not allow it")
        session.exitstatus = 1
