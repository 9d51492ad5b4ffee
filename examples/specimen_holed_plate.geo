// A specimen with curved boundaries and an opening (the paper's section 2.1): a 0.40 x 0.20 x 0.10 m
// block along the loading axis x with a cylindrical hole of diameter 0.06 m through it along z.
// Use it from a case file as
//   specimen: {shape: mesh, file: specimen_holed_plate.geo, tets_per_width: 4}
// Coordinates are in metres. cdem sets the mesh size itself (tets_per_width across the smallest
// extent of the bounding box, here 0.10 m, or element_size): sizes given here would be overridden.
SetFactory("OpenCASCADE");

Box(1) = {0, 0, 0, 0.40, 0.20, 0.10};                  // x, y, z of a corner; lengths along x, y, z
Cylinder(2) = {0.20, 0.10, 0, 0, 0, 0.10, 0.03};       // centre of the base; axis vector; radius
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
