// Axisymmetric soil container (r, z): the rectangle [r0, outer radius] x
// [-depth, 0] meshed with recombined quadrilaterals, fine in the zone
// {r <= r0 + fine width, z >= -fine depth} around the penetrator's path and
// coarse far away, as geometry/soil_mesh.cc does with the gmsh API.
//   gmsh soil_axisymmetric.geo -2 -setnumber size_near 0.004
// Units: m. r along x, z along y (surface at 0). Physical curve ids are the
// boundary ids of geometry/soil_mesh.h.
DefineConstant[
  r0 = {0.002, Name "Guide-rod radius (m)"},
  outer_radius = {0.3, Name "Outer radius (m)"},
  depth = {0.6, Name "Depth (m)"},
  size_near = {0.002, Name "Size near the axis (m)"},
  size_far = {0.03, Name "Size far away (m)"},
  fine_width = {0.03, Name "Fine zone width (m)"},
  fine_depth = {0.2, Name "Fine zone depth (m)"},
  grading = {0.1, Name "Grading length (m)"}
];
Point(1) = {r0, -depth, 0, size_far};
Point(2) = {outer_radius, -depth, 0, size_far};
Point(3) = {outer_radius, 0, 0, size_far};
Point(4) = {r0, 0, 0, size_far};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
// soil_quarter_cylinder.geo includes this file and defines its own groups.
If (!Exists(section_for_revolution))
  Physical Curve("axis_or_guide_rod", 1) = {4};
  Physical Curve("top_surface", 2) = {3};
  Physical Curve("bottom", 3) = {1};
  Physical Curve("outer_side", 4) = {2};
  Physical Surface("soil", 1) = {1};
EndIf

extent = 10 * (outer_radius + depth);
// The axisymmetric mesh is recombined at twice the sizes and subdivided once
// (all quadrilaterals, as the API version does for arbitrary outlines); the
// quarter cylinder revolves the recombined section as it is.
size_factor = 2;
If (Exists(section_for_revolution))
  size_factor = 1;
EndIf
Field[1] = Box;
Field[1].VIn = size_factor * size_near;
Field[1].VOut = size_factor * size_far;
Field[1].XMin = -extent;
Field[1].XMax = r0 + fine_width;
Field[1].YMin = -fine_depth;
Field[1].YMax = extent;
Field[1].ZMin = -extent;
Field[1].ZMax = extent;
Field[1].Thickness = grading;
Background Field = 1;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
// Frontal-Delaunay + blossom recombination: gmsh 4.8.4 crashes with the
// quad-specific algorithm 8 on this rectangle.
Mesh.Algorithm = 6;
Mesh.RecombinationAlgorithm = 1;
Recombine Surface{1};
If (size_factor == 2)
  Mesh.SubdivisionAlgorithm = 1;
EndIf
