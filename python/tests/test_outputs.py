"""The report's files are written whole or not at all (impctl.report._write_whole)."""
import errno
import os
import subprocess
import sys


def test_a_report_file_is_written_whole_or_not_at_all(tmp_path):
    # a disk that fills up: a 64 KiB file-size limit (SIGXFSZ ignored, so the write fails with
    # EFBIG as on a full disk); a 200 kB file must raise, leaving nothing under its name and no
    # temporary file beside it
    target = tmp_path / "big.txt"
    code = f"""
import resource, signal, sys
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
resource.setrlimit(resource.RLIMIT_FSIZE, (65536, 65536))
from impctl.report import _write_whole
try:
    _write_whole({str(target)!r}, lambda f: f.write("x" * 200000))
except OSError as e:
    print("OSError", e.errno)
    sys.exit(0)
sys.exit(1)
"""
    r = subprocess.run([sys.executable, "-c", code], env=os.environ, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"OSError {errno.EFBIG}" in r.stdout
    assert os.listdir(tmp_path) == []
    # and within the limit, the whole file under its name, nothing else
    from impctl.report import _write_whole
    _write_whole(str(target), lambda f: f.write("y" * 1000))
    assert target.read_text() == "y" * 1000
    assert os.listdir(tmp_path) == ["big.txt"]
