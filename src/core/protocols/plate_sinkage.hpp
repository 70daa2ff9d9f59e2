#pragma once
// The plate-sinkage (bevameter) test as a protocol object: plates of two or more sizes pressed
// into a prepared soil bin at a set speed, pressure vs sinkage recorded from the bed's initial
// surface, Bekker's p = (k_c / b + k_phi) z^n fitted (protocols/bekker_fit.hpp).
//
// The plate is a closed triangle-mesh prism (MeshWall): a circle (a regular polygon of
// plate.segments sides, its area that of the circle) or a rectangle, as tall as the push is
// deep plus three grain diameters, so that grains meet a flat base and vertical sides and none
// lands on its top. It starts with its base start_gap d50 above the highest grain under it and
// moves down at push.speed. Sinkage z = (initial surface under the plate) - (base height), the
// initial surface being the mean over the footprint of the highest grain point above each
// point of a grid of d50 / 2 (what a profilometer sees), measured before the push. Pressure =
// the plate's vertical load (mean over each curve interval) / the base area.
//
// Quasi-static check: the inertial number of the push, I = (v / b) d50 sqrt(rho_s / p) (shear
// rate v / b under the plate, rho_s the grain density, p the plate pressure), is reported at
// each point and its largest value past one d50 of sinkage; beyond push.max_inertial_number
// the result warns.
//
// Each plate is pushed into the bed as prepared: the soil bin's reset() runs before each push
// (SoilBin::reset); without one, plates after the first are placed beside the first along x,
// three plate widths apart (result warns if they do not fit).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "base/types.hpp"
#include "geometry/wall.hpp"
#include "protocols/bekker_fit.hpp"

namespace YAML {
class Node;
}

namespace regolith {

class World;
class Bed;
struct Particles;

// What a protocol needs of a prepared soil bin: the world, the bin's interior in plan, the
// grain and wall materials, the grain size, and a way back to the bed as prepared.
struct SoilBin {
  World* world = nullptr;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m, bin interior in plan
  int grain_material = 0;
  int wall_material = 0;    // material of the plates and boxes the protocols add
  double d50 = 0;           // m
  double d_max = 0;         // m
  std::function<void()> reset;  // back to the bed as prepared; empty when not possible
  std::string description;      // for result files (bed file, size)
};

// The view of a terrain Bed (terrain/bed.hpp): bin x in [0, length], y in [-width/2, width/2],
// the bin's wall material, reset() = Bed::reset().
SoilBin soil_bin_of(Bed& bed);

// Mean over the rectangle [x0, x1] x [y0, y1] (or, with a circle of radius `radius` > 0 about
// its centre, over that circle) of the highest grain point above each node of a grid of spacing
// h: z + sqrt(r^2 - dx^2 - dy^2) of the spheres over it; nodes with no grain over them are left
// out. NaN when no node is covered. max_out: the highest of them.
double surface_height_over(const Particles& p, double x0, double x1, double y0, double y1, double radius, double h,
                           double* max_out = nullptr);

// Removes world.walls()[keep ..] and the grains' contact history with them.
void remove_walls_from(World& world, std::size_t keep);

// A closed vertical prism, base at z0 and top at z1: a regular polygon of `segments` sides about
// (cx, cy) whose area is pi radius^2 (circumradius scaled up accordingly), or an axis-aligned
// rectangle (segments = 0: sides wx x wy). Outward-facing triangles.
SurfaceMesh prism_mesh(double cx, double cy, double z0, double z1, double radius, int segments, double wx = 0,
                       double wy = 0);

struct PlateSinkageConfig {
  // --- plate
  std::string shape = "circle";                // circle | square | rectangle
  std::vector<double> widths{0.03, 0.045};     // m: diameter (circle) or smaller side; one push each
  double length_ratio = 2.0;                   // rectangle: longer side / width (>= 1)
  int segments = 48;                           // circle: polygon sides
  double offset_x = 0, offset_y = 0;           // m, plate centre from the bin centre
  // --- push
  double speed = 0.01;                         // m/s, downward
  double max_sinkage = 0.02;                   // m below the initial surface
  double start_gap = 0.5;                      // d50, base above the highest grain under the plate
  double output_interval = 2.5e-4;             // m of plate travel per curve point
  double max_inertial_number = 1e-2;           // the quasi-static bound the result checks
  // --- fit
  BekkerFitOptions fit;                        // z range and n range of the Bekker fit
  // --- run
  double progress_interval = 0.02;             // s of simulated time between progress callbacks
  std::string output_dir;                      // empty = no files

  static PlateSinkageConfig from_yaml(const YAML::Node& n, const std::string& file = "");
  static PlateSinkageConfig load(const std::string& path);
  void validate() const;  // std::invalid_argument naming the field
  double plate_area(double width) const;
  double bekker_b(double width) const;  // bekker_plate_size(shape, width)
};

struct PlateSinkagePoint {
  double sinkage = 0;          // m, positive below the initial surface
  double pressure = 0;         // Pa, vertical load / base area, mean over the interval
  double force = 0;            // N, vertical load on the plate
  double time = 0;             // s since the push began
  double inertial_number = 0;  // (v / b) d50 sqrt(rho_s / p); 0 where p <= 0
  std::size_t contacts = 0;    // grains touching the plate at the end of the interval
};

struct PlatePush {
  double width = 0, b = 0, area = 0;  // m, m, m^2
  double x = 0, y = 0;                // m, plate centre
  double surface = 0;                 // m, initial surface under the plate (mean)
  double surface_max = 0;             // m, its highest node
  double max_inertial_number = 0;     // past one d50 of sinkage
  std::vector<PlateSinkagePoint> curve;
  PressureSinkageCurve fit_curve() const;  // the points with sinkage > 0
};

struct PlateSinkageResult {
  bool ok = false;
  std::string error;
  std::vector<PlatePush> plates;
  BekkerFit bekker;
  bool fitted = false;
  double d50 = 0, grain_density = 0, gravity = 0, speed = 0;
  double simulated_time = 0, wall_time = 0;
  std::vector<std::string> warnings;
  std::map<std::string, double> metrics;  // k_c, k_phi, n, their errors, r_squared, ...
};

struct PlateSinkageProgress {
  std::size_t plate = 0, plates = 0;
  double sinkage = 0, pressure = 0;
  double fraction = 0;  // of all pushes
};
using PlateSinkageProgressFn = std::function<void(const PlateSinkageProgress&)>;

// Runs the pushes on the bin (its world must be initialised, with gravity set). Never throws for
// a failed run: ok = false and error say why.
PlateSinkageResult run_plate_sinkage(SoilBin bin, const PlateSinkageConfig& config,
                                     const PlateSinkageProgressFn& progress = {});

// Files: DIR/plate_<i>.csv (sinkage_m,pressure_pa,force_n,time_s,inertial_number,contacts) and
// DIR/plate_sinkage.yaml (plates, Bekker fit with errors, warnings, metrics).
void write_plate_sinkage_files(const PlateSinkageResult& r, const PlateSinkageConfig& c, const std::string& dir);

// A recording's pressure-sinkage curve (FORMAT.md plate_sinkage): b from plate_shape and
// plate_width_m; points with sinkage <= 0 dropped. Throws std::invalid_argument naming the
// recording when it has no series.
PressureSinkageCurve pressure_sinkage_curve_of(const struct Recording& r);

}  // namespace regolith
