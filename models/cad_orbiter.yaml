# A CAD-like science orbiter: every part a smooth-shaded triangle mesh as a CAD package exports it
# (OBJ with per-vertex normals, read through assimp), 6 376 triangles in all, written by
# models/cad_orbiter/make_orbiter.py (run it there to write them again). A cylindrical bus, a
# high-gain dish on three struts, an engine nozzle, a magnetometer boom with its sensor, and a
# fixed two-panel solar array on +Y with its cells facing +X. Dimensions and optics are
# representative, not those of a particular mission. Its curved parts are smooth surfaces to
# pixsrp (creases under smooth_angle_deg, 30 deg by default: docs/geometry.md), its box edges
# and part rims are sharp.
name: CAD-like orbiter (smooth-shaded meshes)
units: m
mass: 850.0
center_of_mass: [0.0, 0.3, 0.0]
materials:
  mli:        {specular: 0.0, diffuse: 0.06}
  white:      {specular: 0.05, diffuse: 0.75}
  dish_back:  {specular: 0.30, diffuse: 0.20}
  cfrp:       {specular: 0.10, diffuse: 0.10}
  niobium:    {reflectivity: 0.55, specularity: 0.70}
  cells:      {reflectivity: 0.28, specularity: 0.85}
  panel_back: {specular: 0.0, diffuse: 0.10}
components:
  - name: bus
    mesh: {file: cad_orbiter/bus.obj}
    material: mli
  - name: hga
    mesh: {file: cad_orbiter/hga.obj}
    material: white
    back_material: dish_back
  - name: struts
    mesh: {file: cad_orbiter/struts.obj}
    material: cfrp
  - name: nozzle
    mesh: {file: cad_orbiter/nozzle.obj}
    material: niobium
    back_material: mli
  - name: boom
    mesh: {file: cad_orbiter/boom.obj}
    material: cfrp
  - name: magnetometer
    mesh: {file: cad_orbiter/magnetometer.obj}
    material: white
  - name: array
    mesh: {file: cad_orbiter/array.obj}
    materials_by_name: {Cells: cells, PanelBack: panel_back, CFRP: cfrp}
