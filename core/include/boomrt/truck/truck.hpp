#pragma once
// Everything about the truck in one include: parameters, the 7-DOF ride model and
// its integrator, quasi-static wheel loads, stability measures.
#include "boomrt/truck/assessment.hpp"
#include "boomrt/truck/body_forces.hpp"
#include "boomrt/truck/build_truck.hpp"
#include "boomrt/truck/corner.hpp"
#include "boomrt/truck/dynamics.hpp"
#include "boomrt/truck/model.hpp"
#include "boomrt/truck/params.hpp"
#include "boomrt/truck/quasi_static.hpp"
#include "boomrt/truck/stability.hpp"
#include "boomrt/truck/state.hpp"
