// Mid-surface of a cylindrical pile, axis along z through the origin (the same mesh that
// `brash mesh cylinder` makes through gmsh's API). Defaults: the second seed paper's structure,
// outer diameter 0.55 m, wall 0.01 m, height 2 m, base at z = −1 m, 24 × 29 cells → 1,392 triangles.
//   gmsh -2 meshes/cylinder.geo -o cylinder.msh -setnumber D 0.55 -setnumber T 0.01 ...
DefineConstant[ D = 0.55, T = 0.01, H = 2.0, Z0 = -1.0, NC = 24, NZ = 29 ];
r = (D - T) / 2;
c = newp; Point(c) = {0, 0, Z0};
For k In {0:3}
  p~{k} = newp; Point(p~{k}) = {r * Cos(k * Pi / 2), r * Sin(k * Pi / 2), Z0};
EndFor
For k In {0:3}
  a~{k} = newc; Circle(a~{k}) = {p~{k}, c, p~{(k + 1) % 4}};
  Transfinite Curve{a~{k}} = NC / 4 + 1;
EndFor
wall[] = {};
top[] = {};
For k In {0:3}
  out[] = Extrude {0, 0, H} { Curve{a~{k}}; Layers{NZ}; };
  top[] += out[0];
  wall[] += out[1];
EndFor
Physical Curve("base") = {a~{0}, a~{1}, a~{2}, a~{3}};
Physical Curve("top") = {top[]};
Physical Surface("wall") = {wall[]};
Mesh.MshFileVersion = 4.1;
