"""examples/lighting.ipynb, executed by nbclient on a real Jupyter kernel: this environment's own
python (a kernelspec written for the test, so no other installed kernel is picked up)."""
import base64
import io
import json
import os
import sys

import nbformat
import numpy as np
import pytest
from PIL import Image
from jupyter_client.kernelspec import KernelSpecManager
from jupyter_client.manager import KernelManager
from nbclient import NotebookClient

EXAMPLES = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "examples")
WIDGET = "application/vnd.jupyter.widget-view+json"


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    spec_dir = tmp_path_factory.mktemp("kernels") / "softgl-test-python"
    spec_dir.mkdir()
    (spec_dir / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "softgl tests", "language": "python"}))
    nb = nbformat.read(os.path.join(EXAMPLES, "lighting.ipynb"), as_version=4)
    nbformat.validate(nb)
    # one cell more, which reports the kernel's interpreter
    nb.cells.append(nbformat.v4.new_code_cell("import sys; print(sys.executable); print(sys.prefix)"))
    km = KernelManager(kernel_name="softgl-test-python",
                       kernel_spec_manager=KernelSpecManager(kernel_dirs=[str(spec_dir.parent)]))
    client = NotebookClient(nb, km=km, timeout=600, allow_errors=False,
                            resources={"metadata": {"path": EXAMPLES}})
    try:
        client.execute()                       # raises CellExecutionError on any cell's error
    finally:
        if km.has_kernel:
            km.shutdown_kernel(now=True)
    return nb


def outputs(cell, kind):
    return [o for o in cell.get("outputs", []) if kind in o.get("data", {})]


def test_the_notebook_runs_on_this_venvs_python(executed):
    last = executed.cells[-1]
    printed = "".join(o.get("text", "") for o in last.outputs if o.output_type == "stream")
    assert printed.split() == [sys.executable, sys.prefix]


def test_every_cell_ran_without_error_and_the_pictures_are_there(executed):
    code = [c for c in executed.cells if c.cell_type == "code"][:-1]
    assert all(c.execution_count for c in code)
    for c in code:
        assert not [o for o in c.outputs if o.output_type == "error"], c.source[:60]
        assert not [o for o in c.outputs if o.get("name") == "stderr" and
                    ("Warning" in o.get("text", "") or "Traceback" in o.get("text", ""))], \
            c.source[:60]
    pictures = [c for c in code if outputs(c, "image/png")]
    # projections, terms, shading, highlights, shadows, the lab's render, meshes, the batch
    assert len(pictures) == 8, [c.source[:40] for c in pictures]
    for c in pictures:
        png = base64.b64decode(outputs(c, "image/png")[0]["data"]["image/png"])
        pixels = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).reshape(-1, 3)
        assert len(np.unique(pixels, axis=0)) > 20, c.source[:60]    # a scene, not blank


def test_the_lab_is_a_live_widget_and_code_moves_its_controls(executed):
    lab_cell = next(c for c in executed.cells if c.cell_type == "code" and "Lab()" in c.source)
    assert outputs(lab_cell, WIDGET)
    moved = next(c for c in executed.cells if c.cell_type == "code" and "lab.controls" in c.source)
    status = "".join(o.get("text", "") for o in moved.outputs if o.output_type == "stream")
    assert status.startswith("redraw ") and "640x360" in status
    assert executed.metadata.get("widgets")           # the widget state was saved with it
