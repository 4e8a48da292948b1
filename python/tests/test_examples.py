"""examples/python/ run, shortened, and do what they say."""
import os
import subprocess
import sys

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python")


def example(name, *args):
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *map(str, args)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_compare_plot(tmp_path):
    out = tmp_path / "c.png"
    text = example("compare_plot.py", "--duration", "0.3", "--out", out)
    with open(out, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert "rfpt-maidcr" in text


def test_python_controller_gives_cts_numbers():
    text = example("python_controller.py", "--duration", "0.3")
    last = text.strip().splitlines()[-1]
    assert last.startswith("py-ct vs ct: rms_e relative difference")
    assert float(last.split()[-1]) <= 1e-12
