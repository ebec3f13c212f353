"""The `tft` command of the wheel (trifocal/bin/tft through the console
script, and python -m trifocal) is the C program: the same JSON as the CLI
built from the repository (TFT_CLI), byte for byte."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

from trifocal import _cli

PACKAGED = _cli.program_path()


@pytest.fixture
def packaged():
    if not os.access(PACKAGED, os.X_OK):
        pytest.skip("no packaged tft at %s (a source checkout, not an "
                    "installed wheel)" % PACKAGED)
    return PACKAGED


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def test_python_m_trifocal_equals_c_cli(packaged, demo_path):
    exe = os.environ.get("TFT_CLI")
    if not exe:
        pytest.skip("TFT_CLI is not set")
    for args in (["solve", "--no-refine", demo_path],
                 ["solve", "--ransac", "--seed", "3", demo_path],
                 ["solve", "--covariance", demo_path],
                 ["solve", "--covariance", "--sigma", "0.5", demo_path],
                 ["version"]):
        want = run([exe] + args)
        got = run([sys.executable, "-m", "trifocal"] + args)
        assert got.returncode == want.returncode == 0, got.stderr
        assert got.stdout == want.stdout


def test_console_script(packaged, demo_path, tmp_path):
    script = shutil.which("tft", path=os.path.dirname(sys.executable))
    if script is None:
        pytest.skip("no tft console script next to %s" % sys.executable)
    r = run([script, "solve", "--no-refine", demo_path])
    assert r.returncode == 0 and '"tensor":' in r.stdout
    bad = tmp_path / "bad.txt"
    bad.write_text("p 1 2 3\n")
    r = run([script, "solve", str(bad)])       # the C program's own error
    assert r.returncode != 0 and "bad.txt:1" in r.stderr


def test_missing_program_is_explained(monkeypatch, capsys, tmp_path):
    monkeypatch.setattr(_cli, "program_path",
                        lambda: str(tmp_path / "bin" / "tft"))
    assert _cli.main(["version"]) == 127
    assert "not part of this installation" in capsys.readouterr().err
