// siloFoam hopper: a 2-D silo with converging walls, meshed by gmsh.
// Lengths in grain diameters d.  Bring your own outline: keep the physical
// names (walls, outlet, atmosphere, frontAndBack, grains).
Ws = 150;      // silo width
H  = 150;      // silo height
Hh = 60;       // height where the hopper walls meet the vertical walls
W  = 9.375;    // orifice width
lc = 2.5;      // cell size in the bulk
lcO = W/8;     // cell size at the outlet: 8 cells across W (size field below)

Point(1) = {Ws/2 - W/2, 0, 0, lcO};
Point(2) = {Ws/2 + W/2, 0, 0, lcO};
Point(3) = {Ws, Hh, 0, lc};
Point(4) = {Ws, H, 0, lc};
Point(5) = {0, H, 0, lc};
Point(6) = {0, Hh, 0, lc};

Line(1) = {1, 2};   // outlet
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};   // atmosphere
Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};

// Size field: lcO within W/2 of the outlet, growing linearly to lc at 3 W
// (the grid error of the flow rate is born at the orifice edges:
// docs/numerics.md "Orifice-resolving meshes")
Field[1] = Distance;
Field[1].CurvesList = {1};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = lcO;
Field[2].SizeMax = lc;
Field[2].DistMin = W/2;
Field[2].DistMax = 3*W;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;

Mesh.RecombinationAlgorithm = 1;
Recombine Surface {1};

// one cell thick (d), for a 2-D case with empty front and back
ext[] = Extrude {0, 0, 1} { Surface{1}; Layers{1}; Recombine; };

Physical Surface("frontAndBack") = {1, ext[0]};
Physical Surface("outlet") = {ext[2]};
Physical Surface("walls") = {ext[3], ext[4], ext[6], ext[7]};
Physical Surface("atmosphere") = {ext[5]};
Physical Volume("grains") = {ext[1]};
