"""Compute the lat/lon SRP grid of the bundled GNSS box-wing, write it for GMAT/STK and as CSV, and plot it.

    python examples/grid_and_plot.py [OUTPUT_DIR]

Writes gnss_grid.csv, gnss_grid.spo (SPAD, for GMAT's SPADFileReader and STK) and gnss_grid.png (|a|, a_x, a_y,
a_z in nm/s^2 over Sun longitude and latitude in the body frame). PIXSRP_EXAMPLE_QUICK=1 makes it coarse and fast.
"""

import os
import sys
import time
from pathlib import Path

import pixsrp
from pixsrp.plot import plot_grid

quick = os.environ.get("PIXSRP_EXAMPLE_QUICK") == "1"
out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
models = Path(__file__).resolve().parent.parent / "models"

model = pixsrp.Model(models / "gnss_boxwing.yaml")
start = time.perf_counter()
grid = model.grid(step_deg=30 if quick else 5, pitch="5cm" if quick else "1cm")
print(f"{model.name}: {len(grid)} directions in {time.perf_counter() - start:.1f} s")

grid.write(out / "gnss_grid.csv")
grid.write(out / "gnss_grid.spo", format="spad", system_name=model.name)
fig, meshes = plot_grid(grid)
fig.savefig(out / "gnss_grid.png")
low, high = meshes["norm"].norm.vmin, meshes["norm"].norm.vmax
print(f"|a| from {low:.1f} to {high:.1f} nm/s^2; wrote gnss_grid.csv, gnss_grid.spo, gnss_grid.png in {out}")
