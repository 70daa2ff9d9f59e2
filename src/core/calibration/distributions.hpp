#pragma once
// The two tail probabilities the stepwise F / t tests need, without pulling in Boost.
#include <limits>

namespace regolith::calibration {

// Regularised incomplete beta function I_x(a, b), a, b > 0, x in [0, 1].
double incomplete_beta(double a, double b, double x);

// P(|T| > |t|) for Student's t with dof degrees of freedom (two-sided p-value).
double student_t_two_sided_p(double t, double dof);

// P(F > f) for Fisher's F with (d1, d2) degrees of freedom (upper tail).
double f_upper_tail(double f, double d1, double d2);

}  // namespace regolith::calibration
