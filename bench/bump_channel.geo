// The 350 x 100 bump channel for Gmsh (the comparison of bench/grid_vs_gmsh.py):
// one transfinite surface, 350 points on floor and top, 100 up the sides with a
// progression of 1.05 from the floor, the floor a spline through the bump
// y = 0.1 sin^2(pi (x - 1)) for 1 < x < 2 on [0, 3] x [0, 1]; quadrilaterals, and
// 20 000 sweeps of Gmsh's elliptic (Winslow) smoother of transfinite surfaces, its
// converged state (40 000 sweeps move no point by more than 3e-5).
//   gmsh bench/bump_channel.geo -2 -o out/bump_channel.msh
n = 350; m = 100;
For k In {0:300}
  x = 3.0 * k / 300;
  y = 0;
  If (x > 1 && x < 2)
    y = 0.1 * Sin(Pi * (x - 1))^2;
  EndIf
  Point(100 + k) = {x, y, 0};
EndFor
Point(1) = {3, 1, 0};
Point(2) = {0, 1, 0};
Spline(1) = {100:400};
Line(2) = {400, 1};
Line(3) = {1, 2};
Line(4) = {100, 2};
Curve Loop(1) = {1, 2, 3, -4};
Plane Surface(1) = {1};
Transfinite Curve{1, 3} = n;
Transfinite Curve{2, 4} = m Using Progression 1.05;
Transfinite Surface{1};
Recombine Surface{1};
Smoother Surface{1} = 20000;
