"""The examples run as written: examples/paper.ipynb (executed with nbclient, as Jupyter would,
from the examples folder) and examples/robots.py, so that neither can rot."""
import os
import subprocess
import sys

import nbformat
from nbclient import NotebookClient

from conftest import ROOT

EXAMPLES = ROOT / "examples"


def test_the_paper_notebook_runs_and_draws_its_figures():
    notebook = nbformat.read(EXAMPLES / "paper.ipynb", as_version=4)
    # The kernel inherits PYTHONPATH (the build's package) and runs in examples/.
    NotebookClient(notebook, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(EXAMPLES)}}).execute()
    outputs = [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(images) >= 6  # three paper figures, simplex, lambda, validation
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert "slope" in text and "fig3: time-average share in transit" in text


def test_the_robots_example_writes_its_figures(tmp_path):
    done = subprocess.run([sys.executable, str(EXAMPLES / "robots.py"), str(tmp_path)],
                          capture_output=True, text=True, env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    for name in ("trajectory.png", "lambda_sweep.png"):
        assert (tmp_path / name).read_bytes()[:4] == b"\x89PNG", name
    assert "rate.lambda" in done.stdout and "equilibrium task shares" in done.stdout


def python_block(markdown, heading):
    """The first ```python block after `heading` in a markdown file."""
    text = markdown.split(heading, 1)[1]
    return text.split("```python\n", 1)[1].split("```", 1)[0]


def test_the_readme_python_example_runs_as_written(tmp_path):
    (tmp_path / "tools").symlink_to(ROOT / "tools")  # its paths are the repository's
    code = python_block((ROOT / "README.md").read_text(), "## Python")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True,
                          text=True, env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "fig1.png").read_bytes()[:4] == b"\x89PNG"


def test_the_one_line_check_prints_the_final_state_of_popsim_meanfield(cli, tmp_path):
    code = ("import popsim; r = popsim.meanfield(popsim.Scenario.from_file("
            "'tools/scenarios/paper/fig1.toml')); print(r.x[-1])")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                          text=True, env=os.environ.copy(), check=True)
    cli("meanfield", ROOT / "tools/scenarios/paper/fig1.toml", "--out", tmp_path)
    last = (tmp_path / "trajectory.csv").read_text().splitlines()[-1].split(",")
    printed = [float(v) for v in done.stdout.strip("[] \n").split()]
    assert printed == [round(float(v), 8) for v in last[1:4]]  # numpy prints 8 digits
