"""examples/tutorial.ipynb runs headless from top to bottom (nbclient, the python3 kernel of
ipykernel), so it never rots. ~20 s.

In a Jupyter kernel tqdm.auto draws the progress bar as an ipywidgets widget (python3-ipywidgets,
scripts/install-deps.sh); without ipywidgets it prints "IProgress not found" and some twenty lines
of text bar instead. The tutorial's runs go to a temporary directory that its last cell removes:
with TMPDIR pointing to an empty directory, that directory is empty again afterwards.
"""
from pathlib import Path

import nbformat
from nbclient import NotebookClient

NOTEBOOK = Path(__file__).resolve().parents[2] / "examples" / "tutorial.ipynb"
WIDGET = "application/vnd.jupyter.widget-view+json"


def test_tutorial_runs(tmp_path, monkeypatch):
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    monkeypatch.setenv("TMPDIR", str(tmp))  # the kernel's tempfile.gettempdir()
    nb = nbformat.read(NOTEBOOK, as_version=4)
    client = NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}})
    # Debian 12's nbclient 0.7.2 reads data["state"] of every widget's comm_open to find Output
    # widgets, which ipywidgets 6 (Debian 12's) sends in a later update: KeyError. The tutorial
    # has no Output widget, so that hook is not needed; the widget itself is still displayed.
    client.comm_open_handlers = {}
    client.execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    text = "".join(o.get("text", "") for o in outputs)
    assert "a2 = " in text and " ± " in text and "refused: system.restitution" in text
    # the progress bar is a widget, not a warning and text
    assert any(WIDGET in o.get("data", {}) for o in outputs)
    assert "IProgress not found" not in text
    assert not list(tmp.iterdir()), f"left behind: {list(tmp.iterdir())}"
