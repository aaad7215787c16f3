"""``python -m alica check`` and ``show`` on the plan file example of docs/alica.md."""

from __future__ import annotations

import json
import os
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from alica import load_program, save_program
from alica.cli import PLOT_HINT, main
from alica.library import StubLibrary
from alica_programs import doc_block, soccer_program

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
VALID = "valid: master plan 'Rescue', 3 plans, 1 plan type, 3 behaviours, 4 tasks, 2 roles"


@pytest.fixture
def rescue(tmp_path: Path) -> Path:
    path = tmp_path / "rescue.json"
    path.write_text(doc_block("json"))
    return path


@pytest.fixture
def broken(tmp_path: Path) -> Path:
    """The example with a transition to an unknown state and an entry point with min > max."""
    data = json.loads(doc_block("json"))
    stretcher = next(p for p in data["plans"] if p["name"] == "Stretcher")
    stretcher["transitions"][0]["target"] = "Nowhere"
    stretcher["entry_points"][1]["min"] = 5
    path = tmp_path / "broken.json"
    path.write_text(json.dumps(data))
    return path


@pytest.fixture
def code(tmp_path: Path, monkeypatch) -> str:
    """An importable module ``rescue_code`` holding libraries for the example."""
    (tmp_path / "rescue_code.py").write_text(
        "from alica_programs import rescue_library\n"
        "lib = rescue_library()\n"
        "without_dropped = rescue_library(leave_out='dropped')\n"
        "not_a_library = 3\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    return "rescue_code"


def test_check_a_valid_file_without_its_code(rescue: Path, capsys) -> None:
    assert main(["check", str(rescue)]) == 0
    out, err = capsys.readouterr()
    assert out.splitlines() == [f"{rescue}: {VALID}; code names not checked (no --library)"]
    assert err == ""


def test_check_with_a_library_resolves_the_code_names(rescue: Path, code: str, capsys) -> None:
    assert main(["check", str(rescue), "--library", f"{code}:lib"]) == 0
    assert capsys.readouterr().out.splitlines() == [f"{rescue}: {VALID}; code names resolved in {code}:lib"]
    assert main(["check", str(rescue), "--library", f"{code}:without_dropped"]) == 1
    out, err = capsys.readouterr()
    assert out.splitlines() == [f"{rescue}: plan 'Stretcher' / transition 'drop': condition.check: unknown "
                                f"check 'dropped' (library has: child_done, holding, ready, stretcher_seen)"]
    assert err.splitlines() == [f"{rescue}: 1 problem"]


def test_check_prints_each_problem_in_one_line_and_fails(broken: Path, capsys) -> None:
    assert main(["check", str(broken)]) == 1
    out, err = capsys.readouterr()
    assert out.splitlines() == [
        f"{broken}: plan 'Stretcher' / entry point 'right': max: must be at least max(min, 1) = 5, got 2",
        f"{broken}: plan 'Stretcher' / transition 'liftL': target: unknown state 'Nowhere'"]
    assert err.splitlines() == [f"{broken}: 2 problems"]


@pytest.mark.parametrize("spec, says", [
    ("no_such_module:lib", "cannot import 'no_such_module'"),
    ("rescue_code", "expected module:attribute"),
    ("rescue_code:missing", "module 'rescue_code' has no attribute 'missing'"),
    ("rescue_code:not_a_library", "rescue_code.not_a_library is int, not an alica.Library"),
])
def test_a_library_that_is_not_one_is_a_usage_error(rescue: Path, code: str, spec: str, says: str,
                                                    capsys) -> None:
    assert main(["check", str(rescue), "--library", spec]) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.splitlines()) == 1 and says in err


def test_python_dash_m_alica_runs_the_command_line(rescue: Path, broken: Path) -> None:
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[2]))
    ok = subprocess.run([sys.executable, "-m", "alica", "check", str(rescue)], capture_output=True,
                        text=True, env=env, timeout=60)
    bad = subprocess.run([sys.executable, "-m", "alica", "check", str(broken)], capture_output=True,
                         text=True, env=env, timeout=60)
    assert (ok.returncode, bad.returncode) == (0, 1)
    assert VALID in ok.stdout and len(bad.stdout.splitlines()) == 2


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_show_writes_a_png_as_large_as_the_figure_of_its_plans(rescue: Path, tmp_path: Path, capsys) -> None:
    from alica.plan_drawing import draw_program

    soccer, lib = soccer_program()
    two_plans = tmp_path / "soccer.json"
    save_program(soccer, two_plans, lib)
    sizes = {}
    for plan in (rescue, two_plans):
        out = tmp_path / f"{plan.stem}.png"
        assert main(["show", str(plan), "--out", str(out)]) == 0
        figure = draw_program(load_program(plan, StubLibrary()))
        width, height = (round(v * figure.dpi) for v in figure.get_size_inches())
        assert png_size(out) == (width, height)
        assert out.stat().st_size > 20_000          # drawn, not blank
        assert capsys.readouterr().out.splitlines() == [f"{out}: {len(figure.axes)} plans drawn, "
                                                        f"{width}x{height} pixels"]
        sizes[plan.stem] = (width, height)
    assert sizes["rescue"][1] > sizes["soccer"][1]    # three plans take two rows, two plans one


def test_show_reports_the_problems_of_an_invalid_file(broken: Path, tmp_path: Path, capsys) -> None:
    out = tmp_path / "broken.png"
    assert main(["show", str(broken), "--out", str(out)]) == 1
    assert len(capsys.readouterr().out.splitlines()) == 2 and not out.exists()


def test_show_without_matplotlib_says_how_to_install_it(rescue: Path, tmp_path: Path, monkeypatch,
                                                        capsys) -> None:
    for name in ["matplotlib"] + [m for m in sys.modules if m.startswith("matplotlib.")]:
        monkeypatch.setitem(sys.modules, name, None)               # as if it were not installed
    monkeypatch.delitem(sys.modules, "alica.plan_drawing", raising=False)
    out = tmp_path / "rescue.png"
    assert main(["show", str(rescue), "--out", str(out)]) == 1
    captured = capsys.readouterr()
    assert captured.err.splitlines() == [PLOT_HINT] and "pip install '.[plot]'" in PLOT_HINT
    assert captured.out == "" and not out.exists()
