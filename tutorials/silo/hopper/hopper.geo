// siloFoam hopper: a 2-D silo with converging walls, meshed by gmsh.
// Lengths in grain diameters d.  Bring your own outline: keep the physical
// names (walls, outlet, atmosphere, frontAndBack, grains).
Ws = 150;      // silo width
H  = 150;      // silo height
Hh = 60;       // height where the hopper walls meet the vertical walls
W  = 9.375;    // orifice width
lc = 2.5;      // cell size

Point(1) = {Ws/2 - W/2, 0, 0, lc/2};
Point(2) = {Ws/2 + W/2, 0, 0, lc/2};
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

Mesh.RecombinationAlgorithm = 1;
Recombine Surface {1};

// one cell thick (d), for a 2-D case with empty front and back
ext[] = Extrude {0, 0, 1} { Surface{1}; Layers{1}; Recombine; };

Physical Surface("frontAndBack") = {1, ext[0]};
Physical Surface("outlet") = {ext[2]};
Physical Surface("walls") = {ext[3], ext[4], ext[6], ext[7]};
Physical Surface("atmosphere") = {ext[5]};
Physical Volume("grains") = {ext[1]};
