#pragma once
// The Wong-Reece model of a rigid driven wheel on soft soil (Wong & Reece 1967; Wong, Theory of
// Ground Vehicles, 4th ed., ch. 2): the semi-empirical prediction the DEM wheel is compared with.
//
// Around the rim, theta measured from the downward vertical, positive forward; contact from the
// rear angle theta_2 to the entry angle theta_1 (sinkage z = r (1 - cos theta_1)):
//   sigma(theta) = (k_c / b + k_phi) r^n (cos theta - cos theta_1)^n            theta_m <= theta <= theta_1
//   sigma(theta) = (k_c / b + k_phi) r^n (cos(theta_1 - (theta - theta_2) (theta_1 - theta_m)
//                                  / (theta_m - theta_2)) - cos theta_1)^n       theta_2 <= theta < theta_m
//   theta_m = (c1 + c2 s) theta_1                                 (the angle of the largest stress)
//   j(theta) = r [(theta_1 - theta) - (1 - s)(sin theta_1 - sin theta)]  (Janosi shear displacement)
//   tau(theta) = (c + sigma tan phi)(1 - exp(-j / K))
//   W  = r b  integral (sigma cos theta + tau sin theta) dtheta                   (normal load)
//   DP = r b  integral (tau cos theta - sigma sin theta) dtheta                   (drawbar pull)
//   T  = r^2 b integral tau dtheta                                                (driving torque)
// b is the wheel width (Bekker's smaller plate dimension). Given a load W, theta_1 is found so
// that the integral carries W. SI units; angles in rad.
namespace regolith {

struct WongReeceSoil {
  double k_c = 0;             // N/m^(n+1), Bekker cohesive modulus
  double k_phi = 0;           // N/m^(n+2), Bekker frictional modulus
  double n = 1;               // -, sinkage exponent
  double cohesion = 0;        // Pa, Mohr-Coulomb c
  double friction_angle = 0;  // rad, Mohr-Coulomb phi
  double shear_modulus = 0;   // m, Janosi-Hanamoto K
  void validate() const;      // throws std::invalid_argument naming the field
};

struct WongReeceWheel {
  double radius = 0;  // m
  double width = 0;   // m
};

struct WongReeceModel {
  double c1 = 0.43;        // theta_m = (c1 + c2 s) theta_1: Wong & Reece's values for sand
  double c2 = 0.32;
  double rear_angle = 0;   // rad, theta_2 (0: the soil leaves the rim at the bottom)
  int intervals = 400;     // Simpson intervals over [theta_2, theta_1] (even)
};

struct WongReeceResult {
  double entry_angle = 0;     // theta_1, rad
  double max_stress_angle = 0;  // theta_m, rad
  double sinkage = 0;         // m, r (1 - cos theta_1)
  double normal_load = 0;     // N
  double drawbar_pull = 0;    // N
  double driving_torque = 0;  // N m
  double pull_coefficient() const { return drawbar_pull / normal_load; }  // DP / W
};

// The wheel at a given entry angle and slip.
WongReeceResult wong_reece_at(const WongReeceSoil& soil, const WongReeceWheel& wheel, double entry_angle,
                              double slip, const WongReeceModel& model = {});
// The wheel carrying `normal_load` (N) at `slip`: theta_1 by bisection in (0, pi/2]. Throws
// std::invalid_argument when the load is not positive or exceeds what theta_1 = pi/2 carries
// (the wheel would sink past its axle).
WongReeceResult wong_reece_for_load(const WongReeceSoil& soil, const WongReeceWheel& wheel, double normal_load,
                                    double slip, const WongReeceModel& model = {});

}  // namespace regolith
