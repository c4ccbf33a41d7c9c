// Surface of revolution of the penetrator (concave-arc nose + cylindrical
// shell + flat top), the 3D counterpart of penetrator_meridian.geo.
// Same shape as geometry/penetrator_surface_mesh.cc builds with the gmsh API.
//   gmsh penetrator_surface.geo -2 -setnumber psi 3 -setnumber h 0.002
// Units: m. Tip at the origin, axis along z.
DefineConstant[
  R = {0.0175, Name "Shell radius R (m)"},
  psi = {2, Name "Caliber radius head psi (-), >= 0.5"},
  total_length = {0.325, Name "Total length (m)"},
  h = {0.002, Name "Mesh size (m)"}
];
If (psi < 0.5)
  Error("psi = %g is outside the allowed range [0.5, inf)", psi);
  Abort;
EndIf
S = 2 * psi * R;
l = R * Sqrt(4 * psi - 1);
top = total_length;

Point(1) = {0, 0, 0, h};
Point(2) = {S, 0, 0, h};
Point(3) = {R, 0, l, h};
Point(4) = {R, 0, top, h};
Point(5) = {0, 0, top, h};
Circle(1) = {1, 2, 3};
Line(2) = {3, 4};
Line(3) = {4, 5};

// The built-in kernel revolves by less than pi at a time: four quarter turns.
// Extrude returns the turned curve first and the swept surface second.
meridian[] = {1, 2, 3};
For quarter In {1 : 4}
  For c In {0 : 2}
    turned[] = Extrude {{0, 0, 1}, {0, 0, 0}, Pi / 2} { Curve{meridian[c]}; };
    meridian[c] = turned[0];
    part_surfaces~{c}[] += {turned[1]};
  EndFor
EndFor
Coherence;
Physical Surface("nose", 1) = {part_surfaces~{0}[]};
Physical Surface("shell", 2) = {part_surfaces~{1}[]};
Physical Surface("top", 3) = {part_surfaces~{2}[]};
// Sizes shrink with the hoop radius near the needle-like tip, as in the API
// version, so that the faceting error stays second order in h.
Field[1] = MathEval;
Field[1].F = Sprintf("%g * (%g + Sqrt(x * x + y * y)) / %g", h, h, R + h);
Background Field = 1;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
