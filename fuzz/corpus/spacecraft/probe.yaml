# A deep-space probe in the native curved primitives of SPEC 2 (Ziebart 2004, "Speed Optimization
# and Dealing with Geometric Primitives"): a capped cylindrical bus, a high-gain dish facing +Z,
# a conical engine nozzle below, and a sphere at the end of a magnetometer boom.
# Dimensions and optics are representative, not those of a particular mission.
name: Curved-primitive probe
units: m
mass: 620.0
center_of_mass: [0.0, 0.0, 0.0]
materials:
  mli:      {specular: 0.02, diffuse: 0.10}       # black-ish multi-layer insulation
  dish_paint: {reflectivity: 0.80, specularity: 0.05}  # white thermal paint on the reflector
  dish_back:  {specular: 0.30, diffuse: 0.20}
  niobium:  {reflectivity: 0.55, specularity: 0.70}
  boom_tip: {specular: 0.40, diffuse: 0.30}
components:
  - name: bus
    cylinder: {base: [0, 0, -0.8], top: [0, 0, 0.8], radius: 0.9, facing: outward, caps: true}
    material: mli
  - name: hga
    paraboloid: {rim_center: [0, 0, 1.35], vertex: [0, 0, 0.95], radius: 1.2, facing: inward}
    material: dish_paint
    back_material: dish_back
  - name: nozzle
    cone: {base: [0, 0, -1.5], apex: [0, 0, -0.8], radius: 0.35, facing: outward}
    material: niobium
    back_material: mli
  - name: magnetometer
    sphere: {center: [0, 3.0, 0], radius: 0.12}
    material: boom_tip
