// Meridian (r, z) of the penetrator for axisymmetric runs: the concave-arc
// nose of docs/closed_form_model.md section 1, the cylindrical shell and the flat top.
// Same shape as geometry/penetrator_surface_mesh.cc builds with the gmsh API.
//   gmsh penetrator_meridian.geo -1 -setnumber psi 3 -setnumber h 0.001
// Units: m. Tip at the origin, r along x, the axis z along y.
DefineConstant[
  R = {0.0175, Name "Shell radius R (m)"},
  psi = {2, Name "Caliber radius head psi (-), >= 0.5"},
  total_length = {0.325, Name "Total length (m), > nose length"},
  h = {0.001, Name "Mesh size (m)"}
];
If (psi < 0.5)
  Error("psi = %g is outside the allowed range [0.5, inf)", psi);
  Abort;
EndIf
S = 2 * psi * R;
l = R * Sqrt(4 * psi - 1);

Point(1) = {0, 0, 0, h};
Point(2) = {S, 0, 0, h};
Point(3) = {R, l, 0, h};
Point(4) = {R, total_length, 0, h};
Point(5) = {0, total_length, 0, h};
Circle(1) = {1, 2, 3};
Line(2) = {3, 4};
Line(3) = {4, 5};
Physical Curve("nose", 1) = {1};
Physical Curve("shell", 2) = {2};
Physical Curve("top", 3) = {3};
Mesh.MeshSizeMax = h;
