#pragma once
// Everything of regolith::calibration in one include, for tools and nodes that drive a whole
// campaign (design -> runs -> screening/regression -> inverse). Library code includes only the
// headers it needs.
#include "calibration/csv_table.hpp"
#include "calibration/design.hpp"
#include "calibration/distributions.hpp"
#include "calibration/inverse.hpp"
#include "calibration/morris.hpp"
#include "calibration/parameter_space.hpp"
#include "calibration/random.hpp"
#include "calibration/regression.hpp"
#include "calibration/response_model.hpp"
#include "calibration/stepwise.hpp"
