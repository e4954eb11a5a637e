"""The scripts under examples/ run as a user runs them and print what they promise.

They are the README's Python snippets (and a cooperative one) as files: a change of the public
interface that breaks a snippet fails here.
"""

import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _run(name: str) -> str:
    proc = subprocess.run([sys.executable, os.path.join("examples", name)], cwd=ROOT,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout


def test_planar3_package_example():
    out = _run("planar3_package.py")
    assert "D is (3, 3), Y is (3, 30), batched tau (1000, 3)" in out
    assert "theta_hat (6, 30), p_hat (6,)" in out


def test_symbolic_model_example():
    out = _run("symbolic_model.py")
    assert out.startswith("planar3: 3 joints, 30 parameters, 9 base parameters")
    assert "D (3, 3), C (3, 3), g (3, 1), Y (3, 30)" in out


@pytest.mark.skipif(not any(os.access(os.path.join(d, c), os.X_OK)
                            for d in os.environ.get("PATH", "").split(os.pathsep)
                            for c in ("cc", "gcc")), reason="no C compiler")
def test_cooperative_controller_example():
    out = _run("cooperative_controller.py")
    assert "42 failure patterns, theta_hat (6, 42, 14)" in out
    assert "u = [" in out
