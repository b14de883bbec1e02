// SPDX-License-Identifier: Apache-2.0
// ring_on_plate.geo — a slewing ring (80 x 70 mm, centroid radius 625 mm) on an annular plate
// (200 x 20 mm), revolved into 96 hexahedral layers: the test model of the CalculiX route
// (tests/fe/ring_on_plate.py).  Units mm.  The raceway nodes: the ring's top face at r = 625.
N = 96;
r1 = 585; r2 = 665; p1 = 525; p2 = 725; h = 70; t = 20;
Point(1) = {p1, 0, -t}; Point(2) = {r1, 0, -t}; Point(3) = {r2, 0, -t}; Point(4) = {p2, 0, -t};
Point(5) = {p2, 0, 0}; Point(6) = {r2, 0, 0}; Point(7) = {r1, 0, 0}; Point(8) = {p1, 0, 0};
Point(9) = {r2, 0, h}; Point(10) = {r1, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6};
Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 1}; Line(9) = {2, 7}; Line(10) = {3, 6};
Line(12) = {9, 10};
// gap > 0 (-setnumber gap 0.5): the ring apart from the plate, its underside at z = gap, to be joined
// at the bolts only (ring_on_plate.py --bolts); gap = 0: ring and plate one body
DefineConstant[gap = 0];
If (gap > 0)
  Point(11) = {r2, 0, gap}; Point(12) = {r1, 0, gap};
  Line(14) = {12, 11}; Line(11) = {11, 9}; Line(13) = {10, 12};
  Transfinite Curve {14} = 5;
Else
  Line(11) = {6, 9}; Line(13) = {10, 7};
EndIf
Curve Loop(1) = {1, 9, 7, 8}; Plane Surface(1) = {1};     // plate, inner part
Curve Loop(2) = {2, 10, 6, -9}; Plane Surface(2) = {2};   // plate under the ring
Curve Loop(3) = {3, 4, 5, -10}; Plane Surface(3) = {3};   // plate, outer part
If (gap > 0)
  Curve Loop(4) = {14, 11, 12, 13};
Else
  Curve Loop(4) = {-6, 11, 12, 13};
EndIf
Plane Surface(4) = {4}; // ring
Transfinite Curve {1, 7, 3, 5} = 4;
Transfinite Curve {2, 6, 12} = 5;
Transfinite Curve {8, 9, 10, 4} = 3;
Transfinite Curve {11, 13} = 5;
Transfinite Surface {1, 2, 3, 4};
Recombine Surface {1, 2, 3, 4};
// four quarter turns (one turn of 2 pi at once is refused by the extrusion), N/4 layers each
s[] = {1, 2, 3, 4};
vols[] = {};
For q In {1 : 4}
  top[] = {};
  For k In {0 : 3}
    e[] = Extrude {{0, 0, 1}, {0, 0, 0}, Pi / 2} { Surface {s[k]}; Layers {N / 4}; Recombine; };
    top[] += e[0];
    vols[] += e[1];
  EndFor
  s[] = top[];
EndFor
Coherence; // the last quarter's faces onto the first's
Physical Volume("SOLID") = {vols[]};
