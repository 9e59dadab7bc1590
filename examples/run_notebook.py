"""Execute a notebook top to bottom in a fresh kernel (nbclient) and fail on the first error:
what CI does with examples/ahc_notebook.ipynb so that the example cannot rot.

Usage: python examples/run_notebook.py NOTEBOOK [TIMEOUT_S]
"""

import pathlib
import sys
import time

import nbclient
import nbformat


def main() -> int:
    path = pathlib.Path(sys.argv[1])
    timeout = int(sys.argv[2]) if len(sys.argv) > 2 else 600
    notebook = nbformat.read(path, as_version=4)
    start = time.monotonic()
    nbclient.NotebookClient(notebook, timeout=timeout, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}).execute()
    cells = sum(1 for c in notebook.cells if c.cell_type == "code")
    print(f"{path}: {cells} code cells executed in {time.monotonic() - start:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
