"""The skip policy of conftest.py: an unlisted skip fails the session, by name."""
import os
import shutil
import subprocess
import sys


def _run(tmp_path, body):
    shutil.copy(os.path.join(os.path.dirname(__file__), "conftest.py"), tmp_path / "conftest.py")
    (tmp_path / "test_sample.py").write_text("import pytest\n\n" + body)
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(tmp_path)],
                          capture_output=True, text=True, env=env, timeout=120)


def test_an_unlisted_skip_fails_the_session(tmp_path):
    r = _run(tmp_path, "def test_skipped():\n    pytest.skip('no reason allowed')\n\ndef test_fine():\n    pass\n")
    assert r.returncode != 0, r.stdout
    assert "test_sample.py::test_skipped was skipped, and tests/allowed-skips.txt does not allow it" in r.stdout


def test_no_skip_passes(tmp_path):
    r = _run(tmp_path, "def test_fine():\n    pass\n")
    assert r.returncode == 0, r.stdout + r.stderr
