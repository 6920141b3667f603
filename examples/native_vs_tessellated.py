"""Compare a spacecraft's curved surfaces in their native geometry with the same surfaces as triangle meshes.

    python examples/native_vs_tessellated.py

The bundled probe (a capped cylinder, a paraboloid dish, a cone and a sphere) is traced natively and with every
component tessellated into N segments around (`tessellate: N` in the spacecraft file), for a few Sun directions. The
table shows how the tessellated force approaches the native one as N grows: a faceted dish or cylinder reflects light
in the wrong directions, which is why pixsrp intersects the true surfaces.
"""

import os
from pathlib import Path

import numpy as np

import pixsrp

quick = os.environ.get("PIXSRP_EXAMPLE_QUICK") == "1"
path = Path(__file__).resolve().parent.parent / "models" / "probe_curved.yaml"
text = path.read_text()
pitch = "4cm" if quick else "5mm"
suns = [(0, 0, 1), (1, 0, 1), (1, 1, 0.2), (0.3, -1, -0.5)]


def tessellated(n):
    """The same file with `tessellate: n` in every component (the key sits beside `name:`)."""
    lines = []
    for line in text.splitlines():
        lines.append(line)
        if line.startswith("  - name:"):
            lines.append(f"    tessellate: {n}")
    return "\n".join(lines) + "\n"


native = pixsrp.Model(path)
reference = [native.force(sun=s, pitch=pitch).force_N for s in suns]
print(f"{native.name}, pitch {pitch}: |F_tessellated - F_native| / |F_native|")
print("     N  " + "  ".join(f"sun {np.round(s, 1)}" for s in suns))
for n in (8, 32) if quick else (8, 16, 32, 64, 128, 256):
    model = pixsrp.Model.from_yaml(tessellated(n), name=f"{path.name} (tessellate {n})", base_dir=str(path.parent))
    errors = [np.linalg.norm(model.force(sun=s, pitch=pitch).force_N - f) / np.linalg.norm(f) for s, f in zip(suns, reference)]
    print(f"{n:6d}  " + "  ".join(f"{e:15.2e}" for e in errors))
