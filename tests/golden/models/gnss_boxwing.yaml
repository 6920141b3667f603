# A GNSS-class box-wing spacecraft, loosely GPS IIR-like: a box bus, an Earth-facing antenna
# panel carrying a cylindrical L-band antenna array, and two sun-tracking solar wings on the +Y
# and -Y yokes. Body frame as in Ziebart 2004:
# +Z to the Earth (antenna boresight), +Y along the solar-array axis, X completing the set.
name: GNSS box-wing (GPS IIR-like)
units: m
mass: 1080.0
center_of_mass: [0.0, 0.0, 0.0]
materials:
  mli:     {specular: 0.0, diffuse: 0.06}                 # black Kapton MLI blanket
  radiator: {specular: 0.60, diffuse: 0.20}               # OSR radiator panels
  antenna: {reflectivity: 0.20, specularity: 0.0}
  cells:   {reflectivity: 0.28, specularity: 0.85}        # solar cells (front of the wings)
  wing_back: {specular: 0.0, diffuse: 0.10}               # back of the wings
components:
  - name: bus
    box: {center: [0, 0, 0], size: [1.9, 1.7, 2.0]}
    material: mli
  - name: radiator_px
    polygon: [[0.951, -0.7, -0.8], [0.951, 0.7, -0.8], [0.951, 0.7, 0.8], [0.951, -0.7, 0.8]]
    material: radiator
  - name: radiator_mx
    polygon: [[-0.951, -0.7, -0.8], [-0.951, -0.7, 0.8], [-0.951, 0.7, 0.8], [-0.951, 0.7, -0.8]]
    material: radiator
  - name: earth_panel
    box: {center: [0, 0, 1.05], size: [1.4, 1.2, 0.1]}
    material: antenna
  - name: lband_antenna
    cylinder: {base: [0, 0, 1.1], top: [0, 0, 1.35], radius: 0.45, facing: outward, caps: true}
    material: antenna
  - name: wing_py
    polygon: [[0, 1.5, -1.0], [0, 5.3, -1.0], [0, 5.3, 1.0], [0, 1.5, 1.0]]   # front +X at angle 0
    material: cells
    back_material: wing_back
  - name: wing_my
    polygon: [[0, -1.5, -1.0], [0, -1.5, 1.0], [0, -5.3, 1.0], [0, -5.3, -1.0]]
    material: cells
    back_material: wing_back
articulations:
  - name: solar_arrays
    components: [wing_py, wing_my]
    axis: [0, 1, 0]
    pivot: [0, 0, 0]
    normal: [1, 0, 0]
    mode: sun_tracking
