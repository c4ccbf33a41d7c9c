// Quarter of the hollow soil cylinder (x, y >= 0, r0 <= r <= outer radius,
// -depth <= z <= 0) for 3D cross-checks: the graded quadrilateral section of
// soil_axisymmetric.geo revolved about the axis in layers into hexahedra, as
// geometry/soil_mesh.cc does with the gmsh API.
//   gmsh soil_quarter_cylinder.geo -3 -setnumber size_far 0.05
// Units: m. In this file the axis is y (the section is drawn in the x-y
// plane); the API version permutes coordinates so that the axis is z.
// Physical surface ids are the boundary ids of geometry/soil_mesh.h.
section_for_revolution = 1;
Include "soil_axisymmetric.geo";
layers = Ceil(0.5 * Pi * outer_radius / size_far);
If (layers < 2)
  layers = 2;
EndIf
swept[] = Extrude {{0, 1, 0}, {0, 0, 0}, -Pi / 2} { Surface{1}; Layers{layers}; Recombine; };
// swept[]: turned section, volume, then one surface per curve 1..4.
Physical Surface("bottom", 3) = {swept[2]};
Physical Surface("outer_side", 4) = {swept[3]};
Physical Surface("top_surface", 2) = {swept[4]};
Physical Surface("axis_or_guide_rod", 1) = {swept[5]};
Physical Surface("symmetry_plane_section", 5) = {1};
Physical Surface("symmetry_plane_turned", 6) = {swept[0]};
Physical Volume("soil", 1) = {swept[1]};
