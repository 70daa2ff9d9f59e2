#pragma once
// The four particle shape classes of seed 000 (FJS-1): a CT bounding box a <= b <= c falls into
// one of four cases, and each case gets a multi-sphere model that (i) uses spheres of one
// diameter, (ii) matches the average packing density of the particles in their bounding box,
// (iii) is inscribed in the box, (iv) uses as few spheres as possible.
//
// Classification (two sides count as equal when the longer is at most equal_ratio x the shorter):
//   sphere_like  a ~ b ~ c        (b/a <= q and c/b <= q)
//   elongated    a ~ b <  c       (b/a <= q <  c/b)
//   flat         a <  b ~ c       (c/b <= q <  b/a)
//   general      a <  b <  c      (both ratios > q)
//
// Placement: a staggered layer of mb x mc spheres of diameter d <= a. Along c (and along b when
// mb >= 2) the centres are evenly spaced from d/2 to L - d/2; across a each sphere sits against
// one face or the other by the parity of (j + k) (and across b too when mb = 1, a zig-zag line).
// The outermost spheres therefore touch all six faces. sphere_like uses 2 x 2 (a tetrahedron;
// one sphere if the box is an exact cube), elongated 1 x m, flat m x m or m x (m+1), general any
// mb <= mc. For each candidate, in order of sphere count, d runs from the smallest diameter that
// keeps the clump connected up to a; the first candidate whose union volume / box volume can
// equal the target (within tolerance) wins, with the largest such d.
#include <string>
#include <vector>

#include "world/clumps.hpp"

namespace regolith {

enum class ShapeClass { SphereLike, Elongated, Flat, General };
const char* shape_class_name(ShapeClass c);

// a <= b <= c required (throws std::invalid_argument otherwise).
ShapeClass classify_box(double a, double b, double c, double equal_ratio = 1.25);

struct ShapeOptions {
  double packing_density = 0.5;  // target union volume / box volume (from CT: particle / box)
  double tolerance = 0.005;      // accepted |achieved - target| (absolute)
  double equal_ratio = 1.25;     // see the classification
  int max_spheres = 64;
  int search_resolution = 64;    // union-volume grid during the search
  int resolution = 256;          // for the final template's mass properties
};

struct ShapeModel {
  ShapeClass shape_class;
  Vec3 box;                   // (a, b, c)
  double diameter = 0;        // of every sphere
  int mb = 0, mc = 0;         // layout counts
  std::vector<Vec3> centres;  // box frame: the box is [0,a] x [0,b] x [0,c]
  double packing_density = 0; // achieved
  ClumpTemplate tmpl;         // body frame, named after the class unless a name is given
};

ShapeModel make_shape_model(double a, double b, double c, const ShapeOptions& o = {}, const std::string& name = "");

}  // namespace regolith
