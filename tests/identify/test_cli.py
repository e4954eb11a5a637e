"""``python -m identify``: the commands at work, and every input error as one paragraph with
exit status 2, no traceback and earlier output untouched."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from identify.cli import main

from .plant import measurements, package, write

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture(scope="module")
def planar3_dir(generated_package):
    return str(generated_package("planar3"))


@pytest.fixture(scope="module")
def good_csv(generated_package, tmp_path_factory):
    meas = measurements(package(generated_package, "planar3"), seconds=10.0, rate=500.0,
                        noise=0.01, counts=2.0 ** 20, positions_only=True)
    path = tmp_path_factory.mktemp("data") / "measured.csv"
    write(path, meas)
    return path, meas


def _csv(path, header, rows):
    path.write_text(",".join(header) + "\n" + "\n".join(",".join(map(str, r)) for r in rows)
                    + "\n")
    return str(path)


def _assert_one_paragraph(capsys, code, *words):
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert err.startswith("error: ") and "\n\n" not in err and "Traceback" not in err
    for w in words:
        assert w in err, err
    return err


def test_fit_and_validate_write_and_print(planar3_dir, good_csv, tmp_path, capsys):
    path, meas = good_csv
    out = tmp_path / "out"
    assert main(["fit", planar3_dir, str(path), "--out", str(out), "--no-progress"]) == 0
    rec = json.loads((out / "identified.json").read_text())
    for key in ("robot", "param_names", "theta", "base_param_names", "theta_base",
                "theta_base_std", "residual_rms", "condition_number", "samples"):
        assert key in rec
    assert rec["filter"]["cutoff"] == pytest.approx(25.0) and len(rec["residual_rms"]) == 3
    assert "| base parameter |" in (out / "report.md").read_text()
    assert (out / "torques.png").is_file() and (out / "residuals.png").is_file()
    capsys.readouterr()
    assert main(["validate", planar3_dir, str(out / "identified.json"), str(path)]) == 0
    rows = [ln.split() for ln in capsys.readouterr().out.splitlines()[2:]]
    ratio = np.array([float(r[3]) for r in rows])
    assert ratio.shape == (3,) and np.all(ratio < 0.05)


def test_design_writes_its_files(planar3_dir, tmp_path, capsys):
    out = tmp_path / "exc"
    assert main(["design", planar3_dir, "--out", str(out), "--max-iter", "10",
                 "--harmonics", "3", "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "condition number" in text and "random Fourier trajectory" in text
    assert "default limits" in text
    assert {p.name for p in out.iterdir()} == {"excitation.csv", "excitation.json",
                                               "excitation.png"}


@pytest.mark.parametrize("case", ["missing", "joints", "nan", "time", "few"])
def test_bad_data_files(case, planar3_dir, good_csv, tmp_path, capsys):
    _, meas = good_csv
    rows = np.column_stack([meas.t, meas.q, meas.tau])[:400].tolist()
    header = ["t", "q1", "q2", "q3", "tau1", "tau2", "tau3"]
    if case == "missing":
        header, rows = header[:-1], [r[:-1] for r in rows]
        words = ("tau3", "needs columns tau1..tau3")
    elif case == "joints":
        header, rows = header[:4] + ["q4"] + header[4:], [r[:4] + [0.0] + r[4:] for r in rows]
        words = ("q4", "has 3 joints")
    elif case == "nan":
        rows[17][2] = "nan"
        words = ("q2", "row 18", "NaN")
    elif case == "time":
        rows[30][0] = rows[28][0]
        words = ("'t'", "does not increase at row 31")
    else:
        rows = rows[:4]
        words = ("4 samples", "too few")
    data = _csv(tmp_path / f"{case}.csv", header, rows)
    out = tmp_path / "out"
    out.mkdir()
    (out / "identified.json").write_text("earlier result")
    code = main(["fit", planar3_dir, data, "--out", str(out), "--no-progress"])
    _assert_one_paragraph(capsys, code, data, *words)
    assert (out / "identified.json").read_text() == "earlier result"
    assert [p.name for p in out.iterdir()] == ["identified.json"]
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".out")] == []


def test_positions_outside_the_joint_limits(generated_package, tmp_path, capsys):
    pkg_dir = str(generated_package("puma560"))
    t = np.arange(200) / 100.0
    q = np.zeros((200, 6))
    q[50:60, 1] = 4.0                        # joint 2's range ends at 225°
    data = _csv(tmp_path / "outside.csv", ["t"] + [f"q{i}" for i in range(1, 7)]
                + [f"tau{i}" for i in range(1, 7)], np.column_stack([t, q, q]).tolist())
    code = main(["fit", pkg_dir, data, "--no-progress", "--out", str(tmp_path / "o")])
    _assert_one_paragraph(capsys, code, "q2", "row 51", "outside", "range")


def test_unknown_robot_and_bad_record(planar3_dir, good_csv, tmp_path, capsys):
    path, _ = good_csv
    code = main(["fit", "no_such_robot", str(path), "--no-progress"])
    _assert_one_paragraph(capsys, code, "no_such_robot")
    bad = tmp_path / "identified.json"
    bad.write_text(json.dumps({"robot": "planar3"}))
    code = main(["validate", planar3_dir, str(bad), str(path)])
    _assert_one_paragraph(capsys, code, str(bad), "theta")


def test_the_command_line_prints_no_traceback(planar3_dir, tmp_path):
    data = _csv(tmp_path / "short.csv", ["t", "q1", "q2", "q3", "tau1", "tau2"], [[0] * 6])
    proc = subprocess.run([sys.executable, "-m", "identify", "fit", planar3_dir, data],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    assert proc.stderr.startswith("error: ") and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_the_readme_chain_with_the_measurement_example(planar3_dir, tmp_path):
    """design, examples/identify_measure.py, fit, then validate on a second design, as the
    README runs them."""
    out = tmp_path / "run"
    py = [sys.executable]

    def run(*args):
        proc = subprocess.run(py + list(args), cwd=ROOT, capture_output=True, text=True,
                              timeout=300)
        assert proc.returncode == 0, proc.stderr[-2000:]
        return proc.stdout

    run("-m", "identify", "design", "planar3", "--out", str(out), "--max-iter", "15",
        "--no-progress")
    assert "wrote" in run("examples/identify_measure.py", "planar3",
                          str(out / "excitation.json"), "--periods", "1", "--rate", "500")
    run("-m", "identify", "fit", "planar3", str(out / "measured.csv"), "--out", str(out),
        "--no-progress")
    # validated on a second trajectory the fit has not seen
    check = tmp_path / "check"
    run("-m", "identify", "design", "planar3", "--seed", "1", "--out", str(check),
        "--max-iter", "15", "--no-progress")
    run("examples/identify_measure.py", "planar3", str(check / "excitation.json"),
        "--periods", "1", "--rate", "500", "--seed", "2")
    text = run("-m", "identify", "validate", "planar3", str(out / "identified.json"),
               str(check / "measured.csv"))
    ratios = [float(line.split()[3]) for line in text.splitlines()[2:]]
    assert len(ratios) == 3 and max(ratios) < 0.05


def test_a_failure_while_writing_leaves_earlier_output(planar3_dir, good_csv, tmp_path,
                                                       monkeypatch, capsys):
    from identify import report
    from identify.errors import IdentifyError

    path, _ = good_csv
    out = tmp_path / "out"
    out.mkdir()
    (out / "identified.json").write_text("earlier result")
    original = report.write_identification

    def failing(tmp, ident, tau):
        original(tmp, ident, tau)                 # every file written, then a failure
        raise IdentifyError(str(tmp), "", "disk full")
    monkeypatch.setattr(report, "write_identification", failing)
    code = main(["fit", planar3_dir, str(path), "--out", str(out), "--no-progress"])
    _assert_one_paragraph(capsys, code, "disk full")
    assert (out / "identified.json").read_text() == "earlier result"
    assert [p.name for p in out.iterdir()] == ["identified.json"]
    assert [p.name for p in tmp_path.iterdir()] == ["out"]
